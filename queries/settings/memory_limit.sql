-- DuckDB's memory limit on this connection, as it prints it ('18.8 GiB'); a value it reads back.
select current_setting('memory_limit');
