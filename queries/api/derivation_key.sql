-- What the stored derivation is, in one row, for a notebook's KnowledgeBase to know whether the
-- planner it made still reads the same derived tables (foonkb/api.py): the base fingerprint derive
-- recorded, the stale mark `foonkb sql --write` sets, when it ran, and how many tables it stored.
select max(base_fingerprint), bool_or(stale), max(derived_at), count(*) from derivation;
