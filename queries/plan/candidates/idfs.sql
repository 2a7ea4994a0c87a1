-- Candidates under idfs: the feasible units that make the object in the fewest rounds, i.e.
-- whose required inputs are all shallower than the object (unit_depth = depth of the object,
-- from `foonkb derive`). Choosing only these never loops, so the tree replays in depth order.
-- Defines the temporary view `candidates_idfs(object_id, unit_id, preference)`; lower is preferred.
create or replace temp view candidates_idfs as
select p.object_id, p.unit_id, 0.0 as preference
from produces p
join unit_depth ud on ud.unit_id = p.unit_id
join depth d on d.object_id = p.object_id
where ud.rounds <= d.rounds;
