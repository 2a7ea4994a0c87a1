-- Every column of the main schema's tables and views, in order, with its type and comment.
--   duckdb foon.duckdb < queries/catalog/column_comments.sql
select table_name, column_name, data_type, comment
from duckdb_columns()
where database_name = current_database() and schema_name = 'main'
order by table_name, column_index;
