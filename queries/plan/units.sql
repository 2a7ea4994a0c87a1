-- The units $units (a list of unit ids) with their motion and their input and output objects in
-- written order: what a task tree writes out for each of its steps. Also the round each can run
-- in at the earliest (`unit_depth`, null when not feasible), its motion's success rate (null
-- when motion.txt does not rate it) and its number of input objects, so that trees of every
-- strategy are measured alike (success probability, total inputs).
--   foonkb sql --db foon.duckdb -f queries/plan/units.sql --param units='[0, 1]'
with wanted as (
    select distinct unnest($units::integer[]) as unit_id
),
inputs as (
    select i.unit_id, list(i.object_id order by i.position) as inputs
    from unit_inputs i join wanted using (unit_id) group by i.unit_id
),
outputs as (
    select o.unit_id, list(o.object_id order by o.position) as outputs
    from unit_outputs o join wanted using (unit_id) group by o.unit_id
)
select un.unit_id, un.motion, coalesce(inputs.inputs, []) as inputs, coalesce(outputs.outputs, []) as outputs,
       ud.rounds as unit_depth, m.success_rate, un.n_inputs
from units un
join wanted using (unit_id)
left join inputs using (unit_id)
left join outputs using (unit_id)
left join unit_depth ud on ud.unit = un.unit_id
left join motions m on m.motion = un.motion;
