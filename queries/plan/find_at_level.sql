-- The objects a goal means at one of FOON's levels of detail (FOON_API's: 1 the label, 2 the label
-- and the set of states, 3 the whole object: label, states, ingredients and container), the best
-- first: the kitchen's or reachable ones before the rest, then the shallowest, then by id.
-- Parameters: $label, $states (a list), $ingredients (a list, a multiset), $container (null for
-- none), $level (1, 2 or 3).
--   foonkb sql --db foon.duckdb --file queries/plan/find_at_level.sql --param label=ice \
--       --param states='["crushed"]' --param ingredients='[]' --param container=null --param level=2
with candidates as (
    select o.object_id, o.container,
           coalesce((select list_sort(list(distinct s.state)) from object_states s where s.object_id = o.object_id), [])
               as states,
           coalesce((select list_sort(list(i.ingredient)) from object_ingredients i where i.object_id = o.object_id), [])
               as ingredients
    from objects o
    where o.label = $label
),
matching as (
    select c.object_id,
           exists (select 1 from kitchen_items k where k.object_id = c.object_id) as in_kitchen,
           exists (select 1 from reachable r where r.object_id = c.object_id) as reachable,
           (select d.rounds from depth d where d.object_id = c.object_id) as depth
    from candidates c
    where $level::integer = 1
       or ($level::integer >= 2 and c.states = list_sort(list_distinct($states::varchar[]))
           and ($level::integer = 2 or (c.ingredients = list_sort($ingredients::varchar[])
                                          and c.container is not distinct from $container::varchar)))
)
select object_id, in_kitchen, reachable, depth
from matching
order by (in_kitchen or reachable) desc, in_kitchen desc, depth nulls last, object_id;
