-- Depth histogram: how many reachable objects the kitchen reaches in 0, 1, 2, ... rounds (the
-- derived depth; 0 is the kitchen itself). Needs `foonkb derive`.
--   foonkb sql --db foon.duckdb --file queries/analytics/depth_histogram.sql
select d.rounds as depth, count(*) as objects
from depth d
group by d.rounds
order by d.rounds;
