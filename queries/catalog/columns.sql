-- The columns of every table and view of the main schema, in order, with their types: what
-- `open_database` compares with the tables schema.sql creates, so a foreign file is refused in
-- one line rather than failing later inside a query.
select table_name, list(column_name || ' ' || data_type order by ordinal_position) as columns
from information_schema.columns
where table_catalog = current_database() and table_schema = 'main'
group by table_name;
