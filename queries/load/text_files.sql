-- The files sent to the SQL parser (loader/text_sql.py), for text_finish.sql: source id, path,
-- recipe name, and whether their bytes were ones the script does not read.
create or replace temp table text_files as
select unnest($source_ids::integer[]) as source_id, unnest($paths::varchar[]) as path,
       unnest($recipes::varchar[]) as recipe, unnest($unreadable::boolean[]) as unreadable;
