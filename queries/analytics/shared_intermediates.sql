-- The most shared intermediate objects: objects some recipe makes (an output of one of its units,
-- bare tools excluded) that units of other recipes take as input. One row per object, with the
-- number of other recipes that use it and of recipes that make it (the first three named). The
-- object is its readable line (the object_text view). Meant for corpora of one file per recipe
-- (foon-111, subgraphs): on a merged FOON read from one file, such as the universal FOON, there
-- are no other recipes and it gives no row, and `foonkb report` leaves it out.
--   foonkb sql --db foon.duckdb --file queries/analytics/shared_intermediates.sql
with made as (
    select distinct p.object_id, us.source_id
    from unit_outputs p join unit_sources us using (unit_id) join objects o using (object_id)
    where not o.is_bare_tool
),
used as (
    select distinct i.object_id, us.source_id
    from unit_inputs i join unit_sources us using (unit_id)
),
shared as (
    select m.object_id, count(distinct u.source_id) as used_by_other_recipes
    from made m
    join used u on u.object_id = m.object_id
    where not exists (select 1 from made m2 where m2.object_id = m.object_id and m2.source_id = u.source_id)
    group by m.object_id
)
select
    t.text as object,
    sh.used_by_other_recipes,
    (select count(*) from made m where m.object_id = t.object_id) as made_by_recipes,
    (select array_to_string(list_slice(list(distinct src.recipe order by src.recipe), 1, 3), ', ')
       from made m join sources src using (source_id) where m.object_id = t.object_id) as made_by_first_three
from shared sh
join object_text t on t.object_id = sh.object_id
order by sh.used_by_other_recipes desc, t.text, t.object_id;
