-- The utensil labels a knowledge base was loaded with (utensils.txt), for `foonkb validate`.
--   duckdb foon.duckdb < queries/validate/utensils.sql
select label from utensils order by label;
