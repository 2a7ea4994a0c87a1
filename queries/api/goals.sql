-- The goals of the goals file, in file order, one row each: what `kb.goals()` returns (a DuckDB
-- relation: `.df()`, `.pl()`, or `kb.plan(row.object_id)`), with the object's states,
-- ingredients and container.
--   duckdb foon.duckdb < queries/api/goals.sql
select g.goal_id, g.object_id, g.label,
       coalesce((select list(s.state order by s.position) from object_states s where s.object_id = g.object_id), []) as states,
       coalesce((select list(i.ingredient order by i.position) from object_ingredients i where i.object_id = g.object_id), []) as ingredients,
       o.container, g.in_foon
from goals g join objects o on o.object_id = g.object_id
order by g.goal_id
