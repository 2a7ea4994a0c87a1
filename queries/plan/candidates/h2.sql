-- Candidates under h2: as idfs (only units whose required inputs are all shallower than the
-- object), preferring the fewest input objects.
-- Defines the temporary view `candidates_h2(object_id, unit_id, preference)`; lower is preferred.
create or replace temp view candidates_h2 as
select p.object as object_id, p.unit as unit_id, un.n_inputs::double as preference
from produces p
join unit_depth ud on ud.unit = p.unit
join depth d on d.object = p.object
join units un on un.unit_id = p.unit
where ud.rounds <= d.rounds;
