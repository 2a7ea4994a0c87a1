-- The knowledge base's names as queries/consolidate/merges.sql compares them, computed once per
-- `foonkb consolidate` run (needs queries/adapt/setup.sql first).

-- One row per label, ingredient name (label_forms) or utensil of the knowledge base, as foonkb consolidate compares a candidate's labels with it.
-- column name: the name
-- column text: label_text(name): lower-cased, '_' and '-' read as spaces
-- column key: squashed_key(name): the spelling without spaces and plurals
create or replace temp table consolidate_names as
select name, label_text(name) as text, squashed_key(name) as key
from (select label as name from label_forms union select label from utensils);

-- One row per state of the knowledge base of at least three letters, as foonkb consolidate finds it glued before a name (liquidwater).
-- column state: the state
-- column word: the state as it would be glued to a name (no spaces)
create or replace temp table consolidate_states as
select distinct state, replace(label_text(state), ' ', '') as word
from object_states
where length(replace(label_text(state), ' ', '')) >= 3;
