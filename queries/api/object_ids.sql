-- The knowledge base's id of each object given that it holds, one row per such object: given
-- object $n is the object of the knowledge base with the same identity (label, the set of
-- states, the multiset of ingredients and container, as a load decides it; find_object.sql for
-- one). An object the knowledge base does not hold (an adapted tree's new ingredient) has no row.
-- Parameters: $n, $label, $states, $ingredients, $container (lists of equal length; a null
-- container for none).
with given as (
    select unnest($n::integer[]) as n,
           unnest($label::varchar[]) as label,
           unnest($states::varchar[][]) as states,
           unnest($ingredients::varchar[][]) as ingredients,
           unnest($container::varchar[]) as container
),
candidates as (
    select g.n, g.states, g.ingredients, o.object_id
    from given g
    join objects o on o.label = g.label and o.container is not distinct from g.container
)
select c.n, c.object_id
from candidates c
where coalesce((select list_sort(list(distinct s.state)) from object_states s where s.object_id = c.object_id), [])
      = list_sort(list_distinct(c.states))
  and coalesce((select list_sort(list(i.ingredient)) from object_ingredients i where i.object_id = c.object_id), [])
      = list_sort(c.ingredients)
order by c.n;
