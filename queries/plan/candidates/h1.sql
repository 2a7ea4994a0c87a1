-- Candidates under h1: as idfs (only units whose required inputs are all shallower than the
-- object), preferring the highest motion success rate (an unrated motion counts as 0).
-- Defines the temporary view `candidates_h1(object_id, unit_id, preference)`; lower is preferred.
create or replace temp view candidates_h1 as
select p.object_id, p.unit_id, -coalesce(m.success_rate, 0.0) as preference
from produces p
join unit_depth ud on ud.unit_id = p.unit_id
join depth d on d.object_id = p.object_id
join units un on un.unit_id = p.unit_id
left join motions m on m.motion = un.motion
where ud.rounds <= d.rounds;
