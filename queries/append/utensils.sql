-- The utensil labels in the order the utensils file gave them, for `load --append`.
--   duckdb foon.duckdb < queries/append/utensils.sql
select label from utensils order by rowid;
