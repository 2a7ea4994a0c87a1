-- Every unit with its motion, its input and output objects in written order, and their in-motion
-- flags (null where the form writes none), for `load --append`.
--   duckdb foon.duckdb < queries/append/units.sql
with inputs as (
    select unit_id, list(object_id order by position) as inputs, list(in_motion order by position) as flags
    from unit_inputs group by unit_id
),
outputs as (
    select unit_id, list(object_id order by position) as outputs, list(in_motion order by position) as flags
    from unit_outputs group by unit_id
)
select u.unit_id, u.motion, coalesce(inputs.inputs, []) as inputs, coalesce(outputs.outputs, []) as outputs,
       coalesce(inputs.flags, []) as input_flags, coalesce(outputs.flags, []) as output_flags
from units u
left join inputs using (unit_id)
left join outputs using (unit_id)
order by u.unit_id;
