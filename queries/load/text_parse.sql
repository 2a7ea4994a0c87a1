-- FOON text parsed by DuckDB: the fast path of `foonkb load` (loader/text_sql.py).
--
-- Run once per batch of chunks (loader/text_sql.py). Input: text_chunks(source_id, chunk,
-- first_line, content), files cut at separator lines into chunks numbered in file order (a chunk
-- holds whole lines, without the line end after its last), and text_offsets(source_id, blocks, notes),
-- what earlier batches staged of each file, where its numbering goes on.
-- The work is done on lists, block by block, rather than with window functions over every line:
-- a block is small, and a window over millions of lines costs seconds. The loader sends only files
-- whose bytes are printable ASCII, TAB and line ends (LF or CRLF); any other file is read by the
-- Python parser (loader/foon_text.py), which this script reads exactly as: same lines, blocks,
-- objects, states, ingredients, containers, flags, motions and times.
-- Output, temp tables:
--   text_blocks    one row per block, its lines as a list;
--   text_nodes     one row per O, S or M line, with its block, read;
--   text_problems  files where some line or block is not a well-formed unit: the Python parser
--                  reads them again and reports the first error as FILE:LINE (or skips the block);
--   text_notes     what the loader notes about units it keeps;
--   text_units     one row per block (unit occurrence);
--   text_objects   one row per O line (the objects of each occurrence);
--   text_urls      the '# Source:' lines of each file.
-- text_stage.sql moves them to the staging tables; text_drop.sql drops them.

