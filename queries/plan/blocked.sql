-- Why an object cannot be made: the producers of its blocked objects $blocked (a list of object
-- ids, as queries/plan/blocked_objects.sql gives them), each with the blocked objects it makes and
-- the blocked objects it needs. Every other required input of these units is reachable, so this
-- small AND/OR graph is all a search for kitchen additions has to consider.
--   foonkb sql --db foon.duckdb --file queries/plan/blocked.sql --param blocked='[42, 43]'
with mine as (
    select distinct unnest($blocked::integer[]) as object
),
producers as (
    select distinct p.unit from produces p join mine on mine.object = p.object
)
select
    pr.unit as unit_id,
    (select list(p.object order by p.object) from produces p join mine on mine.object = p.object where p.unit = pr.unit) as makes,
    coalesce((select list(r.object order by r.object) from required r join mine on mine.object = r.object where r.unit = pr.unit), [])
        as needs
from producers pr
order by pr.unit;
