-- What earlier batches of the SQL parser staged of each file of this batch: its numbering of
-- blocks and notes goes on from there (loader/text_sql.py; read by text_parse.sql).
create or replace temp table text_offsets as
select unnest($source_ids::integer[]) as source_id, unnest($blocks::integer[]) as blocks,
       unnest($notes::integer[]) as notes;