-- The blocks: what lies between two lines starting with '//', as a list of lines (a CR before
-- the LF is not part of a line; the loader sends no file with a CR elsewhere). Splitting
-- LF || chunk at the separator lines gives pieces whose first element stands for the separator
-- line (or, in the chunk's first piece, for the line before the chunk) and is blank; line0 is
-- that line's number, so lines[i] is line line0 + i - 1.
-- kinds is a string of one character per line, its first: 'O', 'S' or 'M' for a node, '#' for a
-- comment, chr(1) for an empty line (no file sent here has control characters). Any other
-- (a tag after white space, a line of spaces) is left to the Python parser, which reads more
-- layouts than this script needs to. objs[i] is the number of O lines up to line i, m the
-- position of the first M line. (String functions on kinds cost far less than list functions on
-- a list of kinds: counting O lines over list slices was half the time of this statement.)
create or replace temp table text_blocks as
with split as (
    select source_id, chunk, first_line,
           string_split_regex(chr(10) || replace(content, chr(13) || chr(10), chr(10)), '\n//[^\n]*') as pieces
    from text_chunks
),
pieces as (
    select source_id, chunk, first_line, unnest(range(len(pieces))) as piece, unnest(pieces) as text from split
),
lined as (
    select source_id, chunk, first_line, piece,
           string_split(text, chr(10)) as lines
    from pieces
),
placed as (
    select *,
           first_line - 1 + coalesce(sum(len(lines)) over (
               partition by chunk order by piece rows between unbounded preceding and 1 preceding), 0) as line0,
           array_to_string(list_transform(lines, lambda x: if(x = '', chr(1), left(x, 1))), '') as kinds
    from lined
)
select source_id, chunk, piece, line0, lines, kinds,
       list_transform(range(1, len(lines) + 1), lambda i: i - length(replace(left(kinds, i), 'O', ''))) as objs,
       nullif(strpos(kinds, 'M'), 0) as m,
       length(kinds) - length(replace(kinds, 'M', '')) as motions,
       nullif(least(coalesce(nullif(strpos(kinds, 'O'), 0), 1 << 30), coalesce(nullif(strpos(kinds, 'S'), 0), 1 << 30),
                    coalesce(nullif(strpos(kinds, 'M'), 0), 1 << 30)), 1 << 30) as first_node,
       translate(kinds, chr(1) || '#OSM', '') <> '' as irregular
from placed;

-- More opening than closing braces, or brackets, in a text: the Python parser's "unterminated".
create or replace temp macro unbalanced(text) as
    length(text) - length(replace(text, '{', '')) > length(text) - length(replace(text, '}', ''))
    or length(text) - length(replace(text, '[', '')) > length(text) - length(replace(text, ']', ''));

-- The node lines (O, S, M), read: where they stand (idx in the block, obj the O lines up to
-- them, m and obj_m the block's motion line and its obj), and for an O line its label and flag,
-- for an S line what it gives its object (obj, the block's obj-th O line): a plain state, the
-- ingredients ({a,b}) or the container ([bowl]), or a problem the Python parser names.
create or replace temp table text_nodes as
with exploded as (
    select source_id, chunk, piece, line0, m, objs[m] as obj_m,
           unnest(lines) as text, unnest(objs) as obj, unnest(range(1, len(lines) + 1)) as idx
    from text_blocks where first_node is not null
),
fields as (
    select source_id, chunk, piece, (line0 + idx - 1)::integer as line, idx, kind, obj, m, obj_m,
           regexp_full_match(f[1], '[OSM][0-9]*') and len(f) > 1 as well_tagged,
           coalesce(f[2], '') as second, coalesce(f[3], '') as third
    from (select *, left(text, 1) as kind, string_split(text, chr(9)) as f from exploded)
    where kind in ('O', 'S', 'M')
),
s as (
    select *, lower(trim(second)) as name, trim(third) as argument,
           contains(second, '{') or contains(second, '[') or contains(third, '{') or contains(third, '[') as brackets
    from fields
),
a as (
    select *, starts_with(argument, '{') as braced, starts_with(argument, '[') as bracketed from s
)
select source_id, chunk, piece, line, idx, kind, obj, m, obj_m, well_tagged, name,
       case when kind = 'O' then case trim(third) when '0' then 0 when '1' then 1 end end as flag,
       case
           when kind <> 'S' or not well_tagged then null
           when obj = 0 or (m is not null and idx > m and obj = obj_m) then 'no owner'
           when brackets and (unbalanced(second) or (not braced and not bracketed and unbalanced(argument)))
               then 'unterminated'
           when name = '' and argument = '' then 'empty'
           when argument = '' then 'state'
           when braced then case when ends_with(argument, '}') then 'ingredients' else 'unterminated' end
           when bracketed then case when ends_with(argument, ']') then 'container' else 'unterminated' end
           else 'state'
       end as reading,
       -- (what a line in braces or brackets gives is not a state: left null)
       case when kind = 'S' and not braced and not bracketed then
           case when argument = '' then name else lower(trim(second || ' ' || argument)) end
       end as state,
       case when kind = 'S' and braced then list_filter(
           list_transform(string_split(argument[2:-2], ','), lambda x: lower(trim(x))), lambda x: x <> ''
       ) end as ingredients,
       case when kind = 'S' and bracketed then lower(trim(argument[2:-2])) end as container
from a;

-- The files the Python parser must read: a line this script does not read, a bad tag, an empty
-- label or motion, a block with no motion, two motions or no input, an S line with no object,
-- a bad state (a file with no block at all is found after the last batch: text_finish.sql).
create or replace temp table text_problems as
select source_id from text_blocks
where irregular or (first_node is not null and (motions <> 1 or objs[m] = 0))
union
select source_id from text_nodes
where not well_tagged
   or (kind = 'O' and name = '')
   or (kind = 'M' and regexp_replace(name, '\s*\*$', '') = '')
   or reading in ('no owner', 'unterminated', 'empty');

-- One row per block (unit occurrence) of the files read here: its ordinal in the file, first
-- line, motion, and the lab form's motion id and times.
create or replace temp table text_units as
with b as (
    select source_id, chunk, piece, line0 + first_node - 1 as line, string_split(lines[m], chr(9)) as f
    from text_blocks
    where first_node is not null and source_id not in (select source_id from text_problems)
)
select source_id,
       (coalesce((select blocks from text_offsets o where o.source_id = b.source_id), 0)
        + row_number() over (partition by source_id order by chunk, piece) - 1)::integer as block,
       chunk, piece, line::integer as line,
       rtrim(regexp_replace(lower(trim(f[2])), '\*$', '')) as motion,
       nullif(substr(trim(f[1]), 2), '') as motion_tag,
       nullif(array_to_string(list_filter(list_transform(f[3:], lambda x: trim(x)), lambda x: x <> ''), chr(9)), '') as motion_times,
       ends_with(lower(trim(f[2])), '*') as starred
from b;

-- One row per O line of the files read here: the objects of each occurrence, in written order.
-- An object's lines are its O line and the S lines after it (they share chunk, piece and obj).
create or replace temp table text_objects as
with read as (
    select chunk, piece, obj,
           any_value(idx) filter (kind = 'O') as idx, any_value(m) as m, any_value(obj_m) as obj_m,
           any_value(name) filter (kind = 'O') as label, any_value(flag) filter (kind = 'O') as flag,
           list_transform(list_sort(list({'line': line, 'state': state}) filter (reading = 'state')), lambda x: x.state) as states,
           arg_max(ingredients, line) filter (reading = 'ingredients') as ingredients,
           arg_max(container, line) filter (reading = 'container' and container <> '') as container
    from text_nodes
    where kind in ('O', 'S') and obj > 0 and source_id not in (select source_id from text_problems)
    group by chunk, piece, obj
)
select u.source_id, u.block, case when r.idx < r.m then 'input' else 'output' end as side,
       (case when r.idx < r.m then r.obj - 1 else r.obj - r.obj_m - 1 end)::integer as position,
       r.label,
       coalesce(list_filter(r.states, lambda x, i: list_position(r.states, x) = i), []) as states,
       coalesce(r.ingredients, []) as ingredients, r.container, r.flag
from read r
join text_units u using (chunk, piece);

-- The '# Source:' lines of each file, with where they stand (text_finish.sql puts them in order).
create or replace temp table text_urls as
with comments as (
    select source_id, chunk, piece, unnest(range(len(lines)))::integer as idx, unnest(lines) as text
    from text_blocks where contains(kinds, '#')
)
select source_id, chunk, piece, idx, trim(comment[8:], ' ' || chr(9)) as url
from (select *, trim(text[2:], ' ' || chr(9)) as comment from comments where starts_with(text, '#'))
where starts_with(lower(comment), 'source:');

-- What the loader notes about a unit it keeps (loader/read.py, unit_notes): a unit with no
-- outputs, an output that is a bare tool the unit did not take in. Labels are quoted as Python's
-- repr quotes printable ASCII, so the messages are the Python parser's.
create or replace temp table text_notes as
with outputs as (
    select source_id, block, count(*) filter (side = 'output') as n_outputs from text_objects group by all
),
no_outputs as (
    select u.source_id, u.block, -1 as position, u.line,
           'unit (' || u.motion || ') has no output objects: it makes nothing' as message
    from text_units u left join outputs o using (source_id, block)
    where coalesce(o.n_outputs, 0) = 0
),
bare_outputs as (
    select o.source_id, o.block, o.position, u.line,
           'output ' || case when contains(o.label, '''') and not contains(o.label, '"')
                             then '"' || replace(o.label, '\', '\\') || '"'
                             else '''' || replace(replace(o.label, '\', '\\'), '''', '\''') || '''' end
           || ' is a bare tool (no state, ingredient or container) the unit did not take in: bare tools '
           || 'are never made, so the kitchen must have it' as message
    from text_objects o join text_units u using (source_id, block)
    where o.side = 'output' and len(o.states) = 0 and len(o.ingredients) = 0 and o.container is null
      and not exists (
          select 1 from text_objects i
          where i.source_id = o.source_id and i.block = o.block and i.side = 'input' and i.label = o.label
            and len(i.states) = 0 and len(i.ingredients) = 0 and i.container is null
      )
)
select source_id,
       (coalesce((select notes from text_offsets o where o.source_id = n.source_id), 0)
        + row_number() over (partition by source_id order by block, position) - 1)::integer as seq,
       line, 'note' as kind, message
from (select * from no_outputs union all select * from bare_outputs) n;
