-- Every stored object with its states and ingredients as lists, in written order: what
-- `load --append` stages again (queries/append/listed_objects.sql, stage_stored.sql read it).
-- A temp view, gone with the load's connection.
create or replace temp view stored_objects as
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
left join ingredients using (object_id);
