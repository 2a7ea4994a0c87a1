"""The schema inside the file: ``COMMENT ON`` every table and column foonkb writes.

The texts are the comments already written where each table is defined, so there is one source:

* base tables: ``loader/schema.sql`` — the ``--`` lines above each ``create table`` describe the
  table (with the ``-- key: ...`` lines inside it), a ``--`` after a column describes the column;
* derived tables: ``rules/reachability.dl`` — the ``//`` lines above each ``.decl``;
* catalog tables (``derivation``, ``datalog_outputs``) and the planner's choice tables: the header
  comment of the ``.sql`` file that creates them.

DBeaver, ``describe``, ``duckdb_tables()`` and ``duckdb_columns()`` show them; ``docs/schema.md``
is generated from them (``python -m foonkb.schema_doc``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable

import duckdb


def _string(text: str) -> str:
    return "'" + text.replace("'", "''") + "'"


def _joined(lines: Iterable[str]) -> str:
    return " ".join(line.strip() for line in lines if line.strip()).strip()


def schema_comments(schema: str) -> list[str]:
    """``COMMENT ON`` statements for the tables and columns of ``schema.sql``'s text."""
    statements: list[str] = []
    block: list[str] = []
    table: str | None = None
    inside: list[str] = []
    for line in schema.splitlines():
        stripped = line.strip()
        view = re.match(r"create or replace view (\w+) as$", stripped)
        if view and table is None:
            if _joined(block):
                statements.append(f"comment on view {view.group(1)} is {_string(_joined(block))}")
            block = []
            continue
        opened = re.match(r"create table (\w+) \($", stripped)
        if opened:
            table, inside = opened.group(1), []
            continue
        if table is None:
            block = block + [stripped[2:]] if stripped.startswith("--") else []
            continue
        if stripped.startswith(")"):
            text = _joined(block + inside)
            if text:
                statements.append(f"comment on table {table} is {_string(text)}")
            table, block = None, []
            continue
        if stripped.startswith("--"):
            inside.append(stripped[2:])
            continue
        column = re.match(r"(\w+)\s+([^-]*?)(?:--\s*(.*))?$", stripped)
        if column and column.group(1) != "primary":
            note = (column.group(3) or "").strip() or ("key" if "primary key" in column.group(2) else "")
            if note:
                statements.append(f"comment on column {table}.{column.group(1)} is {_string(note)}")
    return statements


def rules_comments(rules_text: str, tables: Iterable[str]) -> list[str]:
    """``COMMENT ON TABLE`` for each of ``tables`` that ``rules_text`` declares after ``//`` lines."""
    wanted = set(tables)
    statements = []
    block: list[str] = []
    for line in rules_text.splitlines():
        stripped = line.strip()
        if stripped.startswith("//"):
            block.append(stripped[2:])
            continue
        declared = re.match(r"\.decl\s+(\w+)\s*\(", stripped)
        if declared and declared.group(1) in wanted and _joined(block):
            statements.append(f'comment on table "{declared.group(1)}" is {_string(_joined(block) + " (foonkb derive)")}')
        block = []
    return statements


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
