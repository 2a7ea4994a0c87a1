-- How the knowledge base's own units put a food into a container: for each label of $labels, the
-- motion most of its units use to move an object of that label into another container (the same
-- label in, the same label out, the container changed: salt sprinkled into a bowl, olive oil
-- poured into a pan, bacon picked and placed), the number of such units, and the lowest unit id
-- among them with one example destination. adapt (foonkb/adapt.py) puts an added ingredient into
-- the dish's vessel with this motion, as the FOON does, instead of handing it to the mixing step
-- straight from where the kitchen keeps it; a label with no row is handed over as before.
-- No other tables needed. Parameters: $labels (list of labels).
with moved as (
    select o_in.label, u.motion, u.unit_id, o_out.container as destination
    from units u
    join unit_inputs i on i.unit_id = u.unit_id
    join objects o_in on o_in.object_id = i.object_id
    join unit_outputs uo on uo.unit_id = u.unit_id
    join objects o_out on o_out.object_id = uo.object_id
    where o_in.label in (select unnest($labels::varchar[]))
      and o_out.label = o_in.label
      and o_out.container is not null
      and o_out.container is distinct from o_in.container
),
by_motion as (
    select label, motion, count(distinct unit_id) as units, min(unit_id) as unit_id,
           arg_min(destination, unit_id) as destination
    from moved
    group by label, motion
)
select label, motion, units, unit_id, destination
from by_motion
qualify row_number() over (partition by label order by units desc, motion) = 1
order by label;
