-- The blocked objects of goal $goal (`blocked` from rules/reachability.dl).
--   foonkb sql --db foon.duckdb -f queries/plan/blocked_objects.sql --param goal=42
select b.o as object_id
from blocked b
where b.g = $goal
order by b.o;
