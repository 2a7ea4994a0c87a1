-- Where DuckDB spills for this connection (DB.tmp beside a database file, unless set): a foonkb
-- command that DuckDB does not let stop removes its own spill files there (foonkb/runtime/leftovers.py).
--   duckdb foon.duckdb < queries/catalog/temp_directory.sql
select current_setting('temp_directory') as temp_directory;
