-- The blocked objects of goal $goal (`blocked` from rules/reachability.dl).
--   foonkb sql --db foon.duckdb -f queries/plan/blocked_objects.sql --param goal=42
select b.object as object_id
from blocked b
where b.goal = $goal
order by b.object;
