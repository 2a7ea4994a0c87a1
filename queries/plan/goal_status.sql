-- Where each goal of $goals (a list of object ids) stands: in the kitchen, reachable, at what depth.
--   foonkb sql --db foon.duckdb --file queries/plan/goal_status.sql --param goals='[42]'
select
    g.goal_object_id,
    exists (select 1 from kitchen_items k where k.object_id = g.goal_object_id) as in_kitchen,
    exists (select 1 from reachable r where r.object_id = g.goal_object_id) as reachable,
    (select d.rounds from depth d where d.object_id = g.goal_object_id) as depth
from (select distinct unnest($goals::integer[]) as goal_object_id) g;
