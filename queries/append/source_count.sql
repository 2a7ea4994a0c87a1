-- How many files the stored knowledge base was loaded from: `load --append` numbers the new ones after them.
--   duckdb foon.duckdb < queries/append/source_count.sql
select count(*) from sources;
