-- For each recipe ingredient the tree lacks, the objects of the knowledge base that could stand
-- for it, best first (`choice` 1, 2, ...; at most $candidates): among objects whose label is its
-- own name (exact, compound, plural) or of the same kind of food (kinship.sql: synonym, kind,
-- sibling; never a utensil), ones the kitchen can reach, then the strongest label match, then one
-- in the kitchen, then one in the listed state, else the closest state (Jaro-Winkler), then the fewest ingredients,
-- then no container, then the fewest rounds, then the lowest id. An ingredient no label matches
-- has no row; `reachable` false means no matching object can be made. The adapter takes the first
-- in an acceptable form (foonkb/adapt/adapt.py). Needs queries/adapt/setup.sql, queries/adapt/kinship.sql
-- and `foonkb derive`. Parameters: $ingredients (list of {object, state}; state may be null),
-- $candidates.
with wanted as (
    select distinct w.object, w.state, label_text(w.object) as text, label_key(w.object) as key,
           label_text(w.state) as state_text
    from (select unnest($ingredients::struct(object varchar, state varchar)[]) as w)
), label_match as (
    -- The label's match, or where the recipe split a name into object and state (fish, sauce;
    -- sprout, bean), the two read together in either order (fish sauce, bean sprout) as one
    -- label: a 'compound' match, second only to exact.
    select w.object, w.state, w.state_text, f.label,
           case when f.text = w.text || ' ' || w.state_text or f.text = w.state_text || ' ' || w.text then 'compound'
                else coalesce(own_name_kind(w.text, w.key, f.text, f.key), r.relation) end as kind,
           round(jaro_winkler_similarity(w.key, f.key), 3) as score, r.reason
    from wanted w cross join label_forms f
    left join kinship r on r.wanted = w.object and r.known = f.label
    where kind is not null and f.label not in (select label from utensils)
), size as (
    select object_id, count(*) as n_ingredients from object_ingredients group by object_id
), candidate as (
    -- Each object with a matching label, and how close its states come to the wanted state.
    select m.object as wanted, m.state as wanted_state, o.object_id, m.kind, m.score, m.reason, o.container,
           coalesce(bool_or(label_text(s.state) = m.state_text), false) or m.state is null or m.kind = 'compound'
               as state_listed,
           coalesce(max(jaro_winkler_similarity(label_text(s.state), m.state_text)), 0) as state_score
    from label_match m
    join objects o on o.label = m.label
    left join object_states s on s.object_id = o.object_id
    where not o.is_bare_tool or o.object_id in (select object_id from kitchen_items)
    group by m.object, m.state, m.state_text, m.kind, m.score, m.reason, o.object_id, o.container
), placed as (
    select c.*, d.rounds, c.object_id in (select object_id from kitchen_items) as in_kitchen,
           coalesce(size.n_ingredients, 0) as n_ingredients
    from candidate c
    left join depth d on d.object_id = c.object_id
    left join size on size.object_id = c.object_id
)
select wanted, wanted_state, object_id, kind, score, state_listed, round(state_score, 3) as state_score,
       in_kitchen, rounds is not null as reachable, reason, rounds,
       row_number() over (
           partition by wanted, wanted_state
           order by rounds is not null desc, match_rank(kind) desc, in_kitchen desc, state_listed desc,
                    state_score desc, score desc, n_ingredients, container is not null, rounds, object_id
       ) as choice
from placed
-- The first $candidates, and the two best reachable ones in the listed state however many kitchen
-- objects of the label come before them (the adapter prefers the listed state when it is cheap).
qualify choice <= $candidates
     or row_number() over (
            partition by wanted, wanted_state
            order by (state_listed and rounds is not null) desc, match_rank(kind) desc, in_kitchen desc,
                     rounds, n_ingredients, object_id
        ) <= 2
order by wanted, wanted_state, choice;
