-- The blocked objects of goal $goal (`blocked` from rules/reachability.dl), each with whether
-- some unit makes it (false: the kitchen must simply have it).
--   foonkb sql --db foon.duckdb -f queries/plan/blocked_objects.sql --param goal=42
select b.o as object_id, exists (select 1 from produces p where p.o = b.o) as has_producer
from blocked b
where b.g = $goal
order by b.o;
