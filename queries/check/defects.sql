-- Every defect rules/check.dl found, one row each, in the order `foonkb check` prints them: by
-- tree, step (the dish last), rule and the object's position in the step. Reads the check_*
-- temporary tables foonkb/check.py made; keeps the rows as check_defects for SQL to ask about:
--   tree, step (null: the dish), line, motion, rule, object_id (null: none), detail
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
    select d.tree, null, null, null, 'never-reaches', 5, null, l.first_line, d.label
    from check_never_reaches d
    join (select tree, label, min(line) as first_line from check_listed group by all) l using (tree, label)
)
select tree, step, line, motion, rule, object_id, detail from rows
order by tree, step nulls last, rank, position, detail;
select * from check_defects;
