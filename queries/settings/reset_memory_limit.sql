-- DuckDB's memory limit back to its default (80% of RAM).
reset memory_limit;
