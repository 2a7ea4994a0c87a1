-- Why an object cannot be made: the producers of its blocked objects $blocked (a list of object
-- ids, as queries/plan/blocked_objects.sql gives them), each with the blocked objects it makes and
-- the blocked objects it needs. Every other required input of these units is reachable, so this
-- small AND/OR graph is all a search for kitchen additions has to consider.
--   foonkb sql --db foon.duckdb --file queries/plan/blocked.sql --param blocked='[42, 43]'
with mine as (
    select distinct unnest($blocked::integer[]) as object_id
),
producers as (
    select distinct p.unit_id from produces p join mine on mine.object_id = p.object_id
)
select
    pr.unit_id,
    (select list(p.object_id order by p.object_id) from produces p join mine on mine.object_id = p.object_id where p.unit_id = pr.unit_id) as makes,
    coalesce((select list(r.object_id order by r.object_id) from required r join mine on mine.object_id = r.object_id where r.unit_id = pr.unit_id), [])
        as needs
from producers pr
order by pr.unit_id;
