-- The units around the object $object, for `foonkb view`: the units that make it and that use it
-- (level 1), then the units that make an input of one of its makers and that use an output of
-- one of its users (level 2: two levels out, upstream and downstream). At most $limit units,
-- nearest first; `around` is how many there are in all.
--   foonkb sql --db foon.duckdb --file queries/view/neighbourhood.sql --param object=17 --param limit=200
with makes_it as (
    select distinct unit_id from unit_outputs where object_id = $object
),
uses_it as (
    select distinct unit_id from unit_inputs where object_id = $object
),
makes_its_inputs as (
    select distinct o.unit_id
    from makes_it m
    join unit_inputs i using (unit_id)
    join unit_outputs o on o.object_id = i.object_id
),
uses_its_outputs as (
    select distinct i.unit_id
    from uses_it u
    join unit_outputs o using (unit_id)
    join unit_inputs i on i.object_id = o.object_id
),
around as (
    select unit_id, 1 as level, 'makes' as role from makes_it
    union all select unit_id, 1, 'uses' from uses_it
    union all select unit_id, 2, 'makes' from makes_its_inputs
    union all select unit_id, 2, 'uses' from uses_its_outputs
),
nearest as (
    -- a unit both making and using it (or met at both levels) counts once, at its nearest level
    select unit_id, min(level) as level, arg_min(role, level * 2 + (role = 'uses')::integer) as role
    from around
    group by unit_id
)
select unit_id, level, role, count(*) over () as around
from nearest
order by level, role, unit_id
limit $limit;
