-- After each batch of the SQL parser (queries/load/text_parse.sql): its rows into the staging
-- tables, the files it found a problem in remembered (text_finish.sql removes their rows).
insert into staged_units
select source_id, block, line, motion, motion_tag, motion_times, starred from text_units;

insert into staged_objects
select source_id, block, side, position, label, states, ingredients, container, flag, identity, check_hash
from text_objects;

insert into staged_warnings select source_id, seq, line, kind, message from text_notes;

insert into text_url_rows select source_id, chunk, piece, idx, url from text_urls;

insert into text_handed_back select source_id from text_problems;
