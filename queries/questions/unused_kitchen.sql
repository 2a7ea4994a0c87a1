-- Which kitchen items does no goal use? The SQL twin of rules/questions/unused_kitchen.dl: kitchen
-- objects no unit of any goal's backward closure takes (every alternative way of making each
-- input, feasible or not), not the task trees `foonkb plan` gives.
--   duckdb foon.duckdb < queries/questions/unused_kitchen.sql
with recursive goal_unit(goal_object_id, unit_id) as (
    select g.object_id, o.unit_id from goals g join unit_outputs o on o.object_id = g.object_id
    union
    select gu.goal_object_id, o.unit_id
    from goal_unit gu join unit_inputs i on i.unit_id = gu.unit_id join unit_outputs o on o.object_id = i.object_id
),
used as (select distinct i.object_id from goal_unit gu join unit_inputs i on i.unit_id = gu.unit_id)
select k.object_id, o.label
from kitchen_items k join objects o on o.object_id = k.object_id
where k.object_id not in (select object_id from used)
order by object_id;
