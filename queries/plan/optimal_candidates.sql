-- The candidate steps of an optimal tree of each goal of $goals (a list of object ids), the
-- facts of rules/optimal_tree.lp: the feasible units (they have a `unit_depth`) in the goal's
-- backward closure, i.e. the units that make the goal, the units that make what those require,
-- and so on, stopping at kitchen items. No other unit can be part of a smallest or most reliable
-- tree, so the solver's program stays as small as the goal's own part of the FOON.
--
-- One row per goal and candidate: its motion's success rate (null when motion.txt does not rate
-- it), its number of input objects as written (h2's measure), the closure's objects it makes, and
-- the objects it requires that the kitchen does not have (kitchen items are there from the start).
--   foonkb sql --db foon.duckdb -f queries/plan/optimal_candidates.sql --param goals='[42]'
with recursive wanted(goal_id, object_id) as (
    select distinct goal_id, goal_id from (select unnest($goals::bigint[]) as goal_id)
    union
    select w.goal_id, r.o
    from wanted w
    join produces p on p.o = w.object_id
    semi join unit_depth feasible on feasible.u = p.u
    join required r on r.u = p.u
    anti join kitchen_items k on k.object_id = r.o
),
makes as (
    select w.goal_id, p.u as unit_id, list(p.o order by p.o) as makes
    from produces p
    join wanted w on w.object_id = p.o
    semi join unit_depth feasible on feasible.u = p.u
    group by w.goal_id, p.u
),
needs as (
    select r.u as unit_id, list(r.o order by r.o) as needs
    from required r
    semi join makes on makes.unit_id = r.u
    anti join kitchen_items k on k.object_id = r.o
    group by r.u
)
select makes.goal_id, makes.unit_id, m.success_rate, un.n_inputs, makes.makes, coalesce(needs.needs, []) as needs
from makes
join units un on un.unit_id = makes.unit_id
left join motions m on m.motion = un.motion
left join needs on needs.unit_id = makes.unit_id
order by makes.goal_id, makes.unit_id;
