-- The fixed ingredient mappings in file order, for `load --append`.
--   duckdb foon.duckdb < queries/append/ingredient_mapping.sql
select object, state, to_object, to_state, line from ingredient_mapping order by rowid;
