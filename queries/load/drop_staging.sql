-- The temp tables of a load (staging.sql, text_parse.sql, normalise.sql, fill.sql), dropped when
-- it ends, stored or not: a notebook's connection keeps nothing of them. The SQL parser's own
-- tables go with text_drop.sql and text_end.sql (loader/stage.py, drop_staging).
drop table if exists staged_sources;
drop table if exists staged_units;
drop table if exists staged_objects;
drop table if exists staged_warnings;
drop table if exists staged_listed;
drop table if exists staged_motion_rates;
drop table if exists keyed_objects;
drop table if exists foon_objects;
drop table if exists written_objects;
drop table if exists listed_keyed;
drop table if exists listed_new_objects;
drop table if exists listed_objects;
drop table if exists all_objects;
drop table if exists occurrences;
drop table if exists occurrence_units;
drop table if exists first_occurrences;
drop macro if exists unbalanced;
drop macro if exists object_identity;
drop macro if exists object_check;
drop macro if exists state_set;
drop macro if exists ingredient_bag;
drop macro if exists appearance;
drop macro if exists bad_state_line;
drop macro if exists reading;
drop macro if exists bare_tool;
drop table if exists ordered_objects;
drop view if exists stored_objects;
