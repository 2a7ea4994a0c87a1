-- The tables `foonkb derive` stored (it lists each in `derivation`): a load replaces them with the
-- knowledge base they were derived from.
--   duckdb foon.duckdb < queries/catalog/derived_tables.sql
select distinct relation from derivation order by relation;
