-- kb_motion(motion) for rules/check.dl: every motion the knowledge base's units do or its motions file rates.

-- One row per motion the knowledge base knows (foonkb check): its units do it or its motions file rates it.
-- column motion: the motion (-> motions.motion)
create or replace temp table check_kb_motion as
select motion from motions;
