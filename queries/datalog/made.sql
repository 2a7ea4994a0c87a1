-- The tables an earlier `foonkb datalog --db` run stored, and whether a load or derive since made
-- them stale.
--   duckdb foon.duckdb < queries/datalog/made.sql
select relation, program, "rows", engine, made_at, stale from datalog_outputs order by relation;
