-- The merges `foonkb consolidate` made (foonkb/consolidate.py fills it, from
-- queries/consolidate/merges.sql): a temporary table on the knowledge base's connection, for SQL
-- to ask about (kb.sql("select * from consolidate_merges")).
-- consolidate_merges(recipe, label, name, state, reason): in the candidates of the recipe (its
-- file), `label` is read as the name `name` (with the glued state `state`, or null), because of
-- `reason`: exact, spelling, state or empty (see merges.sql).
create temp table if not exists consolidate_merges (recipe varchar, label varchar, name varchar, state varchar, reason varchar);
