-- The columns of foonkb's record tables ($names: derivation, datalog_outputs) where the main
-- schema has them, in order with their types, as queries/catalog/columns.sql names them
-- (foonkb.runtime.database.record_table_problems). DuckDB's catalog function, not information_schema: it
-- runs before every plan of a notebook, and is several times faster.
select table_name, list(column_name || ' ' || data_type order by column_index) as columns
from duckdb_columns()
where database_name = current_database() and schema_name = 'main' and table_name in (select unnest($names::varchar[]))
group by table_name;
