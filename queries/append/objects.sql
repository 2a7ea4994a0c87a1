-- Every object with its states and ingredients in written order: `load --append` rebuilds the
-- parsed records of a stored knowledge base from these (foonkb/loader/store.py, read_back).
--   duckdb foon.duckdb < queries/append/objects.sql
with states as (
    select object_id, list(state order by position) as states from object_states group by object_id
),
ingredients as (
    select object_id, list(ingredient order by position) as ingredients from object_ingredients group by object_id
)
select o.object_id, o.label, coalesce(states.states, []) as states,
       coalesce(ingredients.ingredients, []) as ingredients, o.container
from objects o
left join states using (object_id)
left join ingredients using (object_id)
order by o.object_id;
