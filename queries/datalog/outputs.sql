-- What `foonkb datalog PROGRAM --db KB` stored: one row per table it wrote, the program that made
-- it, its row count, the engine, the evaluation time and when. Only tables listed here may be
-- replaced by a later `datalog --db` run (never foonkb's own tables, never a user's). `stale` is
-- set when a later `foonkb load` or `foonkb derive` changed the tables the program may have read.
create table if not exists datalog_outputs (
    relation   varchar,
    program    varchar,
    "rows"     bigint,
    engine     varchar,
    seconds    double,
    made_at    timestamp,
    stale      boolean default false
);
