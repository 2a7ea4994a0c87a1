-- The trees `foonkb check` reads, as facts with their provenance (foonkb/llm/check.py fills them; the
-- rules, rules/check.dl, read them under the names rules/reachability.dl gives its base relations).
-- Temporary tables on the knowledge base's connection: after a check, SQL can ask about them
-- (kb.sql("select * from check_defects")); the next check replaces them. Every id here is the
-- check's own, numbered for this check (a tree-local id): check_objects.object_id is not
-- objects.object_id; check_objects.kb_object_id is the knowledge base's, where it holds the object.

-- One row per tree checked: its name, the file it was read from and its recipe file (foonkb check).
create or replace temp table check_trees (
    tree varchar, -- the tree's name, as the defects name it (its path as given)
    path varchar, -- the file the tree was read from
    recipe varchar -- the recipe file given with it (null: none)
);
-- One row per step of a checked tree (foonkb check): each step is a unit of the check.
create or replace temp table check_steps (
    unit_id integer, -- the step's unit, numbered for this check (-> check_inputs, check_outputs; not units.unit_id)
    tree varchar, -- the tree it is a step of (-> check_trees.tree)
    "number" integer, -- its place in the tree, from 1
    motion varchar, -- the motion the step does
    line integer -- the line of the tree's file the step opens on
);
-- One row per input of a checked step, as written, each object once (foonkb check).
create or replace temp table check_inputs (
    unit_id integer, -- the step (-> check_steps.unit_id)
    position integer, -- the input's place among the step's inputs, from 0
    object_id integer -- the object, numbered for this check (-> check_objects.object_id; not objects.object_id)
);
-- One row per output of a checked step, as written, each object once (foonkb check).
create or replace temp table check_outputs (
    unit_id integer, -- the step (-> check_steps.unit_id)
    position integer, -- the output's place among the step's outputs, from 0
    object_id integer -- the object, numbered for this check (-> check_objects.object_id; not objects.object_id)
);
-- One row per distinct object of the checked trees (foonkb check), numbered for this check.
create or replace temp table check_objects (
    object_id integer, -- the object's id in this check (tree-local: not objects.object_id)
    label varchar, -- what it is, as the tree writes it
    container varchar, -- what it is in ('' for nothing)
    text varchar, -- the object as check prints it (banana (sliced) in [bowl])
    kb_object_id integer -- the knowledge base's object that is the same object (-> objects.object_id; null: it has none)
);
-- One row per state of an object of the checked trees (foonkb check).
create or replace temp table check_object_states (
    object_id integer, -- the object (-> check_objects.object_id)
    state varchar -- a state it is in
);
-- One row per ingredient of an object of the checked trees, in order (foonkb check).
create or replace temp table check_object_ingredients (
    object_id integer, -- the object (-> check_objects.object_id)
    position integer, -- the ingredient's place in the object's list, from 0
    ingredient varchar -- what the object contains
);
-- One row per ingredient the recipe of a checked tree lists (foonkb check): what the cook may bring.
create or replace temp table check_listed (
    tree varchar, -- the tree whose recipe lists it (-> check_trees.tree)
    label varchar, -- the ingredient
    state varchar, -- the state the recipe lists it in ('' for none)
    line integer -- the ingredient's line in the recipe's file
);
-- One row per object of the checked trees that the knowledge base's kitchen holds (foonkb check;
-- the same object as foonkb validate decides it).
create or replace temp table check_kitchen (
    object_id integer -- the object (-> check_objects.object_id)
);
-- One row per single food and state the knowledge base's kitchen holds it in (foonkb check): a
-- form the cook may bring the food in, processed or not.
create or replace temp table check_kitchen_forms (
    label varchar, -- the food (no ingredients, no utensil)
    state varchar -- a state the kitchen holds it in
);
-- One row per state the knowledge base has (foonkb check): some object of its units or of its kitchen is in it; any other state is unknown.
create or replace temp table check_kb_states (
    state varchar -- the state
);
