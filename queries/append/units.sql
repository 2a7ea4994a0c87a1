-- Every unit with its motion and its input and output objects as first written (repeats
-- included), with their in-motion flags (null where the form writes none), for `load --append`:
-- normalising these again gives the same units, and the same unit_written rows.
--   duckdb foon.duckdb < queries/append/units.sql
with written as (
    select unit_id, side, list(object_id order by position) as objects, list(in_motion order by position) as flags
    from unit_written group by unit_id, side
)
select u.unit_id, u.motion,
       coalesce(i.objects, []) as inputs, coalesce(o.objects, []) as outputs,
       coalesce(i.flags, []) as input_flags, coalesce(o.flags, []) as output_flags
from units u
left join written i on i.unit_id = u.unit_id and i.side = 'input'
left join written o on o.unit_id = u.unit_id and o.side = 'output'
order by u.unit_id;
