-- Which kitchen items unlock the most: for each kitchen item, how many reachable objects need it in
-- their shallowest task tree (the `idfs` choice stored by `foonkb derive`: the first unit, by id,
-- among those making the object in the fewest rounds; its required inputs; recursively down to
-- the kitchen). An item many trees need is one the kitchen can least do without. Needs
-- `foonkb derive`.
--   foonkb sql --db foon.duckdb --file queries/analytics/kitchen_unlocks.sql
with recursive needs(object_id, needed) as (
    select c.object_id, e.input_object_id
    from choice c join required_input e using (unit_id) where c.strategy = 'idfs'
    union
    select n.object_id, e.input_object_id
    from needs n
    join choice c on c.strategy = 'idfs' and c.object_id = n.needed
    join required_input e on e.unit_id = c.unit_id
)
select
    t.text as kitchen_item,
    count(distinct n.object_id) as objects_needing_it
from needs n
join object_text t on t.object_id = n.needed
where n.needed in (select object_id from kitchen_items)
group by t.object_id, t.text
order by objects_needing_it desc, t.text, t.object_id;
