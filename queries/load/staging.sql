-- The staging tables of a load (loader/stage.py): every parsed unit occurrence, whichever parser
-- read it, before identity and deduplication (queries/load/normalise.sql). Temp tables, gone
-- when the load's connection closes; the knowledge base never holds them.

-- The files, in load order.
create or replace temp table staged_sources (
    source_id integer, path varchar, form varchar, recipe varchar, urls varchar[]
);
-- One row per unit occurrence (block) of every file; block is its ordinal in the file, from 0.
create or replace temp table staged_units (
    source_id integer, block integer, line integer, motion varchar,
    motion_tag varchar, motion_times varchar, starred boolean
);
-- The objects of each occurrence, as written: side 'input' or 'output', position from 0.
create or replace temp table staged_objects (
    source_id integer, block integer, side varchar, position integer, label varchar,
    states varchar[], ingredients varchar[], container varchar, flag integer
);
-- What the parsers skipped or noted, per file in order ('skipped block' or 'note').
create or replace temp table staged_warnings (
    source_id integer, seq integer, line integer, kind varchar, message varchar
);
-- Kitchen items, goals and dishes (list 'kitchen', 'goals' or 'dishes'), in load order: their
-- objects get ids after every FOON object.
create or replace temp table staged_listed (
    list varchar, seq integer, label varchar, states varchar[], ingredients varchar[], container varchar,
    line integer, source varchar, category_id integer, position integer
);
-- The motions file's success rates.
create or replace temp table staged_motion_rates (motion varchar, success_rate double);
