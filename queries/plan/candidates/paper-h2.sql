-- Candidates under paper-h2: every unit that produces the object, preferring the fewest input
-- objects (all inputs as written, utensils included).
-- Defines the temporary view `candidates_paper_h2(object_id, unit_id, preference)`; lower is preferred.
create or replace temp view candidates_paper_h2 as
select p.object_id, p.unit_id, un.n_inputs::double as preference
from produces p
join units un on un.unit_id = p.unit_id;
