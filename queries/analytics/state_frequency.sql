-- State frequency: each state, how many objects are in it and how many units take or make one of
-- those objects.
--   foonkb sql --db foon.duckdb --file queries/analytics/state_frequency.sql
with state_objects as (
    select s.state, s.object_id from object_states s join objects o using (object_id) where o.in_foon
)
select
    so.state,
    count(distinct so.object_id) as objects,
    (select count(distinct u.unit_id)
       from (select unit_id, object_id from unit_inputs union all select unit_id, object_id from unit_outputs) u
       join state_objects x on x.object_id = u.object_id
      where x.state = so.state) as units
from state_objects so
group by so.state
order by objects desc, so.state;
