-- The temp tables of a load (staging.sql, text_parse.sql, normalise.sql, fill.sql), dropped when
-- it ends, stored or not: a notebook's connection keeps nothing of them.
drop table if exists staged_sources;
drop table if exists staged_units;
drop table if exists staged_objects;
drop table if exists staged_warnings;
drop table if exists staged_listed;
drop table if exists staged_motion_rates;
drop table if exists keyed_objects;
drop table if exists foon_objects;
drop table if exists written_objects;
drop table if exists listed_objects;
drop table if exists all_objects;
drop table if exists occurrences;
drop table if exists occurrence_units;
drop table if exists first_occurrences;
drop macro if exists unbalanced;
-- The SQL parser's work tables, once their rows are staged.
drop table if exists text_nodes;
drop table if exists text_blocks;
drop table if exists text_problems;
drop table if exists text_units;
drop table if exists text_objects;
drop table if exists text_urls;
drop table if exists text_notes;
drop table if exists text_handed_back;
drop table if exists text_url_rows;
drop table if exists ordered_objects;
