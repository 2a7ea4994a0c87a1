-- The dish categories in file order, each with its type names and its dishes (object, line),
-- for `load --append`.
--   duckdb foon.duckdb < queries/append/dish_categories.sql
with names as (
    select category_id, list(type order by position) as types from dish_types group by category_id
), listed as (
    select category_id, list({'object_id': object_id, 'line': line} order by position) as dishes
    from dishes group by category_id
)
select names.types, coalesce(listed.dishes, []) as dishes
from names left join listed using (category_id)
order by category_id;
