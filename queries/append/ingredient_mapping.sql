-- The fixed ingredient mappings in file order, for `load --append`.
--   duckdb foon.duckdb < queries/append/ingredient_mapping.sql
select label, state, to_label, to_state, line from ingredient_mapping order by rowid;
