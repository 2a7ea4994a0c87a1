-- What filling the choice table read (queries/plan/choice.sql), dropped once it is full.
drop view if exists all_candidates;
