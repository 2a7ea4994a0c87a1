-- The FOON's units that drain a cooked staple (adapt --design skeleton, foonkb/adapt/compose.py;
-- issue 44, a cook's round 1: pasta boiled in its own pot is drained before it joins the sauce):
-- for each label of $staples (rules/cook_term.facts' `food ... staple`), a unit that takes it in
-- a cooked state of $cooked in a vessel and gives it in a drainer ($drainers: `place ... drainer`,
-- strainer, colander), the drainer among its inputs (linguine poured from the pot into the
-- strainer, unit 169). One row per label: label, motion, unit id, the drainer's label, the
-- states the food has there; the lowest unit id.
-- Parameters: $staples, $cooked, $drainers (lists of varchar).
select oi.label, u.motion, min(u.unit_id) as unit_id, arg_min(oo.container, u.unit_id) as drainer,
       arg_min(coalesce((select list_sort(list(s.state)) from object_states s where s.object_id = oo.object_id), []::varchar[]),
               u.unit_id) as states
from unit_inputs ui
join objects oi on oi.object_id = ui.object_id
join unit_outputs uo on uo.unit_id = ui.unit_id
join objects oo on oo.object_id = uo.object_id and oo.label = oi.label
join units u on u.unit_id = ui.unit_id
where oi.label in (select unnest($staples::varchar[]))
  and oo.container in (select unnest($drainers::varchar[]))
  and oi.container is distinct from oo.container
  and exists (select 1 from object_states s where s.object_id = oi.object_id and s.state in (select unnest($cooked::varchar[])))
  and exists (select 1 from unit_inputs d join objects dd on dd.object_id = d.object_id
              where d.unit_id = u.unit_id and dd.label = oo.container)
group by oi.label, u.motion
qualify row_number() over (partition by oi.label order by min(u.unit_id)) = 1
order by oi.label;
