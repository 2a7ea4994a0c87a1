-- For the loaded kitchen: which goals it can reach, in how many rounds (the derived depth), and,
-- for those it cannot, how many objects block them and how many of those nothing makes.
-- Needs `foonkb derive`.
--   foonkb sql --db foon.duckdb --file queries/analytics/goal_reachability.sql
select
    g.label,
    exists (select 1 from reachable r where r.object_id = g.object_id) as reachable,
    (select d.rounds from depth d where d.object_id = g.object_id) as depth,
    (select count(*) from blocked b where b.goal_object_id = g.object_id) as blocked_objects,
    (select count(*) from missing m where m.goal_object_id = g.object_id) as missing_objects
from goals g
qualify row_number() over (partition by g.object_id order by g.goal_id) = 1
order by g.goal_id;
