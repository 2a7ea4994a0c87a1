-- Identity, deduplication and provenance in SQL (../shared/docs/reference-semantics.md, Identity):
-- from the staging tables (queries/load/staging.sql) to the temp tables the base tables are
-- filled from (queries/load/fill.sql). The same numbering as the Python reference
-- (loader/normalise.py): objects by first appearance (files in load order, blocks in file order,
-- inputs, then outputs, in written order), units by first occurrence.

-- Every written object with its identity: label, state set, ingredient multiset, container, as
-- one 64-bit hash (grouping and joining on it is several times faster than on the lists), and a
-- second hash of the same, taken in the other order, that tells a collision of the first apart
-- (queries/load/identity_collisions.sql). appearance orders objects by file (load order),
-- block, side (inputs first) and position, packed in one 128-bit integer.
create or replace temp table keyed_objects as
with keys as (
    select *, list_sort(list_distinct(states)) as state_set, list_sort(ingredients) as ingredient_bag
    from staged_objects
)
select source_id, block, side, position, flag, label, states, ingredients, container,
       hash(label, state_set, ingredient_bag, container) as identity,
       hash(container, ingredient_bag, state_set, label) as check_hash,
       (source_id::hugeint << 96) + (block::hugeint << 33) + ((side = 'output')::hugeint << 32) + position as appearance
from keys;

-- The distinct objects of the FOON, each as first written, numbered by first appearance.
create or replace temp table foon_objects as
with firsts as (
    select identity, min(appearance) as first from keyed_objects group by identity
)
select (row_number() over (order by f.first) - 1)::integer as object_id, k.identity, k.label, k.states,
       k.ingredients, k.container,
       list_sort(list_distinct(k.states)) as state_set, list_sort(k.ingredients) as ingredient_bag
from firsts f join keyed_objects k on k.appearance = f.first;

-- Each written object with its id.
create or replace temp table written_objects as
select k.source_id, k.block, k.side, k.position, k.flag, o.object_id
from keyed_objects k join foon_objects o using (identity);

-- Kitchen items, goals and dishes: the FOON's object, or a new one numbered after every FOON
-- object in list order (kitchen, goals, dishes).
create or replace temp table listed_objects as
with keyed as (
    select list, seq, label, states, ingredients, container,
           list_sort(list_distinct(states)) as state_set, list_sort(ingredients) as ingredient_bag,
           case list when 'kitchen' then 0 when 'goals' then 1 else 2 end as list_order
    from staged_listed
),
matched as (
    select k.*, o.object_id
    from keyed k left join foon_objects o
      on o.label = k.label and o.state_set = k.state_set and o.ingredient_bag = k.ingredient_bag
     and o.container is not distinct from k.container
),
new_objects as (
    select label, state_set, ingredient_bag, container, arg_min(states, (list_order, seq)) as states,
           arg_min(ingredients, (list_order, seq)) as ingredients, min((list_order, seq)) as first
    from matched where object_id is null group by label, state_set, ingredient_bag, container
),
numbered as (
    select *, ((select count(*) from foon_objects) + row_number() over (order by first) - 1)::integer as object_id
    from new_objects
)
select m.list, m.seq, coalesce(m.object_id, n.object_id) as object_id
from matched m left join numbered n
  on m.object_id is null and n.label = m.label and n.state_set = m.state_set
 and n.ingredient_bag = m.ingredient_bag and n.container is not distinct from m.container;

-- Every object, FOON and listed: the objects table's rows with their states and ingredients.
create or replace temp table all_objects as
select object_id, label, states, ingredients, container, true as in_foon from foon_objects
union all
select object_id, label, states, ingredients, container, false
from (
    select n.object_id, any_value(s.label) as label, any_value(s.states) as states,
           any_value(s.ingredients) as ingredients, any_value(s.container) as container
    from listed_objects n join staged_listed s using (list, seq)
    where n.object_id >= (select count(*) from foon_objects)
    group by n.object_id
);

-- Each occurrence with its objects as written and as distinct (each object once, where first
-- written, with the flag written there).
create or replace temp table occurrences as
-- (Lists are built unordered and sorted by position: an aggregate with ORDER BY costs more.)
with sides as (
    select source_id, block,
           list_sort(list({'position': position, 'object_id': object_id, 'flag': flag}) filter (side = 'input')) as ins,
           list_sort(list({'position': position, 'object_id': object_id, 'flag': flag}) filter (side = 'output')) as outs
    from written_objects group by source_id, block
),
complete as (
    select u.source_id, u.block, u.line, u.motion, u.motion_tag, u.motion_times, u.starred,
           coalesce(list_transform(s.ins, lambda x: x.object_id), []) as written_inputs,
           coalesce(list_transform(s.ins, lambda x: x.flag), []) as written_input_flags,
           coalesce(list_transform(s.outs, lambda x: x.object_id), []) as written_outputs,
           coalesce(list_transform(s.outs, lambda x: x.flag), []) as written_output_flags
    from staged_units u left join sides s using (source_id, block)
)
select *,
       list_filter(written_inputs, lambda x, i: list_position(written_inputs, x) = i) as inputs,
       list_filter(written_input_flags, lambda x, i: list_position(written_inputs, written_inputs[i]) = i) as input_flags,
       list_filter(written_outputs, lambda x, i: list_position(written_outputs, x) = i) as outputs,
       list_filter(written_output_flags, lambda x, i: list_position(written_outputs, written_outputs[i]) = i) as output_flags,
       row_number() over (order by source_id, block) as seq
from complete;

-- Units: motion, input set and output set; numbered by first occurrence, recorded as first written.
create or replace temp table occurrence_units as
with keyed as (
    select seq, motion, list_sort(inputs) as input_set, list_sort(outputs) as output_set from occurrences
),
firsts as (
    select motion, input_set, output_set, min(seq) as first from keyed group by all
),
numbered as (
    select *, (row_number() over (order by first) - 1)::integer as unit_id from firsts
)
select k.seq, n.unit_id, n.first = k.seq as is_first
from keyed k join numbered n using (motion, input_set, output_set);
