"""Ad hoc SQL and query scripts over a knowledge base: what ``foonkb sql`` and ``foonkb report`` run.

A script is one or more statements (``queries/**/*.sql``, or text given on the command line) run
in order on one connection, so a script may create temporary views that the next one reads; the
result is the last statement's. Named parameters (``$goal``) are bound, never pasted into the
text: each statement gets exactly the parameters it names.
"""

from __future__ import annotations

import csv
import datetime
import decimal
import io
import json
import math
import os
import re
import uuid
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import duckdb

from foonkb.render.tables import markdown_table
from foonkb.runtime.database import (
    one_line,
    record_table_problems,
    transpose,
    unnest_select,
)
from foonkb.runtime.errors import CommittedDespiteInterrupt, FoonkbError


@dataclass(frozen=True)
class QueryResult:
    columns: list[str]
    rows: list[tuple[Any, ...]]


def rows_relation(con: duckdb.DuckDBPyConnection, columns: Sequence[str], rows: Sequence[Sequence[Any]]) -> duckdb.DuckDBPyRelation:
    """Rows held in Python as a DuckDB relation on ``con``, each column typed as DuckDB reads its
    values (what a writer reads without Arrow)."""
    return con.sql(f"select {unnest_select([(name, None) for name in columns])}", params=transpose(rows, len(columns)))


def parse_param(text: str) -> tuple[str, Any]:
    """``name=value``: the value as JSON when it parses (42, true, null, [1, 2], "42"), else a string."""
    name, sep, value = text.partition("=")
    name = name.strip().lstrip("$")
    if not sep or not name.isidentifier():
        raise FoonkbError(f"--param {text[:80]!r}: expected name=value")
    from foonkb.foon.json_form import LongIntegerError, decode_json

    try:
        return name, decode_json(value)
    except LongIntegerError as error:
        raise FoonkbError(f"--param {name}: {error.msg}") from None
    except json.JSONDecodeError:
        return name, value
    except RecursionError:
        raise FoonkbError(f"--param {name}: the value is nested too deeply") from None


def sandbox(con: duckdb.DuckDBPyConnection, allowed: str | None = None, lock: bool = True) -> None:
    """Lock a read-only connection down (``queries/catalog/sandbox.sql``): no file, network or
    extension access, and no setting can be changed back; DuckDB's own temp directory, which
    queries could still reach, is first moved to a private folder (``sandbox_temp.sql``).
    ``allowed``: a private folder of foonkb's own that its queries may still read and write
    (``sandbox_allow.sql``: the Soufflé engine's fact files under ``datalog --print``). ``lock``:
    lock the configuration too (``sandbox_lock.sql``), before a user's own SQL; DuckDB turns
    external access back on for nobody either way."""
    from foonkb.runtime.resources import query_text

    external_access, locked = con.execute(query_text("catalog/sandbox_state.sql")).fetchall()[0]
    if locked:
        if external_access:  # somebody locked it open: refuse rather than run unconfined
            raise FoonkbError("the database's configuration is locked with external access on; cannot sandbox the query")
        return  # already locked down (an earlier query in this process)
    from foonkb.runtime.database import private_temp_folder

    con.execute(query_text("catalog/sandbox_temp.sql"), {"dir": private_temp_folder("foonkb-sql-")})
    if allowed is not None:
        con.execute(query_text("catalog/sandbox_allow.sql"), {"dir": os.path.join(allowed, "")})
    for statement in con.extract_statements(query_text("catalog/sandbox.sql")):
        con.execute(statement)
    if lock:
        con.execute(query_text("catalog/sandbox_lock.sql"))


def run_in_transaction(
    con: duckdb.DuckDBPyConnection, scripts: Sequence[tuple[str, str]], params: Mapping[str, Any]
) -> QueryResult:
    """:func:`run_script` as one transaction: a script that fails half way leaves nothing of itself."""
    from foonkb.runtime.database import transaction

    for name, text in scripts:  # before anything runs: the script is one transaction already
        try:
            statements = con.extract_statements(text)
        except duckdb.Error as error:
            raise FoonkbError(f"{name}: {one_line(error)}") from None
        if any(statement.type == duckdb.StatementType.TRANSACTION for statement in statements):
            raise FoonkbError(
                f"{name}: BEGIN, COMMIT, ROLLBACK and ABORT are refused with --write: the whole script "
                "runs as one transaction, kept only when every statement succeeds"
            )
    from foonkb.runtime.resources import query_text

    ((home,),) = con.execute(query_text("catalog/current_database.sql")).fetchall()
    new_files = [path for path in _files_named(con, scripts) if not os.path.lexists(path)]
    impostors = record_table_problems(con)  # a user's table of a record table's name, before the script
    try:
        with transaction(con, "commit"):
            result = run_script(con, scripts, params)
            _back_home(con, home)
            _mark_stale_derivation(con, impostors)
    except CommittedDespiteInterrupt:
        raise  # committed: what it wrote stays
    except BaseException:
        _remove_new_files(new_files)
        raise
    return result


def _back_home(con: duckdb.DuckDBPyConnection, home: str) -> None:
    """Make the knowledge base ``home`` current again after a script whose USE (or SET search_path)
    moved elsewhere, so the staleness check reads its tables, whatever database the script left current."""
    quoted = home.replace('"', '""')
    try:
        con.execute(f'use "{quoted}"')  # an identifier: USE takes no parameter
    except duckdb.Error:
        raise FoonkbError(f"the script detached the knowledge base ({home}); nothing was committed") from None


# A file or folder a statement writes: ATTACH 'x.duckdb' (and its WAL), COPY ... TO 'x.csv' and
# EXPORT DATABASE 'folder' name it as the first string literal after one of these words.
_WRITES = (duckdb.StatementType.ATTACH, duckdb.StatementType.COPY, duckdb.StatementType.EXPORT)
_NAMED_FILE = re.compile(r"\b(?:to|attach|database|exists)\s+'((?:[^']|'')*)'", re.IGNORECASE)


