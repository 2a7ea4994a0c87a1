-- Candidates under paper-h1: every unit that produces the object, preferring the highest motion
-- success rate (motions.success_rate, from motion.txt; an unrated motion counts as 0).
-- Defines the temporary view `candidates_paper_h1(object_id, unit_id, preference)`; lower is preferred.
create or replace temp view candidates_paper_h1 as
select p.object_id, p.unit_id, -coalesce(m.success_rate, 0.0) as preference
from produces p
join units un on un.unit_id = p.unit_id
left join motions m on m.motion = un.motion;
