-- The database unqualified names resolve in: `foonkb sql --write` reads it before the script runs
-- and makes it current again after (a script's USE or SET search_path may have moved away), so
-- the staleness check reads the knowledge base's own tables.
select current_database();
