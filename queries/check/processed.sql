-- The states some unit of the knowledge base turns a food into from another state (rules/check.dl's
-- `processed`), read from the transition model check_kb_transition that foonkb/llm/check.py made.
select distinct "to" from check_kb_transition where "from" <> '' order by 1;
