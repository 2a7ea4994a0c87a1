-- DuckDB's number of threads on this connection (its default: one per core).
select current_setting('threads');
