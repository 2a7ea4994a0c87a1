-- The object with exactly this identity: label $label, the set of states $states, the multiset of
-- ingredients $ingredients and container $container (null for none); at most one row.
--   foonkb sql --db foon.duckdb --file queries/plan/find_object.sql --param label=ice --param states='["frozen"]' \
--       --param ingredients='[]' --param container=null
select o.object_id
from objects o
where o.label = $label
  and o.container is not distinct from $container::varchar
  and coalesce((select list_sort(list(distinct s.state)) from object_states s where s.object_id = o.object_id), [])
      = list_sort(list_distinct($states::varchar[]))
  and coalesce((select list_sort(list(i.ingredient)) from object_ingredients i where i.object_id = o.object_id), [])
      = list_sort($ingredients::varchar[]);
