-- goal(o): the goal objects.
select distinct object_id from goals
