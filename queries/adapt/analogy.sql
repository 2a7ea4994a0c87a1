-- The closest known sibling of each recipe ingredient no object of the FOON is (issue 21, item 3:
-- unknown ingredients by analogy): the FOON label whose WordNet food sense is nearest to the
-- ingredient's in the is-a hierarchy, through a food kind narrower than the generic ones (food,
-- foodstuff, ingredient, produce, dish, ...). rules/analogy.dl then takes the sibling's own
-- preparations for the ingredient. Needs queries/adapt/setup.sql (label_forms, label_text,
-- label_key) and the lexicon tables (queries/lexicon/wordnet.sql, or stored by `foonkb lexicon`).
-- Parameters: $wanted, the ingredient labels (a list of text); $not_food, labels that are no food
-- (queries/adapt/not_food.sql).
-- Output: temp table analogy(wanted, known, relation, through, distance, reason): one row per
-- wanted label that has one: `own` when the FOON has the label itself (only in forms the kitchen
-- cannot make: anchovy inside a dressing), else `synonym` (a food sense in common) or `sibling`,
-- where distance counts the is-a steps from each up to the kind they share (ties go to the label
-- more objects of the FOON have: the better known way of handling it), else `food` (known to be
-- food, with nothing of the FOON near it: known is the label itself, which no object has).
-- Senses: each label's first food sense in WordNet's order (cake: patty before cake); a Recipe1M
-- label cut by its singularising (molass, asparagu, watercres) is read with its s or es; a label
-- WordNet does not know, of several words, by its last word.
create or replace temp table analogy as
with recursive
senses as (
    select l.lemma, l.synset_id, l.sense
    from lexicon_lemmas l join lexicon_synsets s using (synset_id)
    where s.lexical_file = 'noun.food'
),
generic as (
    select synset_id from lexicon_synsets
    where name in ('food', 'nutriment', 'foodstuff', 'ingredient', 'solid', 'produce', 'dish', 'course', 'concoction')
),
wanted as (
    select distinct name as label, label_text(name) as text, label_key(name) as key
    from (select unnest($wanted::varchar[]) as name)
),
known as (
    select distinct f.label, f.text, f.key from label_forms f
    where f.label in (select label from objects) and f.label not in (select unnest($not_food::varchar[]))
),
named_wanted as (
    select w.label, s.synset_id, s.sense
    from wanted w join senses s on s.lemma in (w.text, w.key, w.text || 's', w.text || 'es')
    union all
    select w.label, s.synset_id, s.sense + 1000
    from wanted w join senses s on s.lemma = regexp_extract(w.key, '(\S+)$', 1)
    where contains(w.text, ' ')
),
sense_wanted as (
    select label, synset_id from named_wanted qualify rank() over (partition by label order by sense) = 1
),
sense_known as (
    select k.label, s.synset_id from known k join senses s on s.lemma in (k.text, k.key)
    qualify rank() over (partition by k.label order by s.sense) = 1
),
up_wanted(label, synset_id, steps) as (
    select label, synset_id, 0 from sense_wanted
    union
    select u.label, h.hypernym_id, u.steps + 1 from up_wanted u join lexicon_hypernyms h using (synset_id) where u.steps < 3
),
up_known(label, synset_id, steps) as (
    select label, synset_id, 0 from sense_known
    union
    select u.label, h.hypernym_id, u.steps + 1 from up_known u join lexicon_hypernyms h using (synset_id) where u.steps < 3
),
pairs as (
    select w.label as wanted, k.label as known, w.synset_id as through, w.steps + k.steps as distance
    from up_wanted w join up_known k using (synset_id)
    join lexicon_synsets s on s.synset_id = w.synset_id
    where s.lexical_file = 'noun.food' and w.synset_id not in (select synset_id from generic)
      and label_key(w.label) <> label_key(k.label)
),
uses as (select label, count(*) as objects from objects group by label),
found as (
    select w.label as wanted, k.label as known, 'own' as relation, null::varchar as through, -1 as distance
    from wanted w join known k on k.key = w.key
    union all
    select p.wanted, p.known, case when p.distance = 0 then 'synonym' else 'sibling' end, s.name, p.distance
    from pairs p join lexicon_synsets s on s.synset_id = p.through
    union all
    -- Food to WordNet, and nothing of the FOON near it (cumin, an edible seed): the cook brings it
    -- as listed, handled as nothing else.
    select w.label, w.label, 'food', coalesce(min(k.name), min(s.name)), 1000
    from sense_wanted w join lexicon_synsets s using (synset_id)
    left join lexicon_hypernyms h using (synset_id) left join lexicon_synsets k on k.synset_id = h.hypernym_id
    group by w.label
)
select f.wanted, f.known, f.relation, f.through, greatest(f.distance, 0) as distance,
       case f.relation
           when 'own' then f.wanted || ': as the FOON knows ' || f.known
           when 'synonym' then f.wanted || ' handled as ' || f.known || ': the same food in WordNet (' || f.through || ')'
           when 'food' then f.wanted || ': a food to WordNet (a kind of ' || f.through || '), and nothing of the FOON near it'
           else f.wanted || ' handled as ' || f.known || ': both kinds of ' || f.through || ' in WordNet'
       end as reason
from found f left join uses u on u.label = f.known
where f.relation = 'food' or u.label is not null
qualify row_number() over (partition by f.wanted order by f.distance, u.objects desc nulls last, f.known) = 1;
