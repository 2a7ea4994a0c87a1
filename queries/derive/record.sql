-- One row of `derivation` (queries/derive/derivation.sql): relation, rows, engine, seconds,
-- base fingerprint.
insert into derivation values (?, ?, ?, ?, current_timestamp, ?, false);
