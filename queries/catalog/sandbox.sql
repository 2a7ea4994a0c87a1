-- What `foonkb sql` runs on a read-only knowledge base before a user's query: nothing outside the
-- result may change. No file or network access (ATTACH, COPY ... TO, EXPORT DATABASE, read_csv,
-- INSTALL, LOAD of an extension file are refused), no automatic extension installs or loads, and
-- (sandbox_lock.sql, for a user's SQL) the configuration locked so no query can undo this.
-- DuckDB cannot turn external access back on, nor widen allowed_directories, once it is off.
set enable_external_access = false;
set autoinstall_known_extensions = false;
set autoload_known_extensions = false;
