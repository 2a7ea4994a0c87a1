-- The objects $objects (a list of object ids) with their states and ingredients in written order.
--   foonkb sql --db foon.duckdb --file queries/plan/objects.sql --param objects='[0, 1]'
with wanted as (
    select distinct unnest($objects::integer[]) as object_id
),
states as (
    select s.object_id, list(s.state order by s.position) as states
    from object_states s join wanted using (object_id) group by s.object_id
),
ingredients as (
    select i.object_id, list(i.ingredient order by i.position) as ingredients
    from object_ingredients i join wanted using (object_id) group by i.object_id
)
select o.object_id, o.label, coalesce(states.states, []) as states,
       coalesce(ingredients.ingredients, []) as ingredients, o.container
from objects o
join wanted using (object_id)
left join states using (object_id)
left join ingredients using (object_id);
