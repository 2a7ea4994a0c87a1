-- What the knowledge base's units turn a food into under a new name (rules/check.dl's
-- kb_becomes, rules/transitions.dl's label_becomes), read from check_kb_becomes that
-- foonkb/llm/check.py made: `consolidate` repairs a step's food that no input carries by it.
select "from", "to" from check_kb_becomes order by 1, 2;
