-- Every goal of the goals file, in file order, each object once.
--   duckdb foon.duckdb < queries/plan/goals.sql
select object_id, label
from goals
qualify row_number() over (partition by object_id order by goal_id) = 1
order by goal_id;
