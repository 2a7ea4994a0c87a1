-- The definition of one view of the main schema: how a load tells its own object_text view from a
-- user's view of that name (which it leaves alone and refuses to replace).
select sql from duckdb_views()
where database_name = current_database() and schema_name = 'main' and view_name = $name;
