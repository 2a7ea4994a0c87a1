-- Candidates under h2: as idfs (only units whose required inputs are all shallower than the
-- object), preferring the fewest input objects.
-- Defines the temporary view `candidates_h2(object_id, unit_id, preference)`; lower is preferred.
create or replace temp view candidates_h2 as
select p.object_id, p.unit_id, un.n_inputs::double as preference
from produces p
join unit_depth ud on ud.unit_id = p.unit_id
join depth d on d.object_id = p.object_id
join units un on un.unit_id = p.unit_id
where ud.rounds <= d.rounds;
