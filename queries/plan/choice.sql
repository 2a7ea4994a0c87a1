-- The choice of every strategy: one unit per object, from the candidates views (run the six
-- queries/plan/candidates/*.sql first): the lowest preference, then the lowest unit id (the first
-- in unit order) among equals. Kitchen items get no choice: a search stops at them.
--
-- This script creates the empty table `choice(strategy, object_id, unit_id)` and fills
-- `required_input(unit_id, position, input_object_id)`: every unit's required inputs with their
-- written positions, whichever strategy chose the unit (the edges tree.sql closes over, from an
-- object's chosen unit to its inputs: one copy for all six strategies, not one per strategy);
-- then choice_of_strategy.sql fills `choice` one strategy at a time, in strategy order, so it is
-- sorted by strategy (a query for one strategy skips the others' row groups), and no step groups
-- all six strategies' candidates at once (at a million units they are 7.7 million rows).
-- `foonkb derive` runs them after the rules, so every knowledge base it derived holds them, ready
-- for SQL:
--   foonkb sql --db foon.duckdb "select c.object_id, r.position, r.input_object_id from choice c join required_input r using (unit_id) where c.strategy = 'h1' limit 5"
create or replace temp view all_candidates as
select 'idfs' as strategy, * from candidates_idfs
union all select 'h1', * from candidates_h1
union all select 'h2', * from candidates_h2
union all select 'paper-idfs', * from candidates_paper_idfs
union all select 'paper-h1', * from candidates_paper_h1
union all select 'paper-h2', * from candidates_paper_h2;

-- One row per greedy strategy and object a unit produces (kitchen items left out): the unit that
-- strategy plans the object with, the one of its candidates with the lowest preference, then
-- the lowest unit id.
create or replace table choice (
    strategy  varchar,  -- idfs, h1, h2, paper-idfs, paper-h1 or paper-h2
    object_id integer,  -- -> objects: the object to make
    unit_id   integer   -- -> units: the unit the strategy makes it with
);

-- One row per input a unit requires (the rules' `required`: a utensil its ingredient stands for
-- is not required), with the input's written position: the edges from a chosen unit to the
-- objects it needs, which a task tree closes over, shared by every strategy.
create or replace table required_input (
    unit_id         integer,  -- -> units
    position        integer,  -- the input's position in unit_inputs (0-based, as first written)
    input_object_id integer   -- -> objects: the required input (objects.object_id)
);

insert into required_input
select r.unit_id, i.position, r.object_id as input_object_id
from required r
join unit_inputs i using (unit_id, object_id)
order by r.unit_id, i.position;
