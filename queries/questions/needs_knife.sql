-- Which dishes need a knife? The SQL twin of rules/questions/needs_knife.dl: goals with a unit in
-- their backward closure that takes a knife.
--   duckdb foon.duckdb < queries/questions/needs_knife.sql
with recursive goal_unit(goal_object_id, unit_id) as (
    select g.object_id, o.unit_id from goals g join unit_outputs o on o.object_id = g.object_id
    union
    select gu.goal_object_id, o.unit_id
    from goal_unit gu join unit_inputs i on i.unit_id = gu.unit_id join unit_outputs o on o.object_id = i.object_id
)
select distinct d.label as dish
from goal_unit gu
join unit_inputs i on i.unit_id = gu.unit_id
join objects k on k.object_id = i.object_id and k.label = 'knife'
join objects d on d.object_id = gu.goal_object_id
order by dish;
