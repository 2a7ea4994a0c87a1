-- The edges of strategy $strategy's choices (after choice_of_strategy.sql): each object's chosen
-- unit's required inputs, with their positions.
insert into choice_input
select c.strategy, c.object_id, u.position, u.input_object_id
from choice c
join unit_required_inputs u using (unit_id)
where c.strategy = $strategy;
