-- The choices of all six strategies in one statement (after queries/plan/choice.sql), sorted by
-- strategy: what choice_of_strategy.sql does one strategy at a time, for a network small enough
-- that grouping every strategy's candidates at once costs less than six statements (foonkb.plan.planner
-- picks by the number of units). For every object a unit produces, except kitchen items, its
-- candidate with the lowest preference, then the lowest unit id.
insert into choice
select strategy, object_id, arg_min(unit_id, (preference, unit_id))
from all_candidates
where object_id not in (select k.object_id from kitchen_items k)
group by strategy, object_id
order by strategy;
