-- Recipes per dish type: the dish a recipe makes is the label of the food its last unit puts
-- somewhere (the first output inside a container, `garlic bread` in [plate], else the first
-- output that is no bare tool), so three garlic bread recipes count as one dish with three
-- recipes. Meant for corpora of one file per recipe (foon-111, subgraphs): on a merged FOON read
-- from one file, such as the universal FOON, it is one meaningless row, and `foonkb report` leaves
-- it out. A recipe whose last unit only switches the oven off shows as `oven`.
--   foonkb sql --db foon.duckdb --file queries/analytics/recipes_per_dish.sql
with last_block as (
    select source_id, max(block) as block from unit_sources group by source_id
),
dish as (
    select distinct on (us.source_id) us.source_id, o.label as dish
    from last_block lb
    join unit_sources us on us.source_id = lb.source_id and us.block = lb.block
    join unit_outputs p on p.unit_id = us.unit_id
    join objects o on o.object_id = p.object_id
    where not o.is_bare_tool
    order by us.source_id,
             o.container is not null desc,
             p.position
)
select
    d.dish,
    count(*) as recipes,
    array_to_string(list_slice(list(s.recipe order by s.recipe), 1, 3), ', ') as first_three
from dish d join sources s using (source_id)
group by d.dish
order by recipes desc, d.dish;
