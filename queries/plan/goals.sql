-- Every goal of the goals file, in file order, each object once: its object_id, label, and the
-- goal_id of the first line naming it.
--   duckdb foon.duckdb < queries/plan/goals.sql
select object_id, label, goal_id
from goals
qualify row_number() over (partition by object_id order by goal_id) = 1
order by goal_id;
