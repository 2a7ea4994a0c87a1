-- The FOON's own units that cook a staple (adapt --design skeleton, foonkb/adapt/compose.py): for
-- each label of $staples (rules/cook_term.facts' `food ... staple`: rice, pasta, noodle, ...), the
-- units of a heating motion (a word of $motions, cook_term's `motion ... heating`) that take the food
-- in a vessel in no state of $cooked (cook_term's `state ... cooked`: uncooked, raw) and give it in
-- that vessel in a state of $done (cook_term's `state ... in water`: cooked, boiled, simmered; not
-- toasted): noodle uncooked in [pot] boiled into noodle cooked in [pot].
-- Per label: the motion most such units use, their count, the lowest unit id among them, the
-- vessel, and the states that unit gives the food. compose.py boils an uncooked staple in water in
-- its own pot by that unit, a staple with none by another staple's (spaghetti by noodle's).
-- Parameters: $staples, $motions, $cooked, $done (lists of varchar).
with taken as (
    select ui.unit_id, o.label, o.container
    from unit_inputs ui
    join objects o on o.object_id = ui.object_id
    where o.label in (select unnest($staples::varchar[])) and o.container is not null
      and not exists (select 1 from object_states s
                      where s.object_id = o.object_id and s.state in (select unnest($cooked::varchar[])))
),
given as (
    select uo.unit_id, o.object_id, o.label, o.container, list_sort(list(s.state)) as states
    from unit_outputs uo
    join objects o on o.object_id = uo.object_id
    join object_states s on s.object_id = o.object_id
    where o.label in (select unnest($staples::varchar[])) and o.container is not null
    group by uo.unit_id, o.object_id, o.label, o.container
    having bool_or(s.state in (select unnest($done::varchar[])))
),
cooking as (
    select distinct t.label, t.container as vessel, u.motion, u.unit_id
    from taken t
    join given g on g.unit_id = t.unit_id and g.label = t.label and g.container = t.container
    join units u on u.unit_id = t.unit_id
    where len(list_intersect(string_split(u.motion, ' '), $motions::varchar[])) > 0
),
by_motion as (
    select label, vessel, motion, count(*) as units, min(unit_id) as unit_id
    from cooking
    group by label, vessel, motion
    qualify row_number() over (partition by label order by count(*) desc, motion, vessel) = 1
)
select b.label, b.motion, b.units, b.unit_id, b.vessel,
       (select arg_min(g.states, g.object_id) from given g
        where g.unit_id = b.unit_id and g.label = b.label and g.container = b.vessel) as states
from by_motion b
order by b.label;
