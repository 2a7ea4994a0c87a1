-- What filling the choice table read (queries/plan/choice.sql and the six
-- queries/plan/candidates/*.sql views), dropped once it is full.
drop view if exists all_candidates;
drop view if exists candidates_idfs;
drop view if exists candidates_h1;
drop view if exists candidates_h2;
drop view if exists candidates_paper_idfs;
drop view if exists candidates_paper_h1;
drop view if exists candidates_paper_h2;
