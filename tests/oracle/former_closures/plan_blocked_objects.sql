-- The blocked objects of $goal (an object id, a goal of the goals file or not): the closure of
-- `blocked` in rules/reachability.dl, taken here for any object, since the rules derive it for
-- the goals only. An unreachable object is blocked; so is every unreachable object some producer
-- of a blocked object requires. For a goal this is exactly blocked(goal, _) (a test compares them
-- on the universal FOON); for a reachable object it is empty.
--   foonkb sql --db foon.duckdb --file queries/plan/blocked_objects.sql --param goal=42
with recursive blocked_of(object_id) as (
    select $goal::integer where not exists (select 1 from reachable r where r.object_id = $goal)
    union
    select r.object_id
    from blocked_of b
    join produces p on p.object_id = b.object_id
    join required r on r.unit_id = p.unit_id
    anti join reachable re on re.object_id = r.object_id
)
select object_id from blocked_of order by object_id;
