-- Which known labels are the same kind of food as a wanted one, by WordNet (issue 21): what a
-- substitute must be; string similarity alone never makes one. Needs queries/adapt/setup.sql
-- (label_forms, label_text, label_key) and the lexicon tables (queries/lexicon/wordnet.sql, or
-- stored by `foonkb lexicon`). Parameters: $wanted, the wanted labels (a list of text); $same,
-- the pairs of labels of one food (rules/cook_term.facts' `same food`: {a, b}); $forms, the words
-- naming a form of the food before them (`form word`: powder, paste, juice).
-- Output: temp table kinship(wanted, known, relation, through, reason, through_id, how), the strongest
-- relation of each wanted label to each label of the knowledge base (label_forms) that has one
-- (through_id: the WordNet synset it goes through, or null):
--   same     one food by the hand-listed pairs (green onion, scallion): no substitute at all;
--   named    the known label is the wanted one's own name and a form word (cocoa powder for
--            cocoa, garlic paste for garlic): the food itself, preferred to any synonym;
--   synonym  a food sense in common (vanilla, vanilla extract; cheddar, cheddar cheese);
--   kind     one is a kind of the other, at most two is-a steps apart (olive oil is a kind of oil;
--            wheat flour of flour), or of what the other's last word names when WordNet does not
--            know the whole label (a "grapeseed oil" is an oil);
--   sibling  both are kinds of one narrow food that cooks swap kinds of (honey and sugar: both
--            sweetenings; the list is `interchangeable` below): salsa is no substitute for
--            alfredo sauce, nor butter for milk.
--   kind     also, for a wanted word WordNet knows no food sense of (nut and seed are plants'
--            parts to it, extract a solution), a label of several words it is the last word of:
--            English names the kind last (a pine nut is a nut, vanilla extract an extract; vanilla
--            wafer is a wafer, so it is never a kind of vanilla).
-- A sense counts when it is in noun.food or noun.substance (noun.plant would make pepper the
-- plant a synonym of black pepper); utensils have none.
create or replace temp table kinship as
with recursive
food_senses as (
    select l.lemma, l.synset_id
    from lexicon_lemmas l join lexicon_synsets s using (synset_id)
    where s.lexical_file in ('noun.food', 'noun.substance')
),
labels as (
    select distinct label, text, key from (
        select label, text, key from label_forms
        union all
        select name, label_text(name), label_key(name) from (select unnest($wanted::varchar[]) as name)
    )
),
own as (
    -- A label's own senses: it (or its singular) is a WordNet lemma.
    select distinct b.label, f.synset_id
    from labels b join food_senses f on f.lemma = b.text or f.lemma = b.key
),
headed as (
    -- A label WordNet does not know, of several words: a kind of what its last word names.
    select distinct b.label, f.synset_id
    from labels b join food_senses f on f.lemma = regexp_extract(b.key, '(\S+)$', 1)
    where contains(b.text, ' ') and b.label not in (select label from own)
),
general as (
    -- A label one of whose own senses has kinds of its own below it (salad green: lettuce, ...;
    -- sugar: brown sugar, ...): as a sibling it leaves the robot to pick any of them.
    select distinct o.label from own o join lexicon_hypernyms h on h.hypernym_id = o.synset_id
    join lexicon_synsets s on s.synset_id = h.synset_id
    where s.lexical_file = 'noun.food'
),
parents as (
    select o.label, h.hypernym_id as synset_id from own o join lexicon_hypernyms h using (synset_id)
    union
    select label, synset_id from headed
),
within_two as (
    select label, synset_id from parents
    union
    select p.label, h.hypernym_id from parents p join lexicon_hypernyms h using (synset_id)
),
interchangeable as (
    -- The narrow foods whose kinds cooks swap for one another. WordNet's taxonomy groups by what
    -- a thing is, not by what it does in a dish: its siblings under dairy product (butter, milk),
    -- solanaceous vegetable (potato, tomato), starches (potato, rice), leaven (yeast, baking
    -- powder) or condiment (mustard, salsa) are no substitutes, so a sibling counts only here.
    select synset_id from lexicon_synsets
    where lexical_file = 'noun.food'
      and name in ('sweetening', 'edible fat', 'vegetable oil', 'conserve', 'broth', 'stock', 'onion', 'citrus',
                   'berry', 'edible nut', 'poultry', 'salad green', 'greens', 'summer squash', 'winter squash',
                   'chili', 'flour', 'cheese', 'vinegar', 'pasta', 'noodle', 'lettuce', 'cabbage', 'mushroom')
),
wanted as (
    select distinct name as wanted from (select unnest($wanted::varchar[]) as name)
),
headed_by as (
    -- Known labels of several words whose last word is a wanted label with no food sense.
    select w.wanted, b.label as known
    from wanted w join labels a on a.label = w.wanted
    join labels b on contains(b.text, ' ') and regexp_extract(b.key, '(\S+)$', 1) = a.key
    where not contains(a.text, ' ')
      and not exists (
          select 1 from lexicon_lemmas l join lexicon_synsets s using (synset_id)
          where s.lexical_file = 'noun.food' and l.lemma in (a.text, a.key)
      )
),
related as (
    select w.wanted, k.label as known, 'synonym' as relation, a.synset_id as through, 3 as strength, 'same' as how
    from wanted w join own a on a.label = w.wanted join own k on k.synset_id = a.synset_id
    union all
    select w.wanted, k.label, 'kind', a.synset_id, 2, 'narrower'
    from wanted w join own a on a.label = w.wanted join within_two k on k.synset_id = a.synset_id
    union all
    select w.wanted, k.label, 'kind', k.synset_id, 2, 'broader'
    from wanted w join within_two a on a.label = w.wanted join own k on k.synset_id = a.synset_id
    union all
    select w.wanted, k.label, 'sibling', a.synset_id, 1, 'sibling'
    from wanted w join parents a on a.label = w.wanted join parents k on k.synset_id = a.synset_id
    where a.synset_id in (select synset_id from interchangeable)
    union all
    select wanted, known, 'kind', null, 2, 'head' from headed_by
    union all
    select w.wanted, b.label, 'same', null, 5, 'one food'
    from wanted w join labels a on a.label = w.wanted
    join (select p.a, p.b from (select unnest($same::struct(a varchar, b varchar)[]) as p)
          union all select p.b, p.a from (select unnest($same::struct(a varchar, b varchar)[]) as p)) s
      on label_text(s.a) in (a.text, a.key)
    join labels b on label_text(s.b) in (b.text, b.key)
    union all
    select w.wanted, b.label, 'named', null, 4, 'named'
    from wanted w join labels a on a.label = w.wanted
    join (select unnest($forms::varchar[]) as word) f on true
    join labels b on b.key = a.key || ' ' || f.word or b.text = a.text || ' ' || f.word
)
select r.wanted, r.known, r.relation, coalesce(s.name, r.wanted) as through,
       case r.how
           when 'same' then r.known || ' for ' || r.wanted || ': the same food (' || s.name || ': ' || s.gloss || ')'
           when 'narrower' then r.known || ' for ' || r.wanted || ': ' || r.known || ' is a kind of ' || r.wanted
           when 'broader' then r.known || ' for ' || r.wanted || ': ' || r.wanted || ' is a kind of ' || r.known
           when 'one food' then r.known || ' for ' || r.wanted || ': one food (rules/cook_term.facts: same food)'
           when 'named' then r.known || ' for ' || r.wanted || ': ' || r.wanted || ' itself, as the form its name says'
           when 'head' then r.known || ' for ' || r.wanted || ': ' || r.known || ' is a kind of ' || r.wanted
                || ' (the last word of its name; WordNet knows no food sense of ' || r.wanted || ')'
           else r.known || ' for ' || r.wanted || ': both kinds of ' || s.name
       end as reason, r.through as through_id,
       -- which way the two are kin: same, one food, named, synonym, sibling, general sibling (a
       -- sibling that has kinds of its own: salad green for spinach), narrower (the known label is a
       -- kind of the wanted one, head too) or broader (the wanted is a kind of the known: a vaguer
       -- label); rules/cook.dl's substitute_kin.
       case when r.how = 'head' then 'narrower'
            when r.how = 'sibling' and r.known in (select label from general) then 'general sibling'
            else r.how end as how
from related r left join lexicon_synsets s on s.synset_id = r.through
where r.wanted <> r.known
qualify row_number() over (partition by r.wanted, r.known order by r.strength desc, s.synset_id nulls last) = 1;
