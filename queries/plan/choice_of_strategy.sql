-- The choices of strategy $strategy (after queries/plan/choice.sql): for every object a unit
-- produces, except kitchen items, its candidate with the lowest preference, then the lowest unit id.
insert into choice
select strategy, object_id, arg_min(unit_id, (preference, unit_id))
from all_candidates
where strategy = $strategy and object_id not in (select k.object_id from kitchen_items k)
group by strategy, object_id;
