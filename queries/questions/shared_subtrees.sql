-- Which goals share a sub-tree? The SQL twin of rules/questions/shared_subtrees.dl: pairs of
-- goals whose backward closures hold a common unit, and how many. The closure is every unit that
-- makes the goal or, again and again, an input of such a unit (every alternative, feasible or
-- not), not the task tree `foonkb plan` gives.
--   duckdb foon.duckdb < queries/questions/shared_subtrees.sql
with recursive goal_unit(goal_object_id, unit_id) as (
    select g.object_id, o.unit_id from goals g join unit_outputs o on o.object_id = g.object_id
    union
    select gu.goal_object_id, o.unit_id
    from goal_unit gu join unit_inputs i on i.unit_id = gu.unit_id join unit_outputs o on o.object_id = i.object_id
)
select la.label as dish_a, lb.label as dish_b, count(*) as units
from goal_unit a join goal_unit b on b.unit_id = a.unit_id and a.goal_object_id < b.goal_object_id
join objects la on la.object_id = a.goal_object_id
join objects lb on lb.object_id = b.goal_object_id
group by all
order by dish_a, dish_b;
