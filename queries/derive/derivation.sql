-- What `foonkb derive` stored: one row per table (the rules' outputs and the planner's choice
-- tables), its row count, the engine that made it ('sql' for the choice tables), the evaluation
-- time, when, and the fingerprint of the base tables it was derived from
-- (queries/derive/fingerprint.sql). A load drops exactly the tables listed here, with the
-- knowledge base they were derived from. `stale` is set when `foonkb sql --write` changed the base
-- tables since (it compares the fingerprint before it commits); planning refuses stale tables.
create or replace table derivation (
    relation         varchar,
    "rows"           bigint,
    engine           varchar,
    seconds          double,
    derived_at       timestamp,
    base_fingerprint ubigint,
    stale            boolean default false
);
