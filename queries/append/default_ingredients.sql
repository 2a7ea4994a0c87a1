-- The default ingredients in the order the file gave them, for `load --append`.
--   duckdb foon.duckdb < queries/append/default_ingredients.sql
select label from default_ingredients order by rowid;
