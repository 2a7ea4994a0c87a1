-- A fingerprint of the base tables derive and the planner read: row counts and an
-- order-independent hash of every row (bit_xor of row hashes). `foonkb derive` stores it in
-- `derivation`; planning compares it with the tables as they are now, so derived tables made
-- from other base tables (changed since by `foonkb sql --write`, say) are never used.
select hash(list_value(
    (select count(*) from units),              (select bit_xor(hash(t)) from units t),
    (select count(*) from unit_inputs),        (select bit_xor(hash(t)) from unit_inputs t),
    (select count(*) from unit_outputs),       (select bit_xor(hash(t)) from unit_outputs t),
    (select count(*) from objects),            (select bit_xor(hash(t)) from objects t),
    (select count(*) from object_states),      (select bit_xor(hash(t)) from object_states t),
    (select count(*) from object_ingredients), (select bit_xor(hash(t)) from object_ingredients t),
    (select count(*) from motions),            (select bit_xor(hash(t)) from motions t),
    (select count(*) from utensils),           (select bit_xor(hash(t)) from utensils t),
    (select count(*) from kitchen_items),      (select bit_xor(hash(t)) from kitchen_items t),
    (select count(*) from goals),              (select bit_xor(hash(t)) from goals t)
)) as fingerprint;
