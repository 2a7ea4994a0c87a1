-- After the SQL parser's last batch. text_files(source_id, path, recipe, unreadable) names the
-- files sent to it. Handed back to the Python parser: a file with a problem, a file with bytes
-- the script does not read, a file with no unit at all; their rows leave the staging tables.
-- The others become staged sources, with their '# Source:' lines in order.
insert into text_handed_back
select source_id from text_files
where unreadable or source_id not in (select source_id from staged_units);

delete from staged_units where source_id in (select source_id from text_handed_back);
delete from staged_objects where source_id in (select source_id from text_handed_back);
delete from staged_warnings where source_id in (select source_id from text_handed_back);

insert into staged_sources
select f.source_id, f.path, 'text', f.recipe,
       coalesce((select list(u.url order by u.chunk, u.piece, u.idx) from text_url_rows u where u.source_id = f.source_id), [])
from text_files f
where f.source_id not in (select source_id from text_handed_back)
order by f.source_id;
