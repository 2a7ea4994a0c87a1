-- FOON text parsed by DuckDB: the fast path of `foonkb load` (loader/text_sql.py).
--
-- Run once per batch of chunks (loader/text_sql.py). Input: text_chunks(source_id, chunk,
-- first_line, content), files cut at separator lines into chunks numbered in file order (a chunk
-- holds whole lines, without the line end after its last), and text_offsets(source_id, blocks, notes),
-- what earlier batches staged of each file, where its numbering goes on.
-- The text is cut, not read line by line: chunks into blocks at separator lines, a block into its
-- inputs and outputs at its motion line, each side into objects at its O lines, and an object's
-- S lines are read as a list, in the object's row. No table has a row per line: grouping millions
-- of lines back into objects cost more than all the rest. The loader sends only files whose bytes
-- are printable ASCII, TAB and line ends (LF or CRLF); any other file is read by the Python parser
-- (foonkb/foon/text_form.py), which this script reads exactly as: same lines, blocks, objects, states,
-- ingredients, containers, flags, motions and times.
-- Output, temp tables:
--   text_pieces    one row per block (what lies between separator lines): its text, its node
--                  lines (comments and empty lines left out), its number of lines;
--   text_blocks    the same, with the line its first node is on and its ordinal in the file;
--   text_units     one row per block with node lines (unit occurrence): its ordinal in the file,
--                  first line, motion, the lab form's motion id and times, its two sides' text;
--   text_objects   one row per O line (the objects of each occurrence), read, with its identity
--                  hashes (object_identity and object_check, queries/load/staging.sql);
--   text_problems  files where some line or block is not a well-formed unit: the Python parser
--                  reads them again and reports the first error as FILE:LINE (or skips the block);
--                  their staged rows are removed after the last batch (text_finish.sql);
--   text_notes     what the loader notes about units it keeps;
--   text_urls      the '# Source:' lines of each file.
-- text_stage.sql moves them to the staging tables; text_drop.sql drops them.

-- The blocks: what lies between two lines starting with '//' (a CR before the LF is not part of
-- a line; the loader sends no file with a CR elsewhere). Splitting LF || chunk at the separator
-- lines gives pieces that each begin with the LF ending the separator line (in the chunk's first
-- piece, the line before the chunk), so every line of a piece begins with LF; line0 is the
-- number of that first line (text_blocks). nodes is the piece without its comment ('#') and
-- empty lines: what is left must be node lines, each beginning with O, S or M, or the Python
-- parser reads the file (it reads more layouts, a tag after white space, than this script needs
-- to). Cut at its LF M, a well-formed block gives two halves: the inputs and (after the motion
-- line) the outputs.
create or replace temp table text_pieces as
with split as (
    select source_id, chunk, first_line,
           string_split_regex(chr(10) || replace(content, chr(13) || chr(10), chr(10)), '\n//[^\n]*') as pieces
    from text_chunks
),
pieces as (
    select source_id, chunk, first_line, unnest(range(len(pieces))) as piece, unnest(pieces) as text from split
),
tidied as (
    select *, contains(text, chr(10) || '#') or contains(text, chr(10) || chr(10)) or ends_with(text, chr(10)) as untidy
    from pieces
)
select source_id, chunk, first_line, piece, text, untidy,
       length(text) - length(replace(text, chr(10), '')) + 1 as n_lines,
       case when untidy
            then rtrim(regexp_replace(regexp_replace(text, '\n#[^\n]*', '', 'g'), '\n\n+', chr(10), 'g'), chr(10))
            else text end as nodes
from tidied;

