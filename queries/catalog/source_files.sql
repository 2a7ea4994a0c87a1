-- How many source files the knowledge base was read from: `foonkb report` leaves out the questions
-- about each file (units_per_recipe, recipes_per_dish) when there is one, a merged FOON.
--   foonkb sql --db foon.duckdb --file queries/catalog/source_files.sql
select count(*) as files from sources;
