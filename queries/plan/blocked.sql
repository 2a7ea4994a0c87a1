-- Why goal $goal cannot be made: the producers of its blocked objects (`blocked` from
-- rules/reachability.dl), each with the blocked objects it makes and the blocked objects it
-- needs. Every other required input of these units is reachable, so this small AND/OR graph is
-- all a search for kitchen additions has to consider.
--   foonkb sql --db foon.duckdb -f queries/plan/blocked.sql --param goal=42
with mine as (
    select b.o from blocked b where b.g = $goal
),
producers as (
    select distinct p.u from produces p join mine on mine.o = p.o
)
select
    pr.u as unit_id,
    (select list(p.o order by p.o) from produces p join mine on mine.o = p.o where p.u = pr.u) as makes,
    coalesce((select list(r.o order by r.o) from required r join mine on mine.o = r.o where r.u = pr.u), [])
        as needs
from producers pr
order by pr.u;
