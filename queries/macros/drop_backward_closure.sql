-- Drop the temporary macro of queries/macros/backward_closure.sql once the query that read it has
-- run, so that a connection foonkb was given (a notebook's) keeps nothing of it.
drop macro table if exists temp.backward_closure;
