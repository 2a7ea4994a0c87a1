-- The FOON's own units of a dish's defining finish (adapt --design skeleton, foonkb/adapt/compose.py):
-- for each motion of $motions (rules/cook_term.facts' `finish` terms: fold, flip, simmer), the
-- units of exactly that motion that take food in a vessel and give food in that vessel (omelette in [cooking pan] folded, pancake in [pan] flipped, tomato soup in [pot]
-- simmered): the motion, the unit id, the food's label, the vessel and the states the unit gives
-- it, by unit id. compose.py takes the first whose label names the dish (its whole label or last
-- word) in the dish's own vessel, else in a vessel of the same `place` class.
-- Parameters: $motions (list of varchar).
with taken as (
    select ui.unit_id, o.label, o.container
    from unit_inputs ui
    join objects o on o.object_id = ui.object_id
    where o.container is not null
),
given as (
    select uo.unit_id, o.object_id, o.label, o.container,
           coalesce(list_sort(list(s.state) filter (where s.state is not null)), []::varchar[]) as states
    from unit_outputs uo
    join objects o on o.object_id = uo.object_id
    left join object_states s on s.object_id = o.object_id
    where o.container is not null
    group by uo.unit_id, o.object_id, o.label, o.container
)
select distinct u.motion, u.unit_id, g.label, g.container, g.states
from units u
join given g on g.unit_id = u.unit_id
join taken t on t.unit_id = u.unit_id and t.container = g.container
where u.motion in (select unnest($motions::varchar[]))
order by u.unit_id, g.label, g.container;
