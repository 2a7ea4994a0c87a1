-- The goals labelled $label, as whole objects, for `foonkb validate --goal LABEL`.
--   foonkb sql --db foon.duckdb --file queries/validate/goal.sql --param label=ice
select distinct
    o.label,
    coalesce((select list(s.state order by s.position) from object_states s where s.object_id = o.object_id), []) as states,
    coalesce((select list(i.ingredient order by i.position) from object_ingredients i where i.object_id = o.object_id), []) as ingredients,
    o.container
from goals g
join objects o on o.object_id = g.object_id
where g.label = $label;
