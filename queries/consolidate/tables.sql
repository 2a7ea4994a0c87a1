-- The merges `foonkb consolidate` made (foonkb/llm/consolidate.py fills it, from
-- queries/consolidate/merges.sql): a temporary table on the knowledge base's connection, for SQL
-- to ask about (kb.sql("select * from consolidate_merges")).

-- One row per label a recipe's candidate trees write and the name foonkb consolidate reads it as (foonkb consolidate).
create temp table if not exists consolidate_merges (
    recipe varchar, -- the recipe's file, whose candidates write the label
    label varchar, -- the label as a candidate writes it (an object's, an ingredient's or a container's)
    name varchar, -- the name of the knowledge base or the recipe it is read as
    state varchar, -- a state word glued before the name (liquidwater: liquid), or null
    reason varchar -- why: exact, spelling, state, split, no split (a split refused) or empty (docs/llm-trees.md)
);
