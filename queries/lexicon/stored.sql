-- The lexicon tables a session can read (foonkb/adapt/lexicon.py): stored in the knowledge base
-- (temporary false) or built for this session only (true). No parameters.
select table_name, temporary from duckdb_tables()
where table_name in ('lexicon_synsets', 'lexicon_lemmas', 'lexicon_hypernyms')
order by all;
