-- After queries/catalog/sandbox.sql, before a user's own SQL (`foonkb sql`): no setting can be
-- changed any more. `datalog --db --print`, which runs no SQL of the user's, leaves it unlocked,
-- since its evaluation sets the number of threads and the memory limit.
set lock_configuration = true;
