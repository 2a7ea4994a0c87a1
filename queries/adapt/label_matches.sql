-- Each wanted label's strongest match among known labels, for several requests at once (for
-- `foonkb adapt`: each recipe's ingredients among the labels of its dish's task tree): its own
-- name (exact, plural), else a label of the same kind of food (kinship: synonym, kind, sibling,
-- with the reason). Needs queries/adapt/setup.sql and queries/adapt/kinship.sql run for the
-- wanted labels. Parameters: $pairs (list of {recipe: a number, wanted: labels, known: labels}).
with pair as (
    select p.recipe, p.wanted, p.known
    from (select unnest($pairs::struct(recipe integer, wanted varchar[], known varchar[])[]) as p)
), wanted as (
    select recipe, name as wanted, label_text(name) as text, label_key(name) as key
    from (select distinct recipe, unnest(wanted) as name from pair)
), known as (
    select recipe, name as known, label_text(name) as text, label_key(name) as key
    from (select distinct recipe, unnest(known) as name from pair)
)
select w.recipe, w.wanted, k.known, coalesce(own_name_kind(w.text, w.key, k.text, k.key), r.relation) as kind,
       round(jaro_winkler_similarity(w.key, k.key), 3) as score, r.reason
from wanted w join known k using (recipe)
left join kinship r on r.wanted = w.wanted and r.known = k.known
where kind is not null
qualify row_number() over (partition by w.recipe, w.wanted order by match_rank(kind) desc, score desc, k.known) = 1
order by w.recipe, w.wanted;
