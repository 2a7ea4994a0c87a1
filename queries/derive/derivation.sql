-- What `foonkb derive` stored: one row per table (the rules' outputs and the planner's choice
-- tables), its row count, the engine that made it ('sql' for the choice tables), the evaluation
-- time and when. A load drops exactly the tables listed here, with the knowledge base they
-- were derived from.
create or replace table derivation (
    relation   varchar,
    "rows"     bigint,
    engine     varchar,
    seconds    double,
    derived_at timestamp
);
