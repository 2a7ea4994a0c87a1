-- Every object of the knowledge base as a whole (label, states, ingredients, container), for
-- `foonkb consolidate` to find the very object a candidate needs among the FOON's before asking
-- the planner for its tree (one read, rather than queries/plan/find_object.sql per object).
select
    o.object_id,
    o.label,
    coalesce((select list(s.state order by s.position) from object_states s where s.object_id = o.object_id), []) as states,
    coalesce((select list(i.ingredient order by i.position) from object_ingredients i where i.object_id = o.object_id), []) as ingredients,
    o.container
from objects o
order by o.object_id;
