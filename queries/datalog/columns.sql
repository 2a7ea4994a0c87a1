-- The columns of one table or view of the main schema, in order, with their types: how
-- `datalog --db` matches a relation's declared attributes to the columns it reads.
select column_name, data_type
from information_schema.columns
where table_catalog = current_database() and table_schema = 'main' and lower(table_name) = lower($name)
order by ordinal_position;
