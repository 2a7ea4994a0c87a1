-- The temporary tables of this connection, by name: what the Datalog evaluator drops of its own
-- once a program's outputs are stored (foonkb/datalog/evaluate.py).
--   duckdb foon.duckdb < queries/catalog/temp_tables.sql
select table_name from duckdb_tables() where database_name = 'temp';
