-- The FOON's own units a composed tree's vessel line is made of (adapt --design skeleton,
-- foonkb/adapt/compose.py): for each class of motion of $classes (a motion word and its class, from
-- rules/cook_term.facts: heating, mixing, transfer) and each vessel of $vessels (cook_term's
-- `place ... vessel`: pot, bowl, baking tray, ...), the motion most units of that class use on
-- food they give in that vessel (a food object of the output whose container it is: "rice in
-- [pot]" simmered), the number of such units, the lowest unit id among them, and the states that
-- unit gives its food in that vessel (boiled, baked: what the heat makes). compose.py takes the
-- vessel's heating unit where the reference dish's line has none (the pot on the stove, never
-- the stove), its mixing unit where the line has none, and its transfer motion for an
-- ingredient the FOON never moves itself.
-- Parameters: $classes (list of {word, class}), $vessels (list of container labels).
with classes as (
    select c.word, c.class from (select unnest($classes::struct(word varchar, class varchar)[]) as c)
),
food_out as (
    select uo.unit_id, o.object_id, o.container,
           coalesce(list_sort(list(s.state) filter (where s.state is not null)), []::varchar[]) as states,
           o.object_id in (select object_id from object_ingredients) as mixture
    from unit_outputs uo
    join objects o on o.object_id = uo.object_id
    left join object_states s on s.object_id = o.object_id
    where o.container in (select unnest($vessels::varchar[]))
    group by uo.unit_id, o.object_id, o.container
),
classed as (
    select distinct case when f.mixture then c.class || ' mixture' else c.class end as class,
           f.container as vessel, u.motion, u.unit_id
    from units u
    join food_out f on f.unit_id = u.unit_id
    join classes c on list_contains(string_split(u.motion, ' '), c.word)
),
by_motion as (
    select class, vessel, motion, count(*) as units, min(unit_id) as unit_id
    from classed
    group by class, vessel, motion
),
best as (
    select * from by_motion
    qualify row_number() over (partition by class, vessel order by units desc, motion) = 1
)
select b.class, b.vessel, b.motion, b.units, b.unit_id,
       coalesce((select arg_min(f.states, f.object_id) from food_out f
                 where f.unit_id = b.unit_id and f.container = b.vessel
                   and f.mixture = b.class like '% mixture'), []::varchar[]) as states
from best b
order by b.class, b.vessel;
