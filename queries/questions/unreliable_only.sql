-- Which objects are made only by unreliable motions? The SQL twin of
-- rules/questions/unreliable_only.dl: objects every unit making them performs a motion rated below
-- 50% (one row per such motion).
--   duckdb foon.duckdb < queries/questions/unreliable_only.sql
with makers as (
    select o.object_id, u.motion, round(m.success_rate * 100) < 50 as below
    from unit_outputs o join units u on u.unit_id = o.unit_id left join motions m on m.motion = u.motion
)
select distinct mk.object_id, ob.label, mk.motion
from makers mk join objects ob on ob.object_id = mk.object_id
where mk.object_id not in (select object_id from makers where below is not true)
order by object_id, motion;
