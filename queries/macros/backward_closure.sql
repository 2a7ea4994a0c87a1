-- backward_closure(goals, producers, inputs, through, stop): the backward closure of each object
-- of the list `goals`, the one definition every query that needs one reads
-- (queries/pddl/closure.sql, queries/export/units.sql, queries/plan/optimal_candidates.sql,
-- queries/plan/blocked_objects.sql). One row (goal_object_id, object_id) per goal and object of
-- its closure: the goal itself, then every input of a unit that makes an object of the closure,
-- and so on, stopping at the objects of `stop` (they are not followed, nor listed, except a goal,
-- which is always listed). The units of the closure are the `producers` of its objects.
-- Arguments, each a table's or view's name (with the columns unit_id and object_id):
--   producers  who makes what: 'produces' (the rules', bare tools never made) or 'unit_outputs'
--   inputs     what a unit takes: 'required' (the rules', the replay's preconditions) or 'unit_inputs'
--   through    the units followed: 'units' (all, feasible or not) or 'unit_depth' (the feasible)
--   stop       where it stops: 'kitchen_items', or 'reachable' (the blocked part of a goal)
-- A NULL goal is dropped, so [NULL] gives an empty closure. A temporary macro: foonkb defines it
-- on the connection for a query that uses it and drops it after (drop_backward_closure.sql;
-- runtime/resources.py, closure_rows); with `foonkb sql`, give this file first:
--   foonkb sql --db foon.duckdb --file queries/macros/backward_closure.sql \
--       "select * from backward_closure([42], 'produces', 'required', 'units', 'kitchen_items')"
create or replace temp macro backward_closure(goals, producers, inputs, through, stop) as table
with recursive wanted(goal_object_id, object_id) as (
    select distinct goal, goal from (select unnest(goals) as goal) where goal is not null
    union
    select w.goal_object_id, i.object_id
    from wanted w
    join query_table(producers) p on p.object_id = w.object_id
    semi join query_table(through) t on t.unit_id = p.unit_id
    join query_table(inputs) i on i.unit_id = p.unit_id
    anti join query_table(stop) s on s.object_id = i.object_id
)
select goal_object_id, object_id from wanted;
