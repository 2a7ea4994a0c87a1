-- Motion frequency: how many distinct units perform each motion, how many blocks of the files
-- wrote it (duplicates included), in how many recipes, and its success rate (motion.txt).
--   foonkb sql --db foon.duckdb --file queries/analytics/motion_frequency.sql
select
    un.motion,
    count(distinct un.unit_id) as units,
    count(*) as blocks,
    count(distinct us.source_id) as recipes,
    any_value(m.success_rate) as success_rate
from units un
join unit_sources us on us.unit_id = un.unit_id
left join motions m on m.motion = un.motion
group by un.motion
order by units desc, un.motion;
