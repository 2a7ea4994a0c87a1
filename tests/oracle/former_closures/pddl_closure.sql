-- The actions of the PDDL problem of the goal $goal (an object id), for `foonkb pddl`: every unit
-- of the goal's backward closure, feasible or not (the units that make the goal, the units that
-- make what those require, and so on, stopping at kitchen items), so that a goal the kitchen
-- cannot reach gives a problem a planner proves unsolvable. Per unit: its motion, its motion's
-- success rate (null when motion.txt does not rate it), the objects it requires (`required`, the
-- rules' relation: the replay's preconditions) and the objects it makes (`produces`: bare tools
-- are never made). Needs `foonkb derive`.
--   foonkb sql --db foon.duckdb --file queries/pddl/closure.sql --param goal=841
with recursive wanted(object_id) as (
    select $goal::integer
    union
    select r.object_id
    from wanted w
    join produces p on p.object_id = w.object_id
    join required r on r.unit_id = p.unit_id
    anti join kitchen_items k on k.object_id = r.object_id
),
closure as (
    select distinct p.unit_id from produces p semi join wanted w on w.object_id = p.object_id
)
select c.unit_id, un.motion, m.success_rate,
    (select list(r.object_id order by r.object_id) from required r where r.unit_id = c.unit_id) as requires,
    (select list(p.object_id order by p.object_id) from produces p where p.unit_id = c.unit_id) as makes
from closure c
join units un using (unit_id)
left join motions m on m.motion = un.motion
order by c.unit_id;
