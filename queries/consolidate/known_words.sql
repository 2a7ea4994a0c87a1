-- The words a glued label may be split into (foonkb consolidate), read once per run: every
-- one-word noun of the lexicon (WordNet 3.0's index.noun in $folder, the file
-- queries/lexicon/wordnet.sql reads lexicon_lemmas from; only its first column is read here) and
-- every word of a name of the knowledge base (consolidate_names), of at least three letters.
with nouns as (
    select split_part(column0, ' ', 1) as word
    from read_csv($folder || '/index.noun', columns = {'column0': 'varchar'}, delim = chr(1), quote = '', escape = '',
                  header = false, auto_detect = false)
    where not starts_with(column0, '  ')
)
select word from nouns where regexp_full_match(word, '[a-z]{3,}')
union
select word from (select unnest(string_split(text, ' ')) as word from consolidate_names) where regexp_full_match(word, '[a-z]{3,}');
