-- Every source file in load order, with its blocks in file order (each a unit id and where it
-- was written), for `load --append`.
--   duckdb foon.duckdb < queries/append/sources.sql
select s.path, s.form, s.recipe, s.urls,
       coalesce(
           (select list((us.unit_id, us.line, us.motion_tag, us.motion_times, us.starred) order by us.block)
            from unit_sources us where us.source_id = s.source_id),
           []
       ) as occurrences
from sources s
order by s.source_id;
