-- The blocked objects of $goal (an object id, a goal of the goals file or not): the closure of
-- `blocked` in rules/reachability.dl, taken here for any object, since the rules derive it for
-- the goals only: its backward closure (queries/macros/backward_closure.sql) stopping at reachable
-- objects. An unreachable object is blocked; so is every unreachable object some producer
-- of a blocked object requires. For a goal this is exactly blocked(goal, _) (a test compares them
-- on the universal FOON); for a reachable object it is empty.
--   foonkb sql --db foon.duckdb --file queries/macros/backward_closure.sql \
--       --file queries/plan/blocked_objects.sql --param goal=42
select object_id
from backward_closure([$goal::integer], 'produces', 'required', 'units', 'reachable')
where not exists (select 1 from reachable r where r.object_id = $goal)
order by object_id;
