-- The sense a substitute is kin to its ingredient by, where the ingredient has another food sense
-- (issue 44, item 3): chocolate is kin to cocoa through the beverage cocoa, and cocoa is a powder
-- too, so in a cake that kinship is the wrong sense. Needs queries/adapt/kinship.sql run first
-- (kinship.through_id) and the lexicon tables. Parameter: $senses, the synset names of
-- rules/cook_term.facts' `sense` kind (beverage). One row per (wanted, known, sense): the synset
-- kinship goes through is, or is a kind of (through any number of is-a steps), a synset named
-- `sense`, and `wanted` (or its singular) has a food sense that is neither. rules/cook.dl's
-- substitute_sense takes these rows and rejects the substitute where the dish type is not one the
-- sense fits.
with recursive
sense as (
    select s.synset_id, s.name
    from lexicon_synsets s where s.name in (select unnest($senses::varchar[])) and s.lexical_file = 'noun.food'
),
under(synset_id, sense) as (
    -- Every synset under (or equal to) a listed sense, walked down the hypernym links.
    select synset_id, name from sense
    union
    select h.synset_id, u.sense from lexicon_hypernyms h join under u on h.hypernym_id = u.synset_id
),
kin as (
    select distinct k.wanted, k.known, u.sense
    from kinship k join under u on u.synset_id = k.through_id
),
wanted_sense as (
    select distinct k.wanted, l.synset_id
    from (select distinct wanted from kin) k
    join lexicon_lemmas l on l.lemma in (label_text(k.wanted), label_key(k.wanted))
    join lexicon_synsets s on s.synset_id = l.synset_id and s.lexical_file = 'noun.food'
)
select k.wanted, k.known, k.sense
from kin k
where exists (
    select 1 from wanted_sense w
    where w.wanted = k.wanted
      and not exists (select 1 from under u where u.synset_id = w.synset_id and u.sense = k.sense)
)
order by k.wanted, k.known, k.sense;
