-- Label lint: names one edit away from a name more objects use, as object label, container or
-- ingredient: a typo or a cut-off word, such as `drinking glas` (12 objects) beside the container
-- `drinking glass`. Each row: the suspect name, how many objects use it, the likely intended name
-- and its count. Plurals (`egg`/`eggs`, but not `glas`/`glass`) are left out, and so are pairs of short different words
-- (`batter`/`butter`): a short name counts only when it is the start of the other.
--   foonkb sql --db foon.duckdb --file queries/analytics/label_lint.sql
with uses as (
    select object_id, label as name from objects
    union select object_id, container from objects where container is not null
    union select object_id, ingredient from object_ingredients
),
names as (
    select name, count(distinct object_id) as objects from uses group by name
)
select rare.name as suspect, rare.objects as suspect_objects,
       common.name as likely, common.objects as likely_objects
from names rare
join names common
  on rare.objects < common.objects
 and abs(length(rare.name) - length(common.name)) <= 1
 and levenshtein(rare.name, common.name) = 1
where not (common.name = rare.name || 's' and not ends_with(rare.name, 's'))   -- egg, eggs
  and not (rare.name = common.name || 's' and not ends_with(common.name, 's'))
  and (starts_with(common.name, rare.name) or starts_with(rare.name, common.name) or length(rare.name) >= 8)
order by common.objects desc, suspect;
