-- The units `foonkb export` writes, in unit order: every unit, or with $goal (an object id) the
-- goal's backward closure: the units that make it, the units that make their inputs, and so on,
-- stopping at kitchen items. Per unit its motion, the motion's success rate (null: unrated) and
-- its input and output object ids in position order (each once, for the graph), and as its first
-- occurrence wrote them, repeats included (unit_written: what FOON text and JSON write, so a round
-- trip keeps them). Reads the base tables only.
--   foonkb sql --db foon.duckdb --file queries/export/units.sql --param goal=null
with recursive wanted(object_id) as (
    select $goal::integer where $goal is not null
    union
    select i.object_id
    from wanted w
    join unit_outputs o on o.object_id = w.object_id
    join unit_inputs i on i.unit_id = o.unit_id
    anti join kitchen_items k on k.object_id = i.object_id
),
chosen as (
    select unit_id from units where $goal is null
    union
    select o.unit_id from unit_outputs o semi join wanted w on w.object_id = o.object_id
)
select u.unit_id, u.motion, m.success_rate,
    coalesce((select list(i.object_id order by i.position) from unit_inputs i where i.unit_id = u.unit_id), []) as inputs,
    coalesce((select list(o.object_id order by o.position) from unit_outputs o where o.unit_id = u.unit_id), []) as outputs,
    coalesce((select list(w.object_id order by w.position) from unit_written w
              where w.unit_id = u.unit_id and w.side = 'input'), []) as written_inputs,
    coalesce((select list(w.object_id order by w.position) from unit_written w
              where w.unit_id = u.unit_id and w.side = 'output'), []) as written_outputs
from chosen c
join units u using (unit_id)
left join motions m on m.motion = u.motion
order by u.unit_id;
