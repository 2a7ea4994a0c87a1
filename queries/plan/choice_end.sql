-- What filling the choice tables read (queries/plan/choice.sql), dropped once they are full.
drop table if exists unit_required_inputs;
drop view if exists all_candidates;
