-- Set DuckDB's memory limit on this connection ($1: '3GB', '2.5 GiB', '50%', ...). Past it,
-- DuckDB spills to its temp directory (beside a database file: FILE.tmp) instead of growing.
set memory_limit = $1;
