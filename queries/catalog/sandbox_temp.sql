-- Before queries/catalog/sandbox.sql: DuckDB's spill files go to $dir, a new private folder that
-- foonkb removes when the command ends. DuckDB lets a query read and write its temp directory
-- even with external access off, and the default one, DB.tmp beside the database, may be a
-- user's folder or a link to anywhere.
set temp_directory = $dir;
