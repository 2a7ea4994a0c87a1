-- The sources of a stored knowledge base, staged for `load --append` (loader/loading.py): every
-- block of every file, each given its unit's objects as the unit's first occurrence wrote them,
-- and the skipped blocks and notes of its load. Normalising these with the new files gives the
-- same objects, units and ids as one load of all the files together (a duplicate occurrence
-- brings no object its first occurrence did not: identity is by sets). Done in SQL, so that
-- appending to millions of units does not rebuild them as Python records.
-- Needs the staging tables (queries/load/staging.sql) and queries/append/stored_objects.sql;
-- source ids stay the stored ones.

insert into staged_sources
select source_id, path, form, recipe, urls from sources order by source_id;

insert into staged_units
select us.source_id, us.block, us.line, u.motion, us.motion_tag, us.motion_times, us.starred
from unit_sources us join units u using (unit_id)
order by us.source_id, us.block;

insert into staged_objects
select us.source_id, us.block, w.side, w.position, o.label, o.states, o.ingredients, o.container,
       w.in_motion::integer, null, null
from unit_sources us
join unit_written w using (unit_id)
join stored_objects o using (object_id)
order by us.source_id, us.block, w.side, w.position;

-- Warnings are stored by path, skipped blocks before notes, each kind in file order.
insert into staged_warnings
select s.source_id, (row_number() over (partition by s.source_id, w.kind order by w.rowid) - 1)::integer,
       w.line, w.kind, w.message
from load_warnings w join sources s using (path);
