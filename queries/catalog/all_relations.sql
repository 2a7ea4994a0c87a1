-- The name of every table and view the connection sees, temporary ones and other attached
-- databases' included (DuckDB's own views, information_schema's and the like, left out).
--   duckdb foon.duckdb < queries/catalog/all_relations.sql
select table_name as name from duckdb_tables()
union all
select view_name from duckdb_views() where not internal;