-- Where each piece stands: the number of its first line (line0), and for a block with node lines
-- its ordinal among them in the file, from 0 (windows over narrow rows, joined back: a window
-- over the pieces would sort their text too; whether a piece has node lines is taken before the
-- windows, else its nodes go through them: 0.45 s against 0.63 s at 100x). Its text is kept only
-- where it has comments.
create or replace temp table text_blocks as
with narrow as (
    select source_id, chunk, piece, first_line, n_lines, nodes <> '' as has_nodes from text_pieces
),
placed as (
    select source_id, chunk, piece, has_nodes,
           first_line - 1 + coalesce(sum(n_lines) over (
               partition by chunk order by piece rows between unbounded preceding and 1 preceding), 0) as line0,
           sum(has_nodes::integer) over (
               partition by source_id order by chunk, piece rows between unbounded preceding and current row) as ordinal
    from narrow
)
select p.source_id, p.chunk, p.piece, case when p.untidy then p.text end as text, p.untidy, p.nodes,
       case when b.has_nodes then (coalesce(o.blocks, 0) + b.ordinal - 1)::integer end as block,
       -- The first node line: after the separator line, and the comment and empty lines before it.
       (b.line0 + case when p.untidy then length(regexp_extract(p.text, '^(\n(#[^\n]*)?)*'))
                                          - length(replace(regexp_extract(p.text, '^(\n(#[^\n]*)?)*'), chr(10), ''))
                       else 1 end)::integer as line
from text_pieces p join placed b using (chunk, piece) left join text_offsets o on o.source_id = p.source_id;