def _files_named(con: duckdb.DuckDBPyConnection, scripts: Sequence[tuple[str, str]]) -> list[str]:
    """The local paths the scripts' ATTACH, COPY ... TO and EXPORT DATABASE statements may create."""
    paths: list[str] = []
    for _, text in scripts:
        for statement in con.extract_statements(text):
            if statement.type not in _WRITES:
                continue
            for literal in _NAMED_FILE.findall(statement.query):
                path = literal.replace("''", "'")
                if path and "://" not in path and path != ":memory:" and not path.startswith(":memory:"):
                    path = os.path.abspath(os.path.expanduser(path))
                    paths.append(path)
                    if statement.type == duckdb.StatementType.ATTACH:
                        paths.append(path + ".wal")
    return list(dict.fromkeys(paths))


def _remove_new_files(paths: Iterable[str]) -> None:
    """Remove what a failed script created (paths that were not there before it ran)."""
    import shutil

    for path in paths:
        if os.path.isdir(path) and not os.path.islink(path):
            shutil.rmtree(path, ignore_errors=True)
        elif os.path.lexists(path):
            try:
                os.unlink(path)
            except OSError:
                pass


def _mark_stale_derivation(con: duckdb.DuckDBPyConnection, impostors: Mapping[str, str]) -> None:
    """When the script changed the base tables derive read, mark what it stored as stale, in the
    same transaction, so planning asks for derive again instead of answering from old tables.
    A table of the name of foonkb's ``derivation`` or ``datalog_outputs`` that the script made
    (``impostors``: those there before) is refused: the script is rolled back."""
    from foonkb.runtime.database import table_names
    from foonkb.runtime.freshness import mark_derivation_stale

    problems = record_table_problems(con)
    for name, problem in problems.items():
        if impostors.get(name) != problem:
            raise FoonkbError(f"sql --write: {problem}; nothing of the script is kept")
    if "derivation" not in table_names(con) or "derivation" in problems:
        return
    mark_derivation_stale(con)


def run_script(
    con: duckdb.DuckDBPyConnection, scripts: Sequence[tuple[str, str]], params: Mapping[str, Any]
) -> QueryResult:
    """Run each ``(name, sql)`` script in order; the result of the last statement that returns rows."""
    used: set[str] = set()
    result: QueryResult | None = None
    for name, text in scripts:
        try:
            statements = con.extract_statements(text)
        except duckdb.Error as error:
            raise FoonkbError(f"{_where(name, error)}: {one_line(error)}") from None
        for statement in statements:
            wanted = set(statement.named_parameters)
            if any(name.isdigit() for name in wanted):
                raise FoonkbError(
                    f"{name}: positional parameters (? or $1) cannot be given on the command line; "
                    "name them ($goal) and give --param goal=VALUE"
                )
            missing = wanted - set(params)
            if missing:
                raise FoonkbError(f"{name}: give --param for {', '.join(sorted('$' + m for m in missing))}")
            used |= wanted
            try:
                cursor = con.execute(statement, {k: params[k] for k in wanted} if wanted else None)
                if cursor.description is not None:
                    columns = [d[0] for d in cursor.description]
                    result = QueryResult(columns, cursor.fetchall())
            except duckdb.PermissionException as error:  # the sandbox (sql without --write)
                raise FoonkbError(
                    f"{name}: {one_line(error)}; without --write, sql reads and writes no file (read_parquet, "
                    "COPY ... TO, ATTACH): give --write to allow it"
                ) from None
            except duckdb.Error as error:
                raise FoonkbError(f"{name}: {one_line(error)}") from None
    unused = set(params) - used
    if unused:
        raise FoonkbError(f"no statement uses --param {', '.join(sorted(unused))}")
    return result or QueryResult([], [])


def _where(name: str, error: duckdb.Error) -> str:
    """``NAME:LINE`` when DuckDB's parser says which line of the script it stopped at."""
    found = re.search(r"^LINE (\d+):", str(error), flags=re.MULTILINE)
    return f"{name}:{found.group(1)}" if found else name


def _plain(value: Any) -> Any:
    """A value JSON can hold: UUIDs as text, NaN and infinities as null (JSON has neither)."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, uuid.UUID):
        return str(value)
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, decimal.Decimal):
        return float(value)
    if isinstance(value, (datetime.date, datetime.datetime, datetime.time, datetime.timedelta)):
        return str(value)
    if isinstance(value, (bytes, bytearray)):
        return value.hex()
    return value


def display_rows(rows: Sequence[tuple[Any, ...]]) -> list[list[Any]]:
    """Rows for a table people read: lists shown as comma-separated text."""
    return [[", ".join(map(str, v)) if isinstance(v, list) else v for v in row] for row in rows]


def format_result(result: QueryResult, output_format: str) -> str:
    """``table`` (aligned, for people), ``csv`` or ``json`` (a list of objects, for pipes)."""
    if output_format == "json":
        records = [dict(zip(result.columns, map(_plain, row))) for row in result.rows]
        return json.dumps(records, indent=2, ensure_ascii=False, allow_nan=False, default=str) + "\n"
    if output_format == "csv":
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(result.columns)
        for row in result.rows:
            writer.writerow([json.dumps(_plain(v), ensure_ascii=False) if isinstance(v, (list, dict)) else v for v in row])
        return buffer.getvalue()
    if not result.columns:
        return "(no result)\n"
    return markdown_table(result.columns, display_rows(result.rows)) + f"({len(result.rows)} row{'s' if len(result.rows) != 1 else ''})\n"
