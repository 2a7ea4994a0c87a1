-- Fill the knowledge base's base tables (loader/schema.sql, already created and empty in the
-- load's transaction) from the normalised temp tables of queries/load/normalise.sql, in the
-- order of their keys, as the Python reference writes them. The small side tables (kitchen, goals, utensils, ...) are written by
-- loader/store.py.

insert into sources select source_id, path, form, recipe, urls from staged_sources order by source_id;

-- Each temp table is sorted once by its key; the inserts scan it in that order (DuckDB keeps a
-- scan's order, preserve_insertion_order being on), so no insert sorts again.
create or replace temp table ordered_objects as select * from all_objects order by object_id;

insert into objects
select object_id, label, container, bare_tool(states, ingredients, container), in_foon
from ordered_objects;

insert into object_states
select object_id, unnest(range(len(states)))::integer, unnest(states) from ordered_objects;

insert into object_ingredients
select object_id, unnest(range(len(ingredients)))::integer, unnest(ingredients) from ordered_objects;

create or replace temp table first_occurrences as
select n.unit_id, o.* from occurrences o join occurrence_units n using (seq) where n.is_first order by n.unit_id;

insert into units
select unit_id, motion, len(inputs), len(outputs) from first_occurrences;

insert into unit_inputs
select unit_id, unnest(range(len(inputs)))::integer, unnest(inputs), unnest(input_flags)::boolean
from first_occurrences;

insert into unit_outputs
select unit_id, unnest(range(len(outputs)))::integer, unnest(outputs), unnest(output_flags)::boolean
from first_occurrences;

-- Each unit's inputs, then its outputs, as written.
insert into unit_written
select unit_id, w.side, w.position, w.object_id, w.in_motion
from (
    select unit_id, unnest(list_concat(
        list_transform(range(len(written_inputs)), lambda i: {
            'side': 'input', 'position': i::integer, 'object_id': written_inputs[i + 1],
            'in_motion': written_input_flags[i + 1]::boolean}),
        list_transform(range(len(written_outputs)), lambda i: {
            'side': 'output', 'position': i::integer, 'object_id': written_outputs[i + 1],
            'in_motion': written_output_flags[i + 1]::boolean})
    )) as w
    from first_occurrences
);

insert into unit_sources
select n.unit_id, o.source_id, o.line, o.block, o.motion_tag, o.motion_times, o.starred
from occurrences o join occurrence_units n using (seq) order by o.seq;

insert into load_warnings
select s.path, w.line, w.kind, w.message
from staged_warnings w join staged_sources s using (source_id)
order by w.kind <> 'skipped block', w.source_id, w.seq;

insert into motions
select motion, r.success_rate
from (select distinct motion from units union select motion from staged_motion_rates)
left join staged_motion_rates r using (motion)
order by motion;

insert into kitchen_items
select l.seq, l.object_id, o.in_foon, s.line, s.source
from listed_objects l join staged_listed s using (list, seq) join all_objects o using (object_id)
where l.list = 'kitchen' order by l.seq;

insert into goals
select l.seq, l.object_id, o.label, o.in_foon, s.line, s.source
from listed_objects l join staged_listed s using (list, seq) join all_objects o using (object_id)
where l.list = 'goals' order by l.seq;

insert into dishes
select s.category_id, s.position, l.object_id, o.in_foon, s.line, s.source
from listed_objects l join staged_listed s using (list, seq) join all_objects o using (object_id)
where l.list = 'dishes' order by l.seq;
