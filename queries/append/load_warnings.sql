-- The blocks an earlier load skipped (--skip-bad-blocks), for `load --append`.
--   duckdb foon.duckdb < queries/append/load_warnings.sql
select path, line, kind, message from load_warnings order by rowid;
