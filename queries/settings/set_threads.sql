-- Set DuckDB's number of threads on this connection ($1: a whole number, 1 or more).
set threads = $1;
