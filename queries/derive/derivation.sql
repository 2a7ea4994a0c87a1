-- What `foonkb derive` stored: one row per table (the rules' outputs and the planner's choice
-- tables), its row count, the engine that made it ('sql' for the choice tables), the evaluation
-- time, when, and the fingerprint of the base tables it was derived from
-- (queries/derive/fingerprint.sql). A load drops exactly the tables listed here, with the
-- knowledge base they were derived from; planning refuses them when the fingerprint differs.
create or replace table derivation (
    relation         varchar,
    "rows"           bigint,
    engine           varchar,
    seconds          double,
    derived_at       timestamp,
    base_fingerprint ubigint
);
