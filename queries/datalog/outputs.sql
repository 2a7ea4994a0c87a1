-- One row per table `foonkb datalog PROGRAM --db KB` stored (an .output relation of your
-- program): the program, its row count, the engine, the time and when. Only tables listed here
-- may be replaced by a later `datalog --db` run (never foonkb's own tables, never a user's).
create table if not exists datalog_outputs (
    relation   varchar,               -- the table stored, named as the .output relation
    program    varchar,               -- the program's path, as given (<program> for one given as text, kb.datalog(text))
    "rows"     bigint,                -- its row count
    engine     varchar,               -- souffle or duckdb
    seconds    double,                -- the evaluation's time
    made_at    timestamp,             -- when it was stored
    stale      boolean default false  -- true once a later load or derive changed the tables the program may have read
);
