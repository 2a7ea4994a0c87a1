-- Every table and view of the database's main schema, with its kind ('BASE TABLE' or 'VIEW'):
-- what a load checks before it replaces foonkb's own tables and leaves everything else alone.
--   duckdb foon.duckdb < queries/catalog/relations.sql
select table_name as name, table_type as kind
from information_schema.tables
where table_catalog = current_database() and table_schema = 'main'
order by table_name;
