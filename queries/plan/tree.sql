-- The task trees of the goals $goals (a list of object ids) under strategy $strategy, from the
-- tables `choice` and `required_input` (queries/plan/choice.sql, which `foonkb derive` runs): for
-- each goal, the closure over "chosen unit of this object, then its required inputs", stopping at
-- kitchen items (which have no choice).
--
-- The closure runs breadth-first and keeps, for each goal and object, the first path that reaches
-- it (a list of input positions; shorter first, then lexicographic: a cycle can reach an object
-- again by a longer path that is lexicographically smaller, which must not win, so paths are
-- compared with their length in front). That is the order in which the
-- paper's queue search pops objects, so `choice_order` numbers each tree's units in the order that
-- search chooses them (../shared/docs/reference-semantics.md, "The three searches").
--
-- Parameters: $goals; $strategy (idfs, h1, h2, paper-idfs, paper-h1, paper-h2); $search_order
-- (true: the paper's order, reverse choice order; false: an order a robot can follow, by unit
-- depth, then unit id).
--   foonkb sql --db foon.duckdb --file queries/plan/tree.sql --param goals='[42]' --param strategy=h1 \
--       --param search_order=false
with recursive reached(goal_object_id, object_id, path) using key (goal_object_id, object_id) as (
    select distinct goal_object_id, goal_object_id, []::integer[]
    from (select unnest($goals::integer[]) as goal_object_id)
    union
    select reached.goal_object_id, e.input_object_id,
           min_by(reached.path || [e.position], [len(reached.path) + 1] || reached.path || [e.position])
    from reached
    join choice c on c.strategy = $strategy and c.object_id = reached.object_id
    join required_input e on e.unit_id = c.unit_id
    left join recurring.reached seen on seen.goal_object_id = reached.goal_object_id and seen.object_id = e.input_object_id
    where seen.object_id is null
       or [len(seen.path)] || seen.path > [len(reached.path) + 1] || reached.path || [e.position]
    group by reached.goal_object_id, e.input_object_id
),
chosen as (
    select reached.goal_object_id, c.unit_id, min_by(reached.path, [len(reached.path)] || reached.path) as first_path
    from reached
    join choice c on c.strategy = $strategy and c.object_id = reached.object_id
    group by reached.goal_object_id, c.unit_id
),
numbered as (
    select goal_object_id, unit_id,
           row_number() over (partition by goal_object_id order by len(first_path), first_path) as choice_order
    from chosen
)
select n.goal_object_id, n.unit_id, n.choice_order, ud.rounds as unit_depth
from numbered n
left join unit_depth ud on ud.unit_id = n.unit_id
order by
    n.goal_object_id,
    case when $search_order then -n.choice_order end,
    ud.rounds, n.unit_id;
