-- One row per table `foonkb derive` stored (the rules' outputs and the planner's choice tables):
-- how many rows, which engine made it, how long it took, when, and from which base tables. A
-- load drops exactly the tables listed here, with the knowledge base they were derived from.
create or replace table derivation (
    relation         varchar,               -- the table derive stored
    "rows"           bigint,                -- its row count
    engine           varchar,               -- souffle or duckdb for the rules' outputs, 'sql' for the choice tables
    seconds          double,                -- the evaluation's time
    derived_at       timestamp,             -- when derive stored it
    base_fingerprint ubigint,               -- the base tables it was derived from (queries/derive/fingerprint.sql)
    stale            boolean default false  -- true once `foonkb sql --write` changed the base tables since: planning refuses it
);
