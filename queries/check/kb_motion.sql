-- kb_motion(motion) for rules/check.dl: every motion the knowledge base's units do or its motions file rates.
create or replace temp view check_kb_motion as select motion from motions;
