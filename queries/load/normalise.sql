-- Identity, deduplication and provenance in SQL (../shared/docs/reference-semantics.md, Identity):
-- from the staging tables (queries/load/staging.sql) to the temp tables the base tables are
-- filled from (queries/load/fill.sql). The same numbering as the Python reference
-- (loader/normalise.py): objects by first appearance (files in load order, blocks in file order,
-- inputs, then outputs, in written order), units by first occurrence.

-- Where an object is written: it orders objects by file (load order), block, side (inputs
-- first) and position, packed in one 128-bit integer.
create or replace temp macro appearance(source_id, block, side, position) as
    (source_id::hugeint << 96) + (block::hugeint << 33) + ((side = 'output')::hugeint << 32) + position;

-- Every written object with its identity (object_identity and object_check, in
-- queries/load/staging.sql: where the stager left them null), without its lists (its staged row
-- keeps them). (CASE, not COALESCE: DuckDB hashes only the rows a CASE branch takes, but every
-- argument of a COALESCE: 0.25 s against 0.07 s at 100x.)
create or replace temp table keyed_objects as
select source_id, block, side, position, flag,
       case when identity is null then object_identity(label, states, ingredients, container) else identity end as identity,
       case when check_hash is null then object_check(label, states, ingredients, container) else check_hash end as check_hash,
       appearance(source_id, block, side, position) as appearance
from staged_objects;

-- The distinct objects of the FOON, each as first written (its staged row found by its
-- appearance, which is unique), numbered by first appearance; collides: objects of this identity
-- have another second hash (a collision, counted by identity_collisions.sql).
create or replace temp table foon_objects as
with firsts as (
    select identity, min(appearance) as first, arg_min(check_hash, appearance) as check_hash,
           min(check_hash) <> max(check_hash) as collides
    from keyed_objects group by identity
),
-- (numbered before the lists are joined: a window over the wide rows sorts the lists too)
numbered as (
    select (row_number() over (order by first) - 1)::integer as object_id, * from firsts
)
select f.object_id, f.identity, f.check_hash, f.collides, s.label, s.states, s.ingredients, s.container
from numbered f join staged_objects s on appearance(s.source_id, s.block, s.side, s.position) = f.first;

-- The staged objects are read: their lists, the most a load holds, are freed now rather than at
-- its end (the load normalises outside its write transaction, so a drop frees at once).
drop table staged_objects;

-- Each written object with its id.
create or replace temp table written_objects as
select k.source_id, k.block, k.side, k.position, k.flag, o.object_id
from keyed_objects k join foon_objects o using (identity);

-- Kitchen items, goals and dishes, in list order (kitchen, goals, dishes), with their identity.
create or replace temp table listed_keyed as
select list, seq, label, states, ingredients, container,
       object_identity(label, states, ingredients, container) as identity,
       object_check(label, states, ingredients, container) as check_hash,
       {'list': case list when 'kitchen' then 0 when 'goals' then 1 else 2 end, 'seq': seq} as appearance
from staged_listed;

-- The listed objects the FOON lacks, each as first listed, numbered after every FOON object.
create or replace temp table listed_new_objects as
with firsts as (
    select identity, min(appearance) as first from listed_keyed
    where identity not in (select identity from foon_objects)
    group by identity
)
select ((select count(*) from foon_objects) + row_number() over (order by f.first) - 1)::integer as object_id,
       k.identity, k.check_hash, k.label, k.states, k.ingredients, k.container
from firsts f join listed_keyed k on k.appearance = f.first;

-- Each kitchen item, goal and dish with its object: the FOON's, or a new one.
create or replace temp table listed_objects as
select l.list, l.seq, o.object_id
from listed_keyed l
join (select object_id, identity from foon_objects union all select object_id, identity from listed_new_objects) o
  using (identity);

-- Every object, FOON and listed: the objects table's rows with their states and ingredients.
create or replace temp table all_objects as
select object_id, label, states, ingredients, container, true as in_foon from foon_objects
union all
select object_id, label, states, ingredients, container, false from listed_new_objects;

-- Each occurrence with its objects as written and as distinct (each object once, where first
-- written, with the flag written there).
create or replace temp table occurrences as
-- (Lists are built unordered and sorted by position: an aggregate with ORDER BY costs more. Each
-- written object is packed in one integer, position above object id above flag (0 or 1, 2 bits
-- with NULL): sorting integers is cheaper than sorting structs, 0.26 s against 0.36 s at 100x.)
with sides as (
    select source_id, block,
           list_sort(list((position::bigint << 34) | (object_id::bigint << 2) | coalesce(flag + 1, 0)) filter (side = 'input')) as ins,
           list_sort(list((position::bigint << 34) | (object_id::bigint << 2) | coalesce(flag + 1, 0)) filter (side = 'output')) as outs
    from written_objects group by source_id, block
),
complete as (
    select u.source_id, u.block, u.line, u.motion, u.motion_tag, u.motion_times, u.starred,
           coalesce(list_transform(s.ins, lambda x: ((x >> 2) & 4294967295)::integer), []) as written_inputs,
           coalesce(list_transform(s.ins, lambda x: nullif(x & 3, 0)::integer - 1), []) as written_input_flags,
           coalesce(list_transform(s.outs, lambda x: ((x >> 2) & 4294967295)::integer), []) as written_outputs,
           coalesce(list_transform(s.outs, lambda x: nullif(x & 3, 0)::integer - 1), []) as written_output_flags
    from staged_units u left join sides s using (source_id, block)
)
select *,
       list_filter(written_inputs, lambda x, i: list_position(written_inputs, x) = i) as inputs,
       list_filter(written_input_flags, lambda x, i: list_position(written_inputs, written_inputs[i]) = i) as input_flags,
       list_filter(written_outputs, lambda x, i: list_position(written_outputs, x) = i) as outputs,
       list_filter(written_output_flags, lambda x, i: list_position(written_outputs, written_outputs[i]) = i) as output_flags,
       -- (ordered by file and block: both packed in one integer, so that no sort is needed)
       (source_id::bigint << 32) + block as seq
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
