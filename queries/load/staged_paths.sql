-- The paths of the staged sources, as given to the load (queries/load/staging.sql).
select distinct path from staged_sources order by path;
