-- What a knowledge base holds: one row of counts. objects is count(*) of objects, as `foonkb load`
-- says it; objects_in_units leaves out the kitchen items, goals and dishes no unit mentions.
-- duckdb foon.duckdb < queries/stats.sql
select
    (select count(*) from units)                                   as units,
    (select count(*) from unit_sources)                            as blocks_read,
    (select count(*) from objects)                                 as objects,
    (select count(*) from objects where in_foon)                   as objects_in_units,
    (select count(distinct motion) from units)                     as motions,
    (select count(*) from motions where success_rate is not null)  as motions_rated,
    (select count(*) from sources)                                 as recipes,
    (select count(*) from kitchen_items)                           as kitchen_items,
    (select count(*) from kitchen_items where in_foon)             as kitchen_items_in_foon,
    (select count(*) from goals)                                   as goals,
    (select count(*) from goals where in_foon)                     as goals_in_foon,
    (select count(*) from utensils)                                as utensils,
    (select count(*) from load_warnings where kind = 'skipped block') as blocks_skipped,
    (select count(*) from load_warnings where kind = 'note')       as load_notes
