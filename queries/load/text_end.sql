-- The SQL parser's tables that outlive a batch, dropped once its files are staged.
drop table if exists text_handed_back;
drop table if exists text_url_rows;
drop table if exists text_files;
