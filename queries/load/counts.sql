-- What `foonkb load` reports: distinct units, objects of the FOON, source files, notes.
select (select count(*) from units), (select count(*) from objects where in_foon),
       (select count(*) from sources), (select count(*) from load_warnings where kind = 'note');
