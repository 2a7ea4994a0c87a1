-- Identity hashes (queries/load/normalise.sql) that two distinct objects share: the second hash
-- of their identity differs. A load stops rather than merge them; with 64-bit hashes this takes
-- billions of objects, and both hashes colliding at once is beyond any corpus.
select count(*) from (
    select identity from keyed_objects group by identity having min(check_hash) <> max(check_hash)
);
