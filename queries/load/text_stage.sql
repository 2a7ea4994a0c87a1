-- The files the SQL parser read whole (queries/load/text_parse.sql) into the staging tables;
-- the ones in text_problems are left to the Python parser. text_files(source_id, path, recipe)
-- names them.
insert into staged_sources
select f.source_id, f.path, 'text', f.recipe, coalesce(u.urls, [])
from text_files f left join text_urls u using (source_id)
where f.source_id not in (select source_id from text_problems)
order by f.source_id;

insert into staged_units
select source_id, block, line, motion, motion_tag, motion_times, starred from text_units;

insert into staged_objects
select source_id, block, side, position, label, states, ingredients, container, flag from text_objects;

insert into staged_warnings select source_id, seq, line, kind, message from text_notes;
