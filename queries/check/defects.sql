-- Every defect rules/check.dl found, one row each, in the order `foonkb check` prints them: by
-- tree, step (the dish last), rule and the object's position in the step. Reads the check_*
-- temporary tables foonkb/llm/check.py made; keeps the rows as check_defects for SQL to ask about.

-- One row per defect `foonkb check` found in a tree, in the order it prints them.
-- column tree: the tree (-> check_trees.tree)
-- column step: the step's number in the tree, from 1 (null: the dish)
-- column line: the line of the tree's file the step opens on (null: the dish)
-- column motion: the step's motion (null: the dish)
-- column rule: the rule broken: used-unmade, not-brought, unseen-state-change, unknown-motion, never-reaches, from-nothing or unknown-state
-- column tree_object_id: the object, numbered for this check (-> check_objects.object_id; not objects.object_id; null: none)
-- column object_id: the knowledge base's object that is the same object (-> objects.object_id; null: it has none, or no object)
-- column detail: the ingredient (not-brought, never-reaches), the motion (unknown-motion), the change as JSON (unseen-state-change), the state (unknown-state), 'listed' (used-unmade: the recipe lists the food)
create or replace temp table check_defects as
with rows as (
    select s.tree, s."number" as step, s.line, s.motion, 'used-unmade' as rule, 1 as rank,
           d.object_id, i.position, null::varchar as detail
    from check_used_unmade d join check_steps s using (unit_id)
    join check_inputs i on i.unit_id = d.unit_id and i.object_id = d.object_id
    union all
    select s.tree, s."number", s.line, s.motion, 'not-brought', 2, d.object_id, o.position, d.ingredient
    from check_not_brought d join check_steps s using (unit_id)
    join check_outputs o on o.unit_id = d.unit_id and o.object_id = d.object_id
    union all
    select s.tree, s."number", s.line, s.motion, 'unseen-state-change', 3, d.output, o.position,
           '{"input": ' || d.input || ', "from": ' || to_json(d."from") || ', "to": ' || to_json(d."to") || '}'
    from check_unseen_change d join check_steps s using (unit_id)
    join check_outputs o on o.unit_id = d.unit_id and o.object_id = d.output
    union all
    select s.tree, s."number", s.line, s.motion, 'unknown-motion', 4, null, 0, d.motion
    from check_unknown_motion d join check_steps s using (unit_id)
    union all
    select s.tree, s."number", s.line, s.motion, 'from-nothing', 6, d.object_id, o.position, null
    from check_from_nothing d join check_steps s using (unit_id)
    join check_outputs o on o.unit_id = d.unit_id and o.object_id = d.object_id
    union all
    select s.tree, s."number", s.line, s.motion, 'unknown-state', 7, d.object_id,
           i.position, d.state
    from check_unknown_state d join check_steps s using (unit_id)
    join check_inputs i on i.unit_id = d.unit_id and i.object_id = d.object_id
    union all
    select d.tree, null, null, null, 'never-reaches', 5, null, l.first_line, d.label
    from check_never_reaches d
    join (select tree, label, min(line) as first_line from check_listed group by all) l using (tree, label)
)
select r.tree, r.step, r.line, r.motion, r.rule, r.object_id as tree_object_id, o.kb_object_id as object_id,
       case when r.rule = 'used-unmade' and exists (
           select 1 from check_listed l join check_objects x on x.label = l.label
           where l.tree = r.tree and x.object_id = r.object_id) then 'listed' else r.detail end as detail
from rows r left join check_objects o on o.object_id = r.object_id
order by r.tree, r.step nulls last, r.rank, r.position, r.detail;
select tree, step, line, motion, rule, tree_object_id, detail from check_defects;
