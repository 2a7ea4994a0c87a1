-- Which dishes need a knife? The SQL twin of rules/questions/needs_knife.dl: the goals whose idfs
-- task tree (the stored `choice`, closed over `required_input` down to the kitchen, as
-- queries/plan/tree.sql plans it) has a step that takes a knife; a goal with no tree (the
-- kitchen cannot make it, or has it) is never counted.
--   duckdb foon.duckdb < queries/questions/needs_knife.sql
with recursive tree_unit(goal_object_id, unit_id) as (
    select g.object_id, c.unit_id from goals g join choice c on c.object_id = g.object_id and c.strategy = 'idfs'
    union
    select t.goal_object_id, c.unit_id
    from tree_unit t
    join required_input r on r.unit_id = t.unit_id
    join choice c on c.object_id = r.input_object_id and c.strategy = 'idfs'
)
select distinct d.label as dish
from tree_unit t
join unit_inputs i on i.unit_id = t.unit_id
join objects k on k.object_id = i.object_id and k.label = 'knife'
join objects d on d.object_id = t.goal_object_id
order by dish;
