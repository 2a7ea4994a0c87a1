-- Which kitchen items unlock the most: for each kitchen item, how many reachable objects need it in
-- their shallowest task tree (idfs: the first unit, by id, among those making the object in the
-- fewest rounds; its required inputs; recursively down to the kitchen). An item many trees need
-- is one the kitchen can least do without. Needs `foonkb derive`.
--   foonkb sql --db foon.duckdb -f queries/analytics/kitchen_unlocks.sql
with recursive choice as (
    select distinct on (p.o) p.o as object_id, p.u as unit_id
    from produces p
    join unit_depth ud on ud.u = p.u
    join depth d on d.o = p.o
    where ud.d <= d.d and p.o not in (select object_id from kitchen_items)
    order by p.o, p.u
),
needs(object_id, needed) as (
    select c.object_id, r.o from choice c join required r on r.u = c.unit_id
    union
    select n.object_id, r.o
    from needs n
    join choice c on c.object_id = n.needed
    join required r on r.u = c.unit_id
)
select
    o.label,
    coalesce((select string_agg(s.state, ', ' order by s.position) from object_states s where s.object_id = o.object_id), '') as states,
    o.container,
    count(distinct n.object_id) as objects_needing_it
from needs n
join objects o on o.object_id = n.needed
where n.needed in (select object_id from kitchen_items)
group by o.object_id, o.label, o.container
order by objects_needing_it desc, o.label, o.object_id;
