-- The states the knowledge base has (rules/check.dl's kb_state, before the kitchen's are added):
-- every state an object of its units is in. foonkb/llm/check.py adds the kitchen's objects' states.
select distinct state from object_states order by 1;
