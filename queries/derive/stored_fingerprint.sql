-- The fingerprint of the base tables the stored derivation was made from (null if none).
select max(base_fingerprint) from derivation;
