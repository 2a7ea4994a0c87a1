-- The knowledge base's names as queries/consolidate/merges.sql compares them, computed once per
-- `foonkb consolidate` run (needs queries/adapt/setup.sql first): every label and ingredient name
-- (label_forms) and utensil, with its text and squashed key; and every state of at least three
-- letters as it would be glued to a name.
create or replace temp table consolidate_names as
select name, label_text(name) as text, squashed_key(name) as key
from (select label as name from label_forms union select label from utensils);
create or replace temp table consolidate_states as
select distinct state, replace(label_text(state), ' ', '') as word
from object_states
where length(replace(label_text(state), ' ', '')) >= 3;
