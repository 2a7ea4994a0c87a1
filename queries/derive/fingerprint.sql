-- A fingerprint of the base tables derive and the planner read: row counts and an
-- order-independent hash of every row (bit_xor of row hashes). `foonkb derive` stores it in
-- `derivation`; planning compares it with the tables as they are now, so derived tables made
-- from other base tables (changed since by `foonkb sql --write`, say) are never used.
-- One scan per table in a `union all` (DuckDB plans twenty scalar subqueries several times
-- slower); the list hashed is the same as the earlier
-- hash(list_value(count of units, hash of units, count of unit_inputs, ...)), so a file
-- derived by an earlier foonkb keeps its fingerprint.
select hash(flatten(list([n_rows, row_hash] order by position))) as fingerprint
from (
    select 1 as position, count(*) as n_rows, bit_xor(hash(t)) as row_hash from units t
    union all select 2, count(*), bit_xor(hash(t)) from unit_inputs t
    union all select 3, count(*), bit_xor(hash(t)) from unit_outputs t
    union all select 4, count(*), bit_xor(hash(t)) from objects t
    union all select 5, count(*), bit_xor(hash(t)) from object_states t
    union all select 6, count(*), bit_xor(hash(t)) from object_ingredients t
    union all select 7, count(*), bit_xor(hash(t)) from motions t
    union all select 8, count(*), bit_xor(hash(t)) from utensils t
    union all select 9, count(*), bit_xor(hash(t)) from kitchen_items t
    union all select 10, count(*), bit_xor(hash(t)) from goals t
);
