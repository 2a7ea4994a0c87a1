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
-- The objects of each occurrence, as written: side 'input' or 'output', position from 0; and
-- their identity and second hash (below), where the stager computed them (the SQL parser does,
-- once per distinct object text); queries/load/normalise.sql computes the ones left null.
create or replace temp table staged_objects (
    source_id integer, block integer, side varchar, position integer, label varchar,
    states varchar[], ingredients varchar[], container varchar, flag integer,
    identity ubigint, check_hash ubigint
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

-- An object's identity (../shared/docs/reference-semantics.md, Identity): label, state set,
-- ingredient multiset, container, as one 64-bit hash (grouping and joining on it is several times
-- faster than on the lists), and a second hash of the same, taken in the other order, that tells a
-- collision of the first apart (queries/load/identity_collisions.sql). (A list of fewer than two
-- is its own sorted set.)
create or replace temp macro state_set(states) as
    case when len(states) < 2 then states else list_sort(list_distinct(states)) end;
create or replace temp macro ingredient_bag(ingredients) as
    case when len(ingredients) < 2 then ingredients else list_sort(ingredients) end;
create or replace temp macro object_identity(label, states, ingredients, container) as
    hash(label, state_set(states), ingredient_bag(ingredients), container);
create or replace temp macro object_check(label, states, ingredients, container) as
    hash(container, ingredient_bag(ingredients), state_set(states), label);

-- A bare tool: an object with no state, ingredient or container (objects.is_bare_tool; the
-- SQL parser's notes). It is never made, so a kitchen must have it.
create or replace temp macro bare_tool(states, ingredients, container) as
    len(states) = 0 and len(ingredients) = 0 and container is null;
