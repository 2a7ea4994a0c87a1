-- Candidates under paper-idfs: every unit that produces the object, all equally preferred, so
-- the choice is the first producer in unit order (../shared/docs/reference-semantics.md: the
-- paper's IDFS never used its depth bound, so it is this first-candidate search).
-- Defines the temporary view `candidates_paper_idfs(object_id, unit_id, preference)`; lower is preferred.
--   foonkb sql --db foon.duckdb --file queries/plan/candidates/paper-idfs.sql "from candidates_paper_idfs limit 5"
create or replace temp view candidates_paper_idfs as
select p.object_id, p.unit_id, 0.0 as preference
from produces p;
