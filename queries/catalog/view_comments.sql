-- Every view of the main schema with its comment (foonkb's object_text, and any of yours).
--   duckdb foon.duckdb < queries/catalog/view_comments.sql
select view_name, comment
from duckdb_views()
where database_name = current_database() and schema_name = 'main' and not internal
order by view_name;
