-- Every table and view of the database's main schema, with its kind ('BASE TABLE' or 'VIEW'):
-- what a load checks before it replaces foonkb's own tables and leaves everything else alone.
-- (information_schema.tables gives the same rows; DuckDB's own catalog functions are a third faster.)
--   duckdb foon.duckdb < queries/catalog/relations.sql
select table_name as name, 'BASE TABLE' as kind
from duckdb_tables()
where database_name = current_database() and schema_name = 'main'
union all
select view_name, 'VIEW'
from duckdb_views()
where database_name = current_database() and schema_name = 'main' and not internal
order by name;
