-- Before queries/catalog/sandbox.sql, when foonkb itself must still read and write files: only
-- under $dir, a new private folder of foonkb's (`datalog --db --print` with the Soufflé engine
-- writes its fact files there and reads its outputs back). A user's view cannot reach anything else.
set allowed_directories = [$dir];
