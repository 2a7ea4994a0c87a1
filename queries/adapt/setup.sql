-- Label matching for `foonkb adapt`: how a recipe's ingredient names meet the FOON's labels.
-- Temporary macros and one temporary table the other queries of queries/adapt/ use (a read-only
-- connection may create them); from the DuckDB CLI, read this first:
--   duckdb foon.duckdb -c ".read queries/adapt/setup.sql" -c "select label_match('Tomatoes', 'tomato', 0.9)"

-- A label as compared: lower case, '_' and '-' read as spaces, runs of spaces as one.
create or replace temp macro label_text(x) as
    trim(regexp_replace(regexp_replace(lower(x), '[_-]+', ' ', 'g'), '\s+', ' ', 'g'));

-- The compared label with its last word made singular, by the English rules that cover food names:
-- berries -> berry, tomatoes -> tomato, peaches -> peach, eggs -> egg; not grass, asparagus, couscous.
create or replace temp macro label_key(x) as
    case
        when regexp_matches(label_text(x), 'ies$') then regexp_replace(label_text(x), 'ies$', 'y')
        when regexp_matches(label_text(x), '(oes|ches|shes|xes|sses|zes)$') then regexp_replace(label_text(x), 'es$', '')
        when regexp_matches(label_text(x), '[^su]s$') then regexp_replace(label_text(x), 's$', '')
        else label_text(x)
    end;

-- A label as spelled apart from spaces, '_', '-' and a plural: cherrytomatoes, cherry tomato and
-- cherry_tomatoes all give 'cherrytomato' (check's "did you mean", consolidate's merges).
create or replace temp macro squashed_key(x) as replace(label_key(x), ' ', '');

-- How a label matches another, strongest first, from each one's label_text and label_key (the
-- queries compute those once per distinct label); null when they do not match:
--   exact    the same text once lower-cased, with '_' and '-' read as spaces;
--   plural   the same singular (tomatoes, tomato; cookies, cookie);
--   word     one is whole words of the other (flour, wheat flour; cocoa, cocoa powder);
--   similar  Jaro-Winkler similarity of the singular forms at least `threshold` (cheddar, cheddar cheese).
create or replace temp macro match_kind(a_text, a_key, b_text, b_key, threshold) as
    case
        when a_text = b_text then 'exact'
        when a_key = b_key or a_text || 's' = b_text or b_text || 's' = a_text then 'plural'
        when contains(' ' || a_key || ' ', ' ' || b_key || ' ') or contains(' ' || b_key || ' ', ' ' || a_key || ' ')
            then 'word'
        when jaro_winkler_similarity(a_key, b_key) >= threshold then 'similar'
    end;

-- The same for two labels as written: select label_match('Tomatoes', 'tomato', 0.9) gives 'plural'.
create or replace temp macro label_match(a, b, threshold) as
    match_kind(label_text(a), label_key(a), label_text(b), label_key(b), threshold);

-- A dish's name as compared (a recipe's title, "Spinach and cheese omelettes"): label_text with
-- every word made singular by label_key's rules, so a plural inside a name counts as its singular.
create or replace temp macro words_key(x) as
    array_to_string(list_transform(string_split(label_text(x), ' '), lambda w: label_key(w)), ' ');

-- How a recipe's title names a dish's label, as labels are matched but never by similarity alone:
-- exact, plural (pancakes, pancake) or word (one is whole words of the other: banana smoothie,
-- smoothie; pancakes, pancake batter); else head, the same last word, the kind English names
-- last (bread pudding, banana pudding); null for no title or no match. dish_candidates.sql
-- chooses the reference by it first, then by the ingredients.
create or replace temp macro title_match(title, label) as
    case when nullif(label_text(coalesce(title, '')), '') is not null
         then coalesce(match_kind(label_text(title), words_key(title), label_text(label), words_key(label), 2.0),
                       case when string_split(words_key(title), ' ')[-1] = string_split(words_key(label), ' ')[-1]
                            then 'head' end) end;

-- Whether a recipe's title ends with a dish category's type, word for word ("Chicken stir-fry"
-- ends with stir_fry, "Egg fried rice" with rice; English names the kind last), so that
-- category's dishes are candidates too (dish_candidates.sql).
create or replace temp macro title_names_type(title, type) as
    coalesce(nullif(words_key(coalesce(title, '')), '') is not null
             and (words_key(title) = words_key(type) or ends_with(' ' || words_key(title), ' ' || words_key(type))), false);

-- The matches that find an ingredient under its own name: exact or plural (match_kind's first
-- two); null for any other. A substitute is a label of the same kind of food by WordNet
-- (queries/adapt/kinship.sql), never one only spelled alike.
create or replace temp macro own_name_kind(a_text, a_key, b_text, b_key) as
    case
        when a_text = b_text then 'exact'
        when a_key = b_key or a_text || 's' = b_text or b_text || 's' = a_text then 'plural'
    end;

-- A kind as a number to sort by (7: exact ... 1: sibling, 0: no match); 'head' is title_match's; 'compound' is an object
-- and state read together as one label (fish, sauce: fish sauce), which ingredient_nodes.sql
-- finds; same (one food, hand-listed), named (its own name and a form word: cocoa powder),
-- synonym, kind and sibling are kinship.sql's; word and similar are match_kind's string measures,
-- which dish_candidates.sql scores dishes by.
create or replace temp macro match_rank(kind) as
    case kind when 'exact' then 7 when 'compound' then 6 when 'plural' then 5 when 'same' then 5
              when 'named' then 4.5 when 'synonym' then 4
              when 'kind' then 3 when 'word' then 2 when 'head' then 1.5 when 'sibling' then 1 when 'similar' then 1 else 0 end;

-- Every label and ingredient name of the knowledge base with its text and key, computed once.
create or replace temp table label_forms as
select name as label, label_text(name) as text, label_key(name) as key
from (select label as name from objects union select ingredient from object_ingredients);
