-- Store the session's lexicon tables (queries/lexicon/wordnet.sql) in the knowledge base, in
-- place of stored ones: `foonkb lexicon`. No parameters.
create or replace table main.lexicon_synsets as from temp.lexicon_synsets order by synset_id;
create or replace table main.lexicon_lemmas as from temp.lexicon_lemmas order by lemma, sense;
create or replace table main.lexicon_hypernyms as from temp.lexicon_hypernyms order by all;
-- Row counts, to report.
select 'lexicon_synsets' as name, count(*) as n from main.lexicon_synsets
union all select 'lexicon_lemmas', count(*) from main.lexicon_lemmas
union all select 'lexicon_hypernyms', count(*) from main.lexicon_hypernyms;
