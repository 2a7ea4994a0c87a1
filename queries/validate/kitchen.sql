-- The kitchen a knowledge base was loaded with, as whole objects, for `foonkb validate`: read
-- from the base tables only, so the replay depends on nothing the rules or the planner derived.
--   duckdb foon.duckdb < queries/validate/kitchen.sql
select
    o.label,
    coalesce((select list(s.state order by s.position) from object_states s where s.object_id = o.object_id), []) as states,
    coalesce((select list(i.ingredient order by i.position) from object_ingredients i where i.object_id = o.object_id), []) as ingredients,
    o.container
from objects o
where o.object_id in (select k.object_id from kitchen_items k)
order by o.object_id;
