-- What `foonkb load` reports: distinct units, objects (count(*): kitchen items, goals and dishes
-- the FOON lacks included), the objects its units mention (in_foon), source files, notes.
select (select count(*) from units), (select count(*) from objects), (select count(*) from objects where in_foon),
       (select count(*) from sources), (select count(*) from load_warnings where kind = 'note');
