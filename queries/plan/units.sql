-- The units $units (a list of unit ids) with their motion and their input and output objects as
-- first written (repeats included, from `unit_written`): what a task tree writes out for each of
-- its steps. Also the round each can run in at the earliest (`unit_depth`, null when not
-- feasible), its motion's success rate (null when motion.txt does not rate it) and its number of
-- input objects, so that trees of every strategy are measured alike (success probability, total
-- inputs).
--   foonkb sql --db foon.duckdb --file queries/plan/units.sql --param units='[0, 1]'
with wanted as (
    select distinct unnest($units::integer[]) as unit_id
),
written as (
    select w.unit_id, w.side, list(w.object_id order by w.position) as objects
    from unit_written w join wanted using (unit_id) group by w.unit_id, w.side
)
select un.unit_id, un.motion, coalesce(i.objects, []) as inputs, coalesce(o.objects, []) as outputs,
       ud.rounds as unit_depth, m.success_rate, un.n_inputs
from units un
join wanted using (unit_id)
left join written i on i.unit_id = un.unit_id and i.side = 'input'
left join written o on o.unit_id = un.unit_id and o.side = 'output'
left join unit_depth ud on ud.unit_id = un.unit_id
left join motions m on m.motion = un.motion;
