-- The names a glued label's split words may read as (foonkb consolidate): for each run of words
-- asked ($runs, the words joined by spaces), the recipe's name ($listed, source 0) or the knowledge
-- base's (consolidate_names, source 1) that it is, by text or by spelling (squashed_key: a plural).
-- Needs queries/adapt/setup.sql and queries/consolidate/names.sql first.
with keyed as (
    select name, 0 as source, label_text(name) as text, squashed_key(name) as key
    from (select unnest($listed::varchar[]) as name) where name <> ''
    union all
    select name, 1, text, key from consolidate_names
),
runs as (select unnest($runs::varchar[]) as run)
select r.run, n.name, n.source
from runs r join keyed n on n.text = r.run or n.key = squashed_key(r.run)
qualify row_number() over (partition by r.run order by n.source, n.text <> r.run, length(n.name), n.name) = 1
order by r.run;
