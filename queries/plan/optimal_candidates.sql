-- The candidate steps of an optimal tree of each goal of $goals (a list of object ids), the
-- facts of rules/optimal_tree.lp: the feasible units (they have a `unit_depth`) in the goal's
-- backward closure through feasible units (queries/macros/backward_closure.sql), i.e. the units
-- that make the goal, the units that make what those require, and so on, stopping at kitchen
-- items. No other unit can be part of a smallest or most reliable tree, so the solver's program
-- stays as small as the goal's own part of the FOON.
--
-- One row per goal (goal_object_id: the goal's object id) and candidate: its motion's success
-- rate (null when motion.txt does not rate it), its number of input objects as written (h2's
-- measure), the closure's objects it makes, the objects it requires that the kitchen does not
-- have (kitchen items are there from the start), and its motion (a human helper's rate is per
-- motion).
--   foonkb sql --db foon.duckdb --file queries/macros/backward_closure.sql \
--       --file queries/plan/optimal_candidates.sql --param goals='[42]'
with wanted as (
    select goal_object_id, object_id
    from backward_closure($goals::bigint[], 'produces', 'required', 'unit_depth', 'kitchen_items')
),
makes as (
    select w.goal_object_id, p.unit_id, list(p.object_id order by p.object_id) as makes
    from produces p
    join wanted w on w.object_id = p.object_id
    semi join unit_depth feasible on feasible.unit_id = p.unit_id
    group by w.goal_object_id, p.unit_id
),
needs as (
    select r.unit_id, list(r.object_id order by r.object_id) as needs
    from required r
    semi join makes on makes.unit_id = r.unit_id
    anti join kitchen_items k on k.object_id = r.object_id
    group by r.unit_id
)
select makes.goal_object_id, makes.unit_id, m.success_rate, un.n_inputs, makes.makes, coalesce(needs.needs, []) as needs,
    un.motion
from makes
join units un on un.unit_id = makes.unit_id
left join motions m on m.motion = un.motion
left join needs on needs.unit_id = makes.unit_id
order by makes.goal_object_id, makes.unit_id;
