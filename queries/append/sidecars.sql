-- The side files the load took, by role, for `load --append` (it keeps them unless told otherwise).
--   duckdb foon.duckdb < queries/append/sidecars.sql
select role, path from sidecars order by role;
