-- Every column of the main schema's tables, in order, with its type and comment.
--   duckdb foon.duckdb < queries/catalog/column_comments.sql
select c.table_name, c.column_name, c.data_type, c.comment
from duckdb_columns() c
join duckdb_tables() t on t.database_name = c.database_name and t.schema_name = c.schema_name and t.table_name = c.table_name
where c.database_name = current_database() and c.schema_name = 'main'
order by c.table_name, c.column_index;
