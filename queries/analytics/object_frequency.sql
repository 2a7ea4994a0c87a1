-- Object frequency: per label, how many distinct objects carry it (in different states,
-- ingredients or containers) and how many units take it as input and make it as output.
--   foonkb sql --db foon.duckdb --file queries/analytics/object_frequency.sql
with uses as (
    select o.label,
           count(distinct i.unit_id) filter (where i.side = 'input') as input_of_units,
           count(distinct i.unit_id) filter (where i.side = 'output') as output_of_units
    from (select unit_id, object_id, 'input' as side from unit_inputs
          union all
          select unit_id, object_id, 'output' from unit_outputs) i
    join objects o on o.object_id = i.object_id
    group by o.label
)
select o.label, count(*) as objects, u.input_of_units, u.output_of_units
from objects o
join uses u on u.label = o.label
where o.in_foon
group by o.label, u.input_of_units, u.output_of_units
order by u.input_of_units + u.output_of_units desc, o.label;
