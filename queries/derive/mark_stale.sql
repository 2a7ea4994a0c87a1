-- Mark what derive stored as stale: the base tables changed since (`foonkb sql --write`).
update derivation set stale = true;
