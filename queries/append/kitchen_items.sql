-- The kitchen items in file order, for `load --append`.
--   duckdb foon.duckdb < queries/append/kitchen_items.sql
select object_id, line, source from kitchen_items order by item_id;
