-- The merges of `foonkb consolidate`: for each label a candidate writes ($asked: object labels,
-- ingredients and containers alike), the name of the knowledge base or of the recipe it names,
-- with the reason. The recipe's names come first (a candidate's label read as what the recipe
-- lists reaches the dish: whippedcream is the recipe's cream, whipped, before the knowledge
-- base's whipped cream), then the knowledge base's; for each, the first of these ways that finds
-- one wins, then the shortest name:
--   exact     the same text once lower-cased, '_' and '-' read as spaces (Cherry_Tomato: cherry tomato);
--   spelling  the same apart from spaces and a plural (cuttingboard: cutting board; cherrytomatoes:
--             cherry tomato; cherries: cherry), queries/adapt/setup.sql's squashed_key, as check's
--             "did you mean" (queries/check/did_you_mean.sql) compares them, or but for a last
--             's' (watercress: Recipe1M's watercres, as adapt's match_kind reads a plural);
--   state     a state word glued before a name (liquidwater: water, state liquid; groundsalt:
--             salt, state ground): the state is one the knowledge base or the candidates write
--             ($states), at least three letters, and the rest is a name by `exact` or `spelling`.
-- A label that names nothing known gives no row and stays as written. Needs
-- queries/adapt/setup.sql and queries/consolidate/names.sql first (label_text, squashed_key,
-- consolidate_names, consolidate_states).
-- $listed: the recipe's ingredient labels.
with keyed as (
    select name, 0 as source, label_text(name) as text, squashed_key(name) as key
    from (select unnest($listed::varchar[]) as name) where name <> ''
    union all
    select name, 1, text, key from consolidate_names
),
asked as (
    select asked, label_text(asked) as text, squashed_key(asked) as key, replace(label_text(asked), ' ', '') as letters
    from (select distinct unnest($asked::varchar[]) as asked) where asked <> ''
),
state_words as (
    select state, word from consolidate_states
    union
    select state, replace(label_text(state), ' ', '')
    from (select unnest($states::varchar[]) as state) where length(replace(label_text(state), ' ', '')) >= 3
),
found as (
    select a.asked, n.name, null::varchar as state, 'exact' as reason, 1 as strength, n.source
    from asked a join keyed n on n.text = a.text
    union all
    select a.asked, n.name, null, 'spelling', 2, n.source
    from asked a join keyed n
        on (n.key = a.key or replace(n.text, ' ', '') || 's' = a.letters or a.letters || 's' = replace(n.text, ' ', ''))
        and n.text <> a.text
    union all
    select a.asked, n.name, s.state, 'state', 3, n.source
    from asked a
    join state_words s on starts_with(a.letters, s.word) and length(a.letters) - length(s.word) >= 3
    join keyed n on n.key = squashed_key(substr(a.letters, length(s.word) + 1))
)
select asked, name, state, reason
from found
qualify row_number() over (partition by asked order by source, strength, length(name), name, state) = 1
order by asked;
