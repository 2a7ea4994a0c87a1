-- The trees `foonkb check` reads, as facts with their provenance (foonkb/check.py fills them; the
-- rules, rules/check.dl, read them under the names rules/reachability.dl gives its base relations).
-- Temporary tables on the knowledge base's connection: after a check, SQL can ask about them
-- (kb.sql("select * from check_defects")); the next check replaces them.

-- check_trees(tree, path, recipe): each tree checked, the file it was read from and its recipe file.
create or replace temp table check_trees (tree varchar, path varchar, recipe varchar);
-- check_steps(unit_id, tree, number, motion, line): step `number` (from 1) of the tree, the line it opens on.
create or replace temp table check_steps (unit_id integer, tree varchar, "number" integer, motion varchar, line integer);
-- check_inputs(unit_id, position, object_id): the step's inputs, as written (each object once).
create or replace temp table check_inputs (unit_id integer, position integer, object_id integer);
-- check_outputs(unit_id, position, object_id): the step's outputs, as written (each object once).
create or replace temp table check_outputs (unit_id integer, position integer, object_id integer);
-- check_objects(object_id, label, container, text): each distinct object of the trees ('' for no container).
create or replace temp table check_objects (object_id integer, label varchar, container varchar, text varchar);
-- check_object_states(object_id, state): the object's states.
create or replace temp table check_object_states (object_id integer, state varchar);
-- check_object_ingredients(object_id, position, ingredient): the object's ingredients, in order.
create or replace temp table check_object_ingredients (object_id integer, position integer, ingredient varchar);
-- check_listed(tree, label, state, line): the ingredients the tree's recipe lists, in the state it
-- lists them in ('' for none), and the ingredient's line in the recipe.
create or replace temp table check_listed (tree varchar, label varchar, state varchar, line integer);
-- check_kitchen_forms(label, state): the knowledge base's kitchen holds a single food `label`
-- (no ingredients) in that state: a form the cook may bring the food in.
create or replace temp table check_kitchen_forms (label varchar, state varchar);
-- check_kitchen(object_id): the knowledge base's kitchen holds the object (foonkb validate's identity).
create or replace temp table check_kitchen (object_id integer);
