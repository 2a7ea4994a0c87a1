-- goal(o): the goal objects: goals.object_id, each once (not goals.goal_id, the goals file's numbering).
select distinct object_id from goals
