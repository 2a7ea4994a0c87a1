-- The files the SQL parser leaves to the Python parser (queries/load/text_parse.sql).
select source_id from text_problems order by source_id;
