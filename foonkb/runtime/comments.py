"""The schema inside the file: ``COMMENT ON`` every table and column foonkb writes.

The texts are the comments already written where each table is defined, so there is one source:

* base tables: ``loader/schema.sql`` — the ``--`` lines above each ``create table`` describe the
  table (with the ``-- key: ...`` lines inside it), a ``--`` after a column describes the column;
  the view ``object_text``: ``queries/load/object_text.sql``, its columns in ``-- column NAME: ...``
  lines;
* derived tables: ``rules/reachability.dl`` — the ``//`` lines above each ``.decl``, its columns in
  ``// column NAME: ...`` lines (how the rules compute a relation is told below its ``.decl``);
* catalog tables (``derivation``, ``datalog_outputs``) and the planner's choice tables
  (``choice``, ``required_input``): the ``--`` lines above the ``create table`` in the ``.sql``
  file that creates them, and the ``--`` after each column, as in ``schema.sql``.

Each comment says what one row of the table is; how a script is run stays in the script.

DBeaver, ``describe``, ``duckdb_tables()`` and ``duckdb_columns()`` show them; ``docs/schema.md``
is generated from them (``python -m foonkb.render.schema_doc``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator, Mapping

import duckdb


def _string(text: str) -> str:
    return "'" + text.replace("'", "''") + "'"


def _joined(lines: Iterable[str]) -> str:
    return " ".join(line.strip() for line in lines if line.strip()).strip()


# A comment line naming a column of the relation defined below it: ``column NAME: what it holds``
# (the rules' ``//`` blocks, a view's ``--`` block); the other lines describe the relation.
_COLUMN_LINE = re.compile(r"column (\w+): (.*)$")


def _split(block: Iterable[str]) -> tuple[str, list[tuple[str, str]]]:
    """A comment block as the relation's comment and its ``column NAME: ...`` lines."""
    lines, columns = [], []
    for line in block:
        named = _COLUMN_LINE.match(line.strip())
        if named:
            columns.append((named.group(1), named.group(2).strip()))
        else:
            lines.append(line)
    return _joined(lines), columns


def _column(relation: str, column: str, text: str) -> str:
    return f'comment on column "{relation}"."{column}" is {_string(text)}'


def schema_comments(schema: str, suffix: str = "") -> list[str]:
    """``COMMENT ON`` statements for the tables, views and columns a ``.sql`` text creates
    (``schema.sql``, a script's ``create [or replace] table NAME (`` with a column a line): the
    ``--`` lines just above each describe it (``suffix`` added), a ``--`` after a column or a
    ``-- column NAME: ...`` line above a view describes that column."""
    statements: list[str] = []
    block: list[str] = []
    table: str | None = None
    inside: list[str] = []
    for line in schema.splitlines():
        stripped = line.strip()
        view = re.match(r"create or replace (view|temp table) (\w+) as$", stripped)
        if view and table is None:
            text, columns = _split(block)
            kind = "table" if view.group(1) == "temp table" else "view"
            if text:
                statements.append(f"comment on {kind} {view.group(2)} is {_string(text + suffix)}")
            statements.extend(_column(view.group(2), c, note) for c, note in columns)
            block = []
            continue
        opened = re.match(r"create (?:or replace )?(?:temp )?table (?:if not exists )?(\w+) \($", stripped)
        if opened:
            table, inside = opened.group(1), []
            continue
        if table is None:
            block = block + [stripped[2:]] if stripped.startswith("--") else []
            continue
        if stripped.startswith(")"):
            text = _joined(block + inside)
            if text:
                statements.append(f"comment on table {table} is {_string(text + suffix)}")
            table, block = None, []
            continue
        if stripped.startswith("--"):
            inside.append(stripped[2:])
            continue
        column = re.match(r"(\"?\w+\"?)\s+([^-]*?)(?:--\s*(.*))?$", stripped)
        if column and column.group(1) != "primary":
            note = (column.group(3) or "").strip() or ("key" if "primary key" in column.group(2) else "")
            if note:
                statements.append(_column(table, column.group(1).strip('"'), note))
    return statements


def rules_comments(rules_text: str, tables: Iterable[str], suffix: str = " (foonkb derive)",
                   stored_as: Mapping[str, str] | None = None) -> list[str]:
    """``COMMENT ON`` each of ``tables`` that ``rules_text`` declares after ``//`` lines, and on
    its columns, from the block's ``column NAME: ...`` lines; ``stored_as``: relation -> the table
    it is stored as, when that is not its name (``check_used_unmade``)."""
    wanted = set(tables)
    renamed = dict(stored_as or {})
    statements = []
    for relation, block in _declarations(rules_text):
        if relation in wanted:
            table = renamed.get(relation, relation)
            text, columns = _split(block)
            if text:
                statements.append(f'comment on table "{table}" is {_string(text + suffix)}')
            statements.extend(_column(table, c, note) for c, note in columns)
    return statements


def _declarations(rules_text: str) -> Iterator[tuple[str, list[str]]]:
    """Each relation ``rules_text`` declares (``.decl NAME(``), with the ``//`` lines just above it
    (their text after ``//``)."""
    block: list[str] = []
    for line in rules_text.splitlines():
        stripped = line.strip()
        if stripped.startswith("//"):
            block.append(stripped[2:])
            continue
        declared = re.match(r"\.decl\s+(\w+)\s*\(", stripped)
        if declared:
            yield declared.group(1), block
        block = []


def declared_columns(
    relation: str, attributes: Iterable[tuple[str, str]], rules_text: str | None, where: str
) -> list[str]:
    """``COMMENT ON`` each column of a table your program stored: the program's ``// column NAME:
    ...`` line above the relation's ``.decl``, else the attribute as declared (its place and type)."""
    named: dict[str, str] = {}
    if rules_text is not None:
        for declared, block in _declarations(rules_text):
            if declared == relation:
                named = dict(_split(block)[1])
    return [
        _column(relation, name, named.get(name) or f"attribute {n} of {relation} ({kind}), as {where} declares it")
        for n, (name, kind) in enumerate(attributes, start=1)
    ]


def header_comment(sql_text: str) -> str:
    """The ``--`` lines a ``.sql`` file opens with, as one paragraph (usage lines left out)."""
    lines = []
    for line in sql_text.splitlines():
        if not line.startswith("--"):
            break
        text = line[2:].strip()
        if text.startswith(("duckdb ", "foonkb ")):
            continue
        lines.append(text)
    return _joined(lines)


def comment_table(con: duckdb.DuckDBPyConnection, table: str, text: str) -> None:
    con.execute(f'comment on table "{table}" is {_string(text)}')


def apply(con: duckdb.DuckDBPyConnection, statements: Iterable[str]) -> None:
    for statement in statements:
        con.execute(statement)
