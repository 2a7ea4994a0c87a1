-- The objects of $objects (a list of object ids) the kitchen has: a PDDL problem's initial state
-- (`foonkb pddl`).
--   foonkb sql --db foon.duckdb --file queries/pddl/kitchen.sql --param objects='[0, 1, 841]'
select distinct k.object_id
from kitchen_items k
semi join (select unnest($objects::integer[]) as object_id) wanted using (object_id)
order by k.object_id;
