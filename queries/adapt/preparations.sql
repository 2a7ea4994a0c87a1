-- How the knowledge base's own units prepare a food before it goes into a mixture: for each
-- object of $objects (a label and its states), the unit that changes an object of that label, in
-- exactly those states, by a motion of $motions (a word of the motion is one: crack, break, from
-- rules/cook_term.facts' motion class the caller names), into the same label in other states or
-- into a food of another label holding nothing (an egg into "egg white and yolk"), taking in besides it only objects holding no food (an empty bowl, a knife): an egg (whole)
-- cracked into an empty bowl, never into a bowl of flour (that would be the mixture itself).
-- Each such unit with each such output's label and states (the cut it makes): first those giving
-- the food into a container (an egg cracked into a bowl, not loose), then the fewest inputs, then
-- the lowest id. adapt (foonkb/adapt/adapt.py) puts the first that gives what it wants (any
-- cracked egg; the listed cut, else a near cut) before the step the food enters, which takes the
-- unit's output instead.
-- Parameters: $objects (list of {label, states}), $motions (list of motion words).
with wanted as (
    select distinct w.label, list_sort(w.states) as states
    from (select unnest($objects::struct(label varchar, states varchar[])[]) as w)
),
state_sets as (
    select o.object_id, o.label, o.container,
           coalesce(list_sort(list(s.state) filter (where s.state is not null)), []::varchar[]) as states
    from objects o
    left join object_states s using (object_id)
    group by o.object_id, o.label, o.container
),
changed as (
    select w.label, w.states, u.unit_id, u.n_inputs, o_out.label as made_label, o_out.states as made,
           o_out.container is null as loose
    from wanted w
    join state_sets o_in on o_in.label = w.label and o_in.states = w.states
    join unit_inputs i on i.object_id = o_in.object_id
    join units u on u.unit_id = i.unit_id
    join unit_outputs uo on uo.unit_id = u.unit_id
    join state_sets o_out on o_out.object_id = uo.object_id
    where (o_out.label = o_in.label and o_out.states <> o_in.states
           or o_out.label <> o_in.label and o_out.object_id not in (select object_id from object_ingredients))
      and len(list_intersect(string_split(u.motion, ' '), $motions::varchar[])) > 0
      and not exists (
          select 1 from unit_inputs other
          join object_ingredients x on x.object_id = other.object_id
          where other.unit_id = u.unit_id and other.object_id <> o_in.object_id
      )
)
select distinct label, states, unit_id, made_label, made, n_inputs, loose
from changed
order by label, states, loose, n_inputs, unit_id, made_label, made;
