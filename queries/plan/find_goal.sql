-- Objects a goal label can mean: the goals of the goals file with label $label, or, when no goal
-- has it, the objects of the FOON with that label (the caller asks for a JSON object when there
-- are several).
--   foonkb sql --db foon.duckdb --file queries/plan/find_goal.sql --param label="greek salad"
with from_goals as (
    select distinct g.object_id, 0 as rank from goals g where g.label = $label
),
from_foon as (
    select o.object_id, 1 as rank from objects o
    where o.label = $label and o.in_foon and not exists (select 1 from from_goals)
)
select object_id, rank = 0 as is_goal from (from from_goals union all from from_foon)
order by object_id;
