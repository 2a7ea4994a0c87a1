-- Every table of the main schema with its comment (foonkb writes one on each of its tables).
--   duckdb foon.duckdb < queries/catalog/table_comments.sql
select table_name, comment
from duckdb_tables()
where database_name = current_database() and schema_name = 'main'
order by table_name;
