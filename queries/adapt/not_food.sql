-- Labels that are no food: the utensils, and labels some object is held in (a container) that
-- WordNet knows no food by (bread holds butter, a cup holds nothing eaten). What foonkb.quality
-- leaves out when it looks for food in a tree. Needs the lexicon tables (foonkb/lexicon.py) and
-- queries/adapt/setup.sql (label_text, label_key). No parameters.
select label from utensils
union
select distinct container from objects
where container is not null
  and not exists (
      select 1 from lexicon_lemmas l join lexicon_synsets s using (synset_id)
      where l.lemma in (label_text(container), label_key(container))
        and s.lexical_file in ('noun.food', 'noun.substance')
  )
order by 1;
