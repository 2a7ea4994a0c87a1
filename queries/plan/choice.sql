-- The choice of every strategy: one unit per object, from the candidates views (run the six
-- queries/plan/candidates/*.sql first): the lowest preference, then the lowest unit id (the first
-- in unit order) among equals. Kitchen items get no choice: a search stops at them.
--
-- Creates the tables `choice(strategy, object_id, unit_id)` and `choice_input(strategy,
-- object_id, position, input_id)`: the required inputs of each object's chosen unit, the edges
-- tree.sql closes over. `foonkb derive` runs this after the rules, so every knowledge base it
-- derived holds them, ready for SQL:
--   foonkb sql --db foon.duckdb "select * from choice where strategy = 'h1' limit 5"
create or replace table choice as
with all_candidates as (
    select 'idfs' as strategy, * from candidates_idfs
    union all select 'h1', * from candidates_h1
    union all select 'h2', * from candidates_h2
    union all select 'paper-idfs', * from candidates_paper_idfs
    union all select 'paper-h1', * from candidates_paper_h1
    union all select 'paper-h2', * from candidates_paper_h2
)
select strategy, object_id, arg_min(unit_id, (preference, unit_id)) as unit_id
from all_candidates
where object_id not in (select k.object_id from kitchen_items k)
group by strategy, object_id
-- Sorted by strategy, so a query for one strategy skips the others' row groups.
order by strategy;

create or replace table choice_input as
select c.strategy, c.object_id, i.position, r.object as input_id
from choice c
join required r on r.unit = c.unit_id
join unit_inputs i on i.unit_id = r.unit and i.object_id = r.object
order by c.strategy;
