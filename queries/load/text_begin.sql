-- Before the SQL parser's first batch (loader/text_sql.py): what it gathers over all batches.
-- The files it hands to the Python parser (a problem in any batch, or unreadable bytes).
create or replace temp table text_handed_back (source_id integer);
-- The '# Source:' lines of each file, with where they stand.
create or replace temp table text_url_rows (source_id integer, chunk integer, piece integer, idx integer, url varchar);
