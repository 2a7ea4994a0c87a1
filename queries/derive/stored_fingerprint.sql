-- The fingerprint of the base tables the stored derivation was made from, and whether a later
-- `foonkb sql --write` marked it stale (no rows: nothing was derived).
select max(base_fingerprint) as fingerprint, bool_or(stale) as stale from derivation;
