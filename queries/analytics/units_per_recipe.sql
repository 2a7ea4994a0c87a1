-- Units per recipe: for each file loaded, the blocks it wrote, the distinct units among them, and
-- how many of those units no other file has (what this recipe adds to the universal FOON). Meant
-- for corpora of one file per recipe (foon-111, subgraphs): on a merged FOON read from one file,
-- such as the universal FOON, it is one row about that file, and `foonkb report` leaves it out.
--   foonkb sql --db foon.duckdb --file queries/analytics/units_per_recipe.sql
with per_unit as (
    select unit_id, count(distinct source_id) as files from unit_sources group by unit_id
)
select
    s.recipe,
    s.form,
    count(*) as blocks,
    count(distinct us.unit_id) as units,
    count(distinct us.unit_id) filter (where pu.files = 1) as units_only_here
from sources s
join unit_sources us on us.source_id = s.source_id
join per_unit pu on pu.unit_id = us.unit_id
group by s.source_id, s.recipe, s.form
order by units desc, s.recipe;
