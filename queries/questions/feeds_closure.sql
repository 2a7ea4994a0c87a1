-- Which units feed which, however indirectly? The SQL twin of rules/questions/feeds_closure.dl.
--   duckdb foon.duckdb < queries/questions/feeds_closure.sql
with recursive feeds(u, v) as (
    select distinct o.unit_id, i.unit_id from unit_outputs o join unit_inputs i on i.object_id = o.object_id
),
feeds_closure(u, v) as (
    select u, v from feeds
    union
    select c.u, f.v from feeds_closure c join feeds f on f.u = c.v
)
select u, v from feeds_closure;
