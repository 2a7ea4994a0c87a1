-- The storage version of the database file this connection works on (e.g. 'v1.0.0+': any DuckDB
-- client from 1.0 on opens it). foonkb creates its files at version 1.0.
--   duckdb foon.duckdb < queries/catalog/storage_version.sql
select tags['storage_version'] as storage_version
from duckdb_databases()
where database_name = current_database();
