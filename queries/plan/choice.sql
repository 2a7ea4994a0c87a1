-- The choice of every strategy: one unit per object, from the candidates views (run the six
-- queries/plan/candidates/*.sql first): the lowest preference, then the lowest unit id (the first
-- in unit order) among equals. Kitchen items get no choice: a search stops at them.
--
-- This script creates the empty tables `choice(strategy, object_id, unit_id)` and
-- `choice_input(strategy, object_id, position, input_object_id)` (the required inputs of each object's
-- chosen unit, the edges tree.sql closes over), and what filling them reads; then
-- choice_of_strategy.sql and choice_inputs_of_strategy.sql fill them one strategy at a time, in
-- strategy order, so each table is sorted by strategy (a query for one strategy skips the
-- others' row groups), and no step groups or sorts all six strategies' rows at once (at a million
-- units they are 7.7 and 20 million rows). `foonkb derive` runs them after the rules, so every
-- knowledge base it derived holds them, ready for SQL:
--   foonkb sql --db foon.duckdb "select * from choice where strategy = 'h1' limit 5"
create or replace temp view all_candidates as
select 'idfs' as strategy, * from candidates_idfs
union all select 'h1', * from candidates_h1
union all select 'h2', * from candidates_h2
union all select 'paper-idfs', * from candidates_paper_idfs
union all select 'paper-h1', * from candidates_paper_h1
union all select 'paper-h2', * from candidates_paper_h2;

create or replace table choice (strategy varchar, object_id integer, unit_id integer);

create or replace table choice_input (strategy varchar, object_id integer, position integer, input_object_id integer);

-- The required inputs of every unit with their written position: what a chosen unit gives its object.
create or replace temp table unit_required_inputs as
select r.unit_id, i.position, r.object_id as input_object_id
from required r
join unit_inputs i using (unit_id, object_id);
