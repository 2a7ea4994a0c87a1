-- The files the SQL parser leaves to the Python parser (queries/load/text_finish.sql).
select distinct source_id from text_handed_back order by source_id;
