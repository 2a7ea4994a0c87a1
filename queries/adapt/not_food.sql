-- Labels that are no food: the utensils, and labels some object is held in (a container) that
-- WordNet knows no food by (bread holds butter, a cup holds nothing eaten). What foonkb.adapt.quality
-- leaves out when it looks for food in a tree. Needs the lexicon tables (foonkb/adapt/lexicon.py) and
-- queries/adapt/setup.sql (label_text, label_key). No parameters.
with containers as (
    select distinct container as label, label_text(container) as text, label_key(container) as key
    from objects
    where container is not null
),
food_lemmas as (
    select distinct l.lemma
    from lexicon_lemmas l join lexicon_synsets s using (synset_id)
    where s.lexical_file in ('noun.food', 'noun.substance')
)
select label from utensils
union
select label from containers
where text not in (select lemma from food_lemmas) and key not in (select lemma from food_lemmas)
order by 1;
