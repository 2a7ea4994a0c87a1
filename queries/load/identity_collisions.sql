-- Identity hashes (object_identity and object_check, queries/load/staging.sql) that two distinct
-- objects share, written or listed: the second hash of their identity differs. A load stops
-- rather than merge them; with 64-bit hashes this takes billions of objects, and both hashes
-- colliding at once is beyond any corpus.
with known as (
    select identity, check_hash from foon_objects
    union all
    select identity, check_hash from listed_new_objects
)
select (select count(*) from foon_objects where collides)
     + (select count(*) from listed_keyed l join known k using (identity) where l.check_hash <> k.check_hash);
