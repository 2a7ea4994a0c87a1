-- The goals in file order, for `load --append`.
--   duckdb foon.duckdb < queries/append/goals.sql
select object_id, line, source from goals order by goal_id;
