-- The SQL parser's work tables (its batch's input included), once their rows are staged.
drop table if exists text_blocks;
drop table if exists text_problems;
drop table if exists text_units;
drop table if exists text_objects;
drop table if exists text_urls;
drop table if exists text_notes;
drop table if exists text_chunks;
drop table if exists text_offsets;
drop table if exists text_pieces;
