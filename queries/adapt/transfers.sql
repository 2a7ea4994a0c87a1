-- How the knowledge base's own units put a food into a container: for each object of $objects
-- (a label and its states), the motion most of its units use to move an object of that label,
-- in exactly those states, into another container without changing it (the same label and
-- states in and out, only the container changed: salt sprinkled into a bowl, olive oil poured
-- into a pan, bacon picked and placed), the number of such units, and the lowest unit id among
-- them with its destination. adapt (foonkb/adapt/adapt.py) puts an added ingredient into the dish's
-- vessel with this motion, as the FOON does, instead of handing it to the mixing step straight
-- from where the kitchen keeps it; an object with no row (a whole egg, which the FOON cracks
-- rather than moves) is handed over as before. Parameters: $objects (list of {label, states}).
with wanted as (
    select distinct w.label, list_sort(w.states) as states
    from (select unnest($objects::struct(label varchar, states varchar[])[]) as w)
),
state_sets as (
    select o.object_id, o.label, o.container,
           coalesce(list_sort(list(s.state) filter (where s.state is not null)), []::varchar[]) as states
    from objects o
    left join object_states s using (object_id)
    where o.label in (select label from wanted)
    group by o.object_id, o.label, o.container
),
moved as (
    select w.label, w.states, u.motion, u.unit_id, o_out.container as destination
    from wanted w
    join state_sets o_in on o_in.label = w.label and o_in.states = w.states
    join unit_inputs i on i.object_id = o_in.object_id
    join units u on u.unit_id = i.unit_id
    join unit_outputs uo on uo.unit_id = u.unit_id
    join state_sets o_out on o_out.object_id = uo.object_id
    where o_out.label = o_in.label
      and o_out.states = o_in.states
      and o_out.container is not null
      and o_out.container is distinct from o_in.container
),
by_motion as (
    select label, states, motion, count(distinct unit_id) as units, min(unit_id) as unit_id,
           arg_min(destination, unit_id) as destination
    from moved
    group by label, states, motion
)
select label, states, motion, units, unit_id, destination
from by_motion
qualify row_number() over (partition by label, states order by units desc, motion) = 1
order by label, states;
