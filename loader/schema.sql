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

-- One row per file the FOON was read from.
create table sources (
    source_id   integer primary key,
    path        varchar not null,      -- absolute, as the load resolved the path it was given
    form        varchar not null,      -- 'text' (simple, numbered or lab form) or 'json'
    recipe      varchar not null,      -- file name without extension
    urls        varchar[] not null     -- '# Source:' lines of the lab form
);

-- One row per distinct object (label, set of states, multiset of ingredients, container): its
-- label, container, and the flags the rules and queries need.
create table objects (
    object_id    integer not null,     -- key
    label        varchar not null,     -- what it is: egg, mixing bowl
    container    varchar,              -- null when the object is in no container
    is_bare_tool boolean not null,     -- no state, ingredient or container: never produced
    in_foon      boolean not null      -- false for kitchen items, goals and dishes no unit mentions
);

-- One row per state of an object, in the order first written.
create table object_states (
    object_id integer not null,             -- -> objects
    position  integer not null,             -- 0-based, as first written
    state     varchar not null              -- a state (chopped) or a relation and its argument (under [cooking pan])
    -- key: (object_id, position)
);

-- One row per ingredient an object contains, in order; an ingredient may repeat (identity is a
-- multiset).
create table object_ingredients (
    object_id  integer not null,             -- -> objects
    position   integer not null,             -- 0-based, as first written
    ingredient varchar not null              -- the label of what it contains
    -- key: (object_id, position)
);

-- One row per motion the FOON uses or the motions file rates, with its success rate.
create table motions (
    motion       varchar primary key,
    success_rate double                -- the robot's success rate (motion.txt), 0 to 1; null: unrated
);

-- One row per distinct functional unit (motion, set of inputs, set of outputs), numbered in
-- order of first appearance.
create table units (
    unit_id   integer not null,     -- key
    motion    varchar not null,             -- -> motions
    n_inputs  integer not null,             -- input objects as first written, repeats included
    n_outputs integer not null              -- output objects as first written, repeats included
);

-- One row per input object of a unit, with its position (0-based, as first written; each object
-- once).
create table unit_inputs (
    unit_id   integer not null,             -- -> units
    position  integer not null,             -- 0-based, as first written
    object_id integer not null,             -- -> objects
    in_motion boolean                  -- the lab form's flag, where the first occurrence has one
    -- key: (unit_id, position)
);

-- One row per output object of a unit, with its position (each object once).
create table unit_outputs (
    unit_id   integer not null,             -- -> units
    position  integer not null,             -- 0-based, as first written
    object_id integer not null,             -- -> objects
    in_motion boolean                  -- the lab form's flag, where the first occurrence has one
    -- key: (unit_id, position)
);

-- One row per object line of a unit as its first occurrence wrote it, repeats and order included
-- (the universal FOON lists some inputs twice): what the FOON writer prints, so a paper-mode
-- output file has the lines the paper's tool wrote. unit_inputs and unit_outputs hold the same
-- objects once each, which is what identity and the rules use.
create table unit_written (
    unit_id   integer not null,             -- -> units
    side      varchar not null,             -- 'input' or 'output'
    position  integer not null,             -- 0-based, as written
    object_id integer not null,             -- -> objects
    in_motion boolean                  -- the lab form's flag, as written
    -- key: (unit_id, side, position)
);

-- Provenance: one row per block of a file, a block that repeats an earlier unit included.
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

-- One row per utensil label (utensils.txt): what the required-input rule reads.
create table utensils (
    label varchar primary key          -- a label of the utensils file (bowl, knife)
);

-- One row per item of the kitchen file, in file order; several items may name the same object.
create table kitchen_items (
    item_id   integer primary key,     -- the item's number in file order, from 0 (not an object id)
    object_id integer not null,             -- -> objects
    in_foon   boolean not null,        -- false: the FOON never mentions this object
    line      integer not null,        -- its line in the kitchen file
    source    varchar not null         -- the kitchen file's absolute path
);

-- One row per goal of the goals file, in file order. goal_id numbers the goal, object_id is its
-- object: the derived tables name a goal by its object (blocked.goal_object_id = goals.object_id).
create table goals (
    goal_id   integer primary key,     -- the goal's number in file order, from 0 (not an object id)
    object_id integer not null,             -- -> objects: the goal's object, what blocked.goal_object_id and missing.goal_object_id hold
    label     varchar not null,        -- the object's label
    in_foon   boolean not null,        -- false: the FOON never mentions this object
    line      integer not null,        -- its line in the goals file
    source    varchar not null         -- the goals file's absolute path
);

-- One row per thing a load left out or wants you to know, so it never hides either: 'skipped block' (a
-- block --skip-bad-blocks left out: no motion, two motions, no input objects) or 'note' (kept
-- as written: a unit with no outputs, a bare tool among a unit's outputs that it did not take in).
create table load_warnings (
    path    varchar not null,          -- the file's absolute path
    line    integer not null,          -- the line the block or object starts at
    kind    varchar not null,          -- 'skipped block' or 'note'
    message varchar not null           -- what it is, in one line
);

-- One row per name a recipe's "type" may take (recipe_category.json), by category, in the order the category's key gives them. A name may stand in several categories.
create table dish_types (
    category_id integer not null,      -- the category, numbered in file order
    position    integer not null,      -- the name's place in the category's key
    type        varchar not null,      -- the name (salad, stir-fry)
    primary key (category_id, position)
);

-- One row per known dish of a category (recipe_category.json), in file order: the reference dishes
-- `foonkb adapt` chooses among. A dish the FOON lacks gets an object of its own (in_foon false).
create table dishes (
    category_id integer not null,      -- -> dish_types.category_id
    position    integer not null,      -- the dish's place in its category
    object_id   integer not null,             -- -> objects
    in_foon     boolean not null,      -- false: the FOON never mentions this object
    line        integer not null,      -- its line in recipe_category.json
    source      varchar not null,      -- the file's absolute path
    primary key (category_id, position)
);

-- One row per ingredient an adapted dish keeps whether or not the recipe lists it
-- (default_ingredients.txt).
create table default_ingredients (
    label varchar primary key          -- the ingredient's label (salt, water)
);

-- One row per fixed mapping of a recipe's (object, state) to the FOON's name for it
-- (default_ingredient_mapping.json).
create table ingredient_mapping (
    object    varchar not null,        -- the recipe's object
    state     varchar not null,        -- the recipe's state, as the file's key writes it
    to_object varchar not null,        -- the FOON's label for it
    to_state  varchar,                 -- the FOON's state; null: any state
    line      integer not null,        -- its line in the mapping file
    primary key (object, state)
);

-- One row per side file the load took, by role (kitchen, goals, utensils, motions, dishes, default
-- ingredients, ingredient mapping): what
-- `foonkb load --append` keeps unless told otherwise.
create table sidecars (
    role varchar primary key,          -- kitchen, goals, utensils, motions, dishes, default ingredients or ingredient mapping
    path varchar not null              -- the file's absolute path
);
