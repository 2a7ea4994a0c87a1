-- The food kinds of each label, by WordNet (issue 44: a cut cloned from another food's cutting
-- unit comes from a food of the same kind; rules/cook.dl's clone_source joins these rows). A
-- label's food senses (noun.food; each one WordNet has, not only the first: ginger is the root and
-- the spice) and every kind above them at most 3 is-a steps up, narrower than the generic kinds
-- (food, foodstuff, ingredient, produce, dish, ... as in queries/adapt/analogy.sql), with the steps
-- it is up (0: the sense itself). A label WordNet does not know, of several words, is read by its
-- last word (salad green: greens). Needs queries/adapt/setup.sql (label_text, label_key) and the
-- lexicon tables. Parameter: $labels (list of text). One row per (label, kind, fewest steps).
with recursive
generic as (
    select synset_id from lexicon_synsets
    where name in ('food', 'nutriment', 'foodstuff', 'ingredient', 'solid', 'produce', 'dish', 'course', 'concoction')
),
wanted as (
    select distinct name as label, label_text(name) as text, label_key(name) as key
    from (select unnest($labels::varchar[]) as name)
),
senses as (
    select l.lemma, l.synset_id
    from lexicon_lemmas l join lexicon_synsets s using (synset_id)
    where s.lexical_file = 'noun.food'
),
own as (
    select w.label, s.synset_id from wanted w join senses s on s.lemma in (w.text, w.key, w.text || 's', w.text || 'es')
),
named as (
    select label, synset_id from own
    union all
    select w.label, s.synset_id
    from wanted w join senses s on s.lemma = regexp_extract(w.key, '(\S+)$', 1)
    where contains(w.text, ' ') and w.label not in (select label from own)
),
up(label, synset_id, steps) as (
    select label, synset_id, 0 from named
    union
    select u.label, h.hypernym_id, u.steps + 1 from up u join lexicon_hypernyms h using (synset_id) where u.steps < 3
)
select u.label, s.name as kind, min(u.steps) as steps
from up u join lexicon_synsets s using (synset_id)
where s.lexical_file = 'noun.food' and u.synset_id not in (select synset_id from generic)
group by u.label, s.name
order by u.label, steps, kind;
