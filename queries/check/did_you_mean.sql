-- "Did you mean" for `foonkb check`: for each label asked ($asked), the names spelled the same
-- but for spaces, '-', '_' and a plural (cherrytomatoes: cherry tomato; mixingbowl: mixing bowl;
-- cherries: cherry), among the knowledge base's labels and ingredients (source 'kb'), the trees'
-- (source 'tree', with its tree), the recipes' (source 'recipe') and the
-- knowledge base's motions (source 'motion'). Needs queries/adapt/setup.sql
-- first (squashed_key, label_forms). Check reports the tree as written; this only names a likely fix.
with names as (
    select label as name, 'kb' as source, null::varchar as tree from label_forms
    union
    select o.label, 'tree', s.tree from check_objects o
    join (select object_id, unit_id from check_inputs union all select object_id, unit_id from check_outputs) u using (object_id)
    join check_steps s using (unit_id)
    union
    select i.ingredient, 'tree', s.tree from check_object_ingredients i
    join (select object_id, unit_id from check_inputs union all select object_id, unit_id from check_outputs) u using (object_id)
    join check_steps s using (unit_id)
    union
    select label, 'recipe', tree from check_listed
    union
    select motion, 'motion', null from motions
),
squashed as (
    select name, source, tree, squashed_key(name) as key from names
)
select a.asked, n.name, n.source, n.tree
from (select unnest($asked::varchar[]) as asked) a
join squashed n on n.key = squashed_key(a.asked) and n.name <> a.asked
order by a.asked, n.source, n.name;
