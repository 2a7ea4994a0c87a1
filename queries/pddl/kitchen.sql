-- The kitchen's objects: the initial state of every PDDL problem (`foonkb pddl`).
--   foonkb sql --db foon.duckdb -f queries/pddl/kitchen.sql
select distinct object_id from kitchen_items order by object_id;
