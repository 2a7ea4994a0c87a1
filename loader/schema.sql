-- foonkb knowledge base schema: the base relations the loader writes.
--
-- Run by `foonkb load` inside the load's transaction; safe to read with any DuckDB client:
--   duckdb foon.duckdb -c "select motion, count(*) from units group by all order by 2 desc"
-- Ids are dense integers from 0. Object ids follow first appearance in the FOON (units in file
-- order; inputs, then outputs); kitchen items, goals and dishes the FOON lacks come after them.
-- Columns marked "-> table" hold that table's key (not declared as foreign keys, so a load can
-- drop and refill tables freely). The keys of the tables that grow with the FOON (objects, their
-- states and ingredients, units and their objects) are marked "key" and not declared as primary
-- keys: DuckDB would build and store an index for each, which nothing reads by, and which slows a
-- large load and its commit; a test checks that they are unique.
-- Derived relations (reachable, feasible, depth, ...) are written by `foonkb derive`, not here.

-- Files the FOON was read from: one row per file.
create table sources (
    source_id   integer primary key,
    path        varchar not null,      -- absolute, as the load resolved the path it was given
    form        varchar not null,      -- 'text' (simple, numbered or lab form) or 'json'
    recipe      varchar not null,      -- file name without extension
    urls        varchar[] not null     -- '# Source:' lines of the lab form
);

-- Distinct objects: label, container, and the flags the rules and queries need.
create table objects (
    object_id    integer not null,     -- key
    label        varchar not null,
    container    varchar,              -- null when the object is in no container
    is_bare_tool boolean not null,     -- no state, ingredient or container: never produced
    in_foon      boolean not null      -- false for kitchen items, goals and dishes no unit mentions
);

-- The states of each object, in the order first written.
create table object_states (
    object_id integer not null,             -- -> objects
    position  integer not null,
    state     varchar not null
    -- key: (object_id, position)
);

-- The ingredients of each object, in order; an ingredient may repeat (identity is a multiset).
create table object_ingredients (
    object_id  integer not null,             -- -> objects
    position   integer not null,
    ingredient varchar not null
    -- key: (object_id, position)
);

-- Every motion the FOON uses or the motions file rates, with its success rate (null: unrated).
create table motions (
    motion       varchar primary key,
    success_rate double
);

-- Distinct functional units, numbered in order of first appearance.
create table units (
    unit_id   integer not null,     -- key
    motion    varchar not null,             -- -> motions
    n_inputs  integer not null,
    n_outputs integer not null
);

-- Inputs of each unit with their position (0-based, as first written; each object once).
create table unit_inputs (
    unit_id   integer not null,             -- -> units
    position  integer not null,
    object_id integer not null,             -- -> objects
    in_motion boolean                  -- the lab form's flag, where the first occurrence has one
    -- key: (unit_id, position)
);

-- Outputs of each unit with their position.
create table unit_outputs (
    unit_id   integer not null,             -- -> units
    position  integer not null,
    object_id integer not null,             -- -> objects
    in_motion boolean
    -- key: (unit_id, position)
);

-- Each unit's objects exactly as its first occurrence wrote them, repeats and order included
-- (the universal FOON lists some inputs twice): what the FOON writer prints, so a paper-mode
-- output file has the lines the paper's tool wrote. unit_inputs and unit_outputs hold the same
-- objects once each, which is what identity and the rules use.
create table unit_written (
    unit_id   integer not null,             -- -> units
    side      varchar not null,             -- 'input' or 'output'
    position  integer not null,             -- 0-based, as written
    object_id integer not null,             -- -> objects
    in_motion boolean
    -- key: (unit_id, side, position)
);

-- Provenance: every block of every file, duplicates of an earlier unit included.
create table unit_sources (
    unit_id      integer not null,             -- -> units
    source_id    integer not null,             -- -> sources
    line         integer not null,     -- first line of the block
    block        integer not null,     -- ordinal of the block in its file, from 0
    motion_tag   varchar,              -- lab motion id (the 54 of M54) or line number tag
    motion_times varchar,              -- lab start and end times, TAB-separated, as written
    starred      boolean not null      -- motion written with a star (pour*)
    -- key: (source_id, block)
);

-- Labels of utensils (utensils.txt): used by the required-input rule.
create table utensils (
    label varchar primary key
);

-- Kitchen items, in file order; several items may name the same object.
create table kitchen_items (
    item_id   integer primary key,
    object_id integer not null,             -- -> objects
    in_foon   boolean not null,        -- false: the FOON never mentions this object
    line      integer not null,
    source    varchar not null
);

-- Goals, in file order.
create table goals (
    goal_id   integer primary key,
    object_id integer not null,             -- -> objects
    label     varchar not null,
    in_foon   boolean not null,
    line      integer not null,
    source    varchar not null
);

-- What a load left out or wants you to know, so it never hides either: 'skipped block' (a
-- block --skip-bad-blocks left out: no motion, two motions, no input objects) or 'note' (kept
-- as written: a unit with no outputs, a bare tool among a unit's outputs that it did not take in).
create table load_warnings (
    path    varchar not null,
    line    integer not null,
    kind    varchar not null,
    message varchar not null
);

-- Dish types of recipe adaptation (recipe_category.json): the names a recipe's "type" may take,
-- by category, in the order the category's key gives them. A name may stand in several categories.
create table dish_types (
    category_id integer not null,
    position    integer not null,
    type        varchar not null,
    primary key (category_id, position)
);

-- The known dishes of each category (recipe_category.json), in file order: the reference dishes
-- `foonkb adapt` chooses among. A dish the FOON lacks gets an object of its own (in_foon false).
create table dishes (
    category_id integer not null,
    position    integer not null,
    object_id   integer not null,             -- -> objects
    in_foon     boolean not null,
    line        integer not null,
    source      varchar not null,
    primary key (category_id, position)
);

-- Ingredients an adapted dish keeps whether or not the recipe lists them (default_ingredients.txt).
create table default_ingredients (
    label varchar primary key
);

-- Fixed mappings of a recipe's (object, state) to the FOON's name for it
-- (default_ingredient_mapping.json); to_state null: any state.
create table ingredient_mapping (
    object    varchar not null,
    state     varchar not null,
    to_object varchar not null,
    to_state  varchar,
    line      integer not null,
    primary key (object, state)
);

-- The side files the load took, by role (kitchen, goals, utensils, motions, dishes, default
-- ingredients, ingredient mapping): what
-- `foonkb load --append` keeps unless told otherwise.
create table sidecars (
    role varchar primary key,
    path varchar not null
);
