-- The objects the kitchen items, goals and dishes name, with their states and ingredients in
-- written order: `load --append` stages these lists again (loader/store.py, read_back).
--   duckdb foon.duckdb < queries/append/listed_objects.sql
with listed as (
    select object_id from kitchen_items union select object_id from goals union select object_id from dishes
),
states as (
    select object_id, list(state order by position) as states
    from object_states join listed using (object_id) group by object_id
),
ingredients as (
    select object_id, list(ingredient order by position) as ingredients
    from object_ingredients join listed using (object_id) group by object_id
)
select o.object_id, o.label, coalesce(states.states, []) as states,
       coalesce(ingredients.ingredients, []) as ingredients, o.container
from objects o
join listed using (object_id)
left join states using (object_id)
left join ingredients using (object_id)
order by o.object_id;
