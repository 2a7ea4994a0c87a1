-- The FOON's cutting units by the cut they make, for a food that has none of its own (adapt
-- --design skeleton, foonkb/adapt/compose.py): for each state of $states (a cut of rules/cook_term.facts:
-- chopped, diced, ...), the units of a motion of $motions (a word of it is a cutting motion) that
-- give a food of some label in that state from the same label in another state, the food's label
-- and the unit's motion, fewest inputs first, then the lowest id, at most $per units per state.
-- compose.py clones one whose other inputs (the knife, the board) the kitchen has, with the
-- recipe's food in the place of that label, where rules/cook.dl's clone_source allows it (the two
-- foods of one kind, the motion making that cut), and the step's reason says so.
-- Parameters: $states (list of states), $motions (list of motion words), $per (integer).
with state_sets as (
    select o.object_id, o.label,
           coalesce(list_sort(list(s.state) filter (where s.state is not null)), []::varchar[]) as states
    from objects o
    left join object_states s using (object_id)
    group by o.object_id, o.label
),
cuts as (
    select distinct st.state, u.unit_id, o_out.label, u.motion, u.n_inputs
    from (select unnest($states::varchar[]) as state) st
    join state_sets o_out on list_contains(o_out.states, st.state)
    join unit_outputs uo on uo.object_id = o_out.object_id
    join units u on u.unit_id = uo.unit_id
    join unit_inputs ui on ui.unit_id = u.unit_id
    join state_sets o_in on o_in.object_id = ui.object_id and o_in.label = o_out.label
                         and not list_contains(o_in.states, st.state)
    where len(list_intersect(string_split(u.motion, ' '), $motions::varchar[])) > 0
)
select state, unit_id, label, motion
from cuts
qualify row_number() over (partition by state order by n_inputs, unit_id) <= $per
order by state, n_inputs, unit_id;
