-- What `foonkb load` reports: distinct units, objects the units mention (in_foon), objects no unit
-- mentions (kitchen items, goals and dishes the FOON lacks: count(*) of objects is the two
-- together), source files, notes.
select (select count(*) from units), (select count(*) from objects where in_foon),
       (select count(*) from objects where not in_foon),
       (select count(*) from sources), (select count(*) from load_warnings where kind = 'note');