-- One row per block with node lines, numbered in its file: its motion line read (f, its fields),
-- its inputs' and outputs' text, lower-cased (each object's lines begin with LF o), and whether
-- it is ill-formed: a line that is no node line, no motion or two, no O line before the motion or
-- an S line before the first O line of a side, a bad M tag, an empty motion.
-- clean: every O and S line of the block is surely well-formed (an O line: nothing but numbers
-- after its label; an S line: its tag, a relation that is not blank, no brace or bracket but
-- around a whole argument, no field after the argument), so that no object of it needs the
-- line checks below; a block that does not match is checked line by line (a check by regular
-- expression over the block's text costs a tenth of those checks).
create or replace temp table text_units as
with b as (
    select source_id, block, chunk, piece, line, clean, not clean and regexp_matches(nodes, '\n[^OSM]') as irregular,
           string_split(nodes, chr(10) || 'M') as halves
    from (select *, regexp_full_match(nodes, '(\nO[0-9]*\t[^\t\n]*(\t *[0-9]* *){0,2}[\t ]*|\nM[0-9]*\t[^\n]*|\nS[0-9]*\t[^{}\[\]\t\n]*[^ {}\[\]\t\n][^{}\[\]\t\n]*(\t *(\{[^{}\[\]\t\n]*\}|\[[^{}\[\]\t\n]*\]|[^{}\[\]\t\n]*) *)?[\t ]*)*') as clean from text_blocks where nodes <> '')
),
m as (
    select *, split_part(halves[2], chr(10), 1) as motion_line from b
),
f as (
    select *, halves[1] as inputs, coalesce(halves[2][length(motion_line) + 1:], '') as outputs,
           string_split('M' || motion_line, chr(9)) as f
    from m
),
-- (written: the motion as written, trimmed and lower-cased, a star after it included; motion:
-- without the star, and empty when nothing but a star was written, an ill-formed block, as is
-- one whose motion still ends with a star: mix**)
named as (
    select *, lower(trim(f[2])) as written from f
),
moved as (
    select *, rtrim(regexp_replace(written, '\*$', '')) as motion from named
)
select source_id, block, chunk, piece, line, clean, lower(inputs) as inputs, lower(outputs) as outputs, motion,
       nullif(substr(trim(f[1]), 2), '') as motion_tag,
       nullif(array_to_string(list_filter(list_transform(f[3:], lambda x: trim(x)), lambda x: x <> ''), chr(9)), '') as motion_times,
       ends_with(written, '*') as starred,
       irregular or len(halves) <> 2 or not starts_with(inputs, chr(10) || 'O')
           or (outputs <> '' and not starts_with(outputs, chr(10) || 'O'))
           or not (regexp_full_match(f[1], 'M[0-9]*') and len(f) > 1)
           or motion = '' or ends_with(motion, '*') as ill_formed
from moved;

-- More opening than closing braces, or brackets, in a text: the Python parser's "unterminated".
create or replace temp macro unbalanced(text) as
    length(text) - length(replace(text, '{', '')) > length(text) - length(replace(text, '}', ''))
    or length(text) - length(replace(text, '[', '')) > length(text) - length(replace(text, ']', ''));

-- Whether an S line, as its fields s and its trimmed argument (third field), is one the Python
-- parser rejects: a bad tag, no text after it, a field after the argument that is not blank, a
-- brace or bracket left open, an empty state.
create or replace temp macro bad_state_line(s, argument) as
    not (regexp_full_match(s[1], 's[0-9]*') and len(s) > 1)
    or coalesce(list_bool_or(list_transform(s[4:], lambda x: trim(x) <> '')), false)
    or (starts_with(argument, '{') and not ends_with(argument, '}'))
    or (starts_with(argument, '[') and not ends_with(argument, ']'))
    or (trim(s[2]) = '' and argument = '')
    or ((contains(s[2], '{') or contains(s[2], '[') or contains(argument, '{') or contains(argument, '['))
        and (unbalanced(s[2]) or (not starts_with(argument, '{') and not starts_with(argument, '[') and unbalanced(argument))));

-- What an S line gives its object, from its relation (second field) and trimmed argument (third),
-- lower-cased already: chr(1) and the braced argument (the ingredients), chr(2) and the name in
-- the brackets (the container; `[]` is none), or else a state.
create or replace temp macro reading(relation, argument) as
    case when starts_with(argument, '{') then chr(1) || argument
         when starts_with(argument, '[') then chr(2) || trim(argument[2:-2])
         when argument = '' then trim(relation)
         else trim(relation || ' ' || argument) end;

-- One row per O line: the objects of each occurrence, in written order, each read from its lines
-- (its O line, then its S lines as fields): the last braced argument gives the ingredients, the
-- last bracketed one the container, any other S line a state (each once, where first written).
-- An object whose lines are ill-formed (a bad tag, an empty label, a word after the label, a bad
-- S line) is marked.
-- Each distinct text is read once (a FOON writes the same object over and over: at 100x, 1.16
-- million objects have 319,000 texts) and joined back to where it is written. What is read
-- depends on the text alone: clean only spares the checks of S lines a clean block vouches for,
-- so a text is checked unless some block it is written in is clean. Its identity hashes are
-- taken here too, once per text. (Both CTEs are materialized: written is read twice, and without
-- it DuckDB moves the hashes above the join, to be taken once per written object.)
create or replace temp table text_objects as
with written as materialized (
    select source_id, block, clean, 'input' as side, unnest(range(len(objects)))::integer as position, unnest(objects) as text
    from (select source_id, block, clean, string_split(inputs, chr(10) || 'o')[2:] as objects from text_units)
    union all
    select source_id, block, clean, 'output', unnest(range(len(objects)))::integer, unnest(objects)
    from (select source_id, block, clean, string_split(outputs, chr(10) || 'o')[2:] as objects from text_units)
),
texts as (
    select text, bool_or(clean) as clean from written group by text
),
lines as (
    select text, clean, string_split(text, chr(10)) as lines from texts
),
fields as (
    select text, clean, string_split(lines[1], chr(9)) as head,
           list_transform(lines[2:], lambda x: string_split(x, chr(9))) as s
    from lines
),
read as (
    select *, list_transform(s, lambda f: reading(f[2], trim(coalesce(f[3], '')))) as readings from fields
),
kept as (
    select text, trim(head[2]) as label,
           case trim(head[3]) when '0' then 0 when '1' then 1 end as flag,
           list_filter(readings, lambda v: v >= ' ') as states,
           list_filter(readings, lambda v: starts_with(v, chr(1)))[-1] as braced,
           list_filter(readings, lambda v: starts_with(v, chr(2)) and v <> chr(2))[-1][2:] as container,
           len(head) < 2 or trim(head[2]) = '' or case when clean then false else
               not regexp_full_match(head[1], '[0-9]*')
               -- after the label, numbers only (blank fields are nothing), and no fourth field
               or not coalesce(list_bool_and(list_transform(head[3:4], lambda x: regexp_full_match(trim(x), '[0-9]*'))), true)
               or coalesce(list_bool_or(list_transform(head[5:], lambda x: trim(x) <> '')), false)
               or coalesce(list_bool_or(list_transform(s, lambda f: bad_state_line(f, trim(coalesce(f[3], ''))))), false)
           end as ill_formed
    from read
),
parsed as (
    select text, label,
           case when len(states) < 2 then states else list_filter(states, lambda x, i: list_position(states, x) = i) end as states,
           coalesce(list_filter(list_transform(string_split(braced[3:-2], ','), lambda x: trim(x)), lambda x: x <> ''), [])
               as ingredients,
           container, flag, ill_formed
    from kept
),
identified as materialized (
    select *, object_identity(label, states, ingredients, container) as identity,
           object_check(label, states, ingredients, container) as check_hash
    from parsed
)
select w.source_id, w.block, w.side, w.position, o.label, o.states, o.ingredients, o.container, o.flag, o.ill_formed,
       o.identity, o.check_hash
from written w join identified o using (text);

-- The files the Python parser must read: one with an ill-formed block or object (a file with
-- no block at all is found after the last batch: text_finish.sql).
create or replace temp table text_problems as
select distinct source_id from text_units where ill_formed
union
select distinct source_id from text_objects where ill_formed;

-- The '# Source:' lines of each file, with where they stand (text_finish.sql puts them in order).
create or replace temp table text_urls as
with comments as (
    select source_id, chunk, piece, unnest(range(len(lines)))::integer as idx, unnest(lines) as text
    from (select source_id, chunk, piece, regexp_extract_all(text, '\n#[^\n]*') as lines
          from text_blocks where untidy and contains(text, chr(10) || '#'))
)
select source_id, chunk, piece, idx, trim(comment[8:], ' ' || chr(9)) as url
from (select *, trim(text[3:], ' ' || chr(9)) as comment from comments)
where starts_with(lower(comment), 'source:');

-- What the loader notes about a unit it keeps (loader/read.py, unit_notes): a unit with no
-- outputs, an output that is a bare tool the unit did not take in. Labels are quoted as Python's
-- repr quotes printable ASCII, so the messages are the Python parser's.
create or replace temp table text_notes as
with bare as (
    select source_id, block, side, position, label from text_objects
    where bare_tool(states, ingredients, container)
),
no_outputs as (
    select source_id, block, -1 as position, line,
           'unit (' || motion || ') has no output objects: it makes nothing' as message
    from text_units where outputs = ''
),
bare_outputs as (
    select o.source_id, o.block, o.position, u.line,
           'output ' || case when contains(o.label, '''') and not contains(o.label, '"')
                             then '"' || replace(o.label, '\', '\\') || '"'
                             else '''' || replace(replace(o.label, '\', '\\'), '''', '\''') || '''' end
           || ' is a bare tool (no state, ingredient or container) the unit did not take in: bare tools '
           || 'are never made, so the kitchen must have it' as message
    from bare o join text_units u using (source_id, block)
    where o.side = 'output'
      and not exists (
          select 1 from bare i
          where i.source_id = o.source_id and i.block = o.block and i.side = 'input' and i.label = o.label
      )
)
select source_id,
       (coalesce((select notes from text_offsets o where o.source_id = n.source_id), 0)
        + row_number() over (partition by source_id order by block, position) - 1)::integer as seq,
       line, 'note' as kind, message
from (select * from no_outputs union all select * from bare_outputs) n;
