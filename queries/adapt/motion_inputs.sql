-- Every (label, motion) the FOON's units have: a unit of that motion takes an object of that label
-- in. What foonkb.adapt.quality reads to tell an ingredient added at a heating step a cook never adds
-- it at (flour put onto the baking tray at `bake`) from one the FOON's own recipes add so.
-- No parameters.
--   duckdb foon.duckdb < queries/adapt/motion_inputs.sql
select distinct o.label, u.motion
from units u
join unit_inputs i using (unit_id)
join objects o using (object_id)
order by o.label, u.motion;
