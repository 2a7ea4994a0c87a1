-- The chunks of one batch of the SQL parser (loader/text_sql.py), from its bound lists: files
-- cut at separator lines, each chunk with its source id, number and first line.
-- queries/load/text_parse.sql reads them; text_drop.sql drops them.
create or replace temp table text_chunks as
select unnest($source_ids::integer[]) as source_id, unnest($chunks::integer[]) as chunk,
       unnest($first_lines::bigint[]) as first_line, unnest($contents::varchar[]) as content;
