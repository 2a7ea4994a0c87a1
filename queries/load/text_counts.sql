-- The blocks and notes each file of the batch staged: where the next batch's numbering goes on.
select source_id, count(*) as blocks,
       (select count(*) from text_notes n where n.source_id = u.source_id) as notes
from text_units u group by source_id;
