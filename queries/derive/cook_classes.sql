-- The cook's classes (issue 44, item 2), stored by `foonkb derive` after the rules: the hand-listed
-- terms of rules/cook_term.facts ($facts: that file's path) as a table, and the classes they give
-- the knowledge base's own motions, food labels and places, as rules/cook.dl gives them to the
-- adapted trees it reads. For SQL:
--   foonkb sql --db foon.duckdb "select * from food_role where role = 'must cook' order by label limit 5"

-- One row per hand-listed term of rules/cook_term.facts: `term` is of `class` among the terms of
-- `kind` (rules/cook.dl says what each kind means).
create or replace table cook_term (
    kind  varchar,  -- motion, food, state, place, dish type, pantry, food cut, near cut, allergen, flavour, ...
    term  varchar,  -- the word, label, state or place classed
    class varchar   -- its class: heating (a motion), must cook (a food), vessel (a place), ...
);
insert into cook_term
select kind, term, class
from read_csv($facts, delim = '\t', header = false, quote = '', escape = '',
              columns = {'kind': 'varchar', 'term': 'varchar', 'class': 'varchar'});

-- One row per motion of the knowledge base's units and class it is of: a motion heats, mixes,
-- cuts, moves food (transfer, pouring, placing), cracks or peels when a word of it is a `motion`
-- term of that class (rules/cook.dl's motion_class by words): `cook and stir` heats and mixes.
create or replace table motion_class (
    motion varchar,  -- a motion of the units table
    class  varchar   -- heating, mixing, cutting, transfer, pouring, placing, cracking or peeling
);
insert into motion_class
select distinct m.motion, t.class
from (select distinct motion from units) m, unnest(string_split(m.motion, ' ')) as w(word)
join cook_term t on t.kind = 'motion' and t.term = w.word
order by m.motion, t.class;

-- One row per food label of the knowledge base (an object's label or an ingredient name) and role
-- it has, by its whole label, else by its last word (rules/cook.dl's food_role: sweet potato is a
-- potato; rice vinegar is a vinegar, which has none).
create or replace table food_role (
    label varchar,  -- an object label or ingredient name of the knowledge base
    role  varchar   -- must cook, raising agent, in shell, garnish, liquid, fat or aromatic
);
insert into food_role
with name as (
    select label from objects union select ingredient from object_ingredients
), listed as (
    select distinct n.label from name n join cook_term t on t.kind = 'food' and t.term = n.label
)
select distinct n.label, t.class
from name n join cook_term t on t.kind = 'food' and t.term = n.label
union
select distinct n.label, t.class
from name n join cook_term t on t.kind = 'food' and t.term = string_split(n.label, ' ')[-1]
where n.label not in (select label from listed)
order by 1, 2;

-- One row per place of the knowledge base (a container an object is in, or an object's label)
-- and class it has, by its whole name: vessel (a bowl, a pot: food goes in), non-vessel (the
-- stove: the pot on it is meant), stove vessel (heated on the stove), serving (a plate: food is
-- served there, not cooked).
create or replace table place_class (
    place varchar,  -- a container or object label of the knowledge base
    class varchar   -- vessel, non-vessel, stove vessel or serving
);
insert into place_class
select distinct p.place, t.class
from (select container as place from objects where container is not null union select label from objects) p
join cook_term t on t.kind = 'place' and t.term = p.place
order by 1, 2;
