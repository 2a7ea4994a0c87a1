-- The choice: one unit per object from `candidates` (run a queries/plan/candidates/*.sql first):
-- the lowest preference, then the lowest unit id (the first in unit order) among equals. Kitchen
-- items get no choice: a search stops at them.
-- Defines the temporary tables `choice(object_id, unit_id)` and `choice_input(object_id,
-- position, input_id)`: the required inputs of each object's chosen unit, the edges tree.sql
-- closes over.
--   duckdb foon.duckdb -c ".read queries/plan/candidates/h1.sql" -c ".read queries/plan/choice.sql" \
--       -c "from choice limit 5"
create or replace temp table choice as
select distinct on (object_id) object_id, unit_id
from candidates
where object_id not in (select k.object_id from kitchen_items k)
order by object_id, preference, unit_id;

create or replace temp table choice_input as
select c.object_id, i.position, r.o as input_id
from choice c
join required r on r.u = c.unit_id
join unit_inputs i on i.unit_id = r.u and i.object_id = r.o;
