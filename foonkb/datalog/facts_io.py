"""Fact files in and out through DuckDB's own CSV reader and writer (no hand-written parser).

Soufflé's ``.facts`` and output ``.csv`` files are delimiter-separated (TAB by default), one
tuple a line, with no quoting and no escapes: a symbol is every character up to the next
delimiter. ``read_csv`` with ``quote=''``, ``escape=''`` and the relation's column types reads
exactly that; ``COPY ... (quote '', escape '')`` writes it. A symbol holding the delimiter or a
line break cannot be carried and is refused before anything is written. DuckDB's errors are
turned into ``FILE:LINE: what`` (:class:`~foonkb.datalog.errors.DatalogError`).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import duckdb

from .errors import DatalogError

SQL_TYPES = {"number": "bigint", "symbol": "varchar"}


def _string(value: str) -> str:
    return "'" + value.replace("'", "''") + "'"


def read_csv_sql(path: str | Path, types: Sequence[str], delimiter: str = "\t") -> str:
    """A ``read_csv(...)`` table expression for a fact file of a relation with ``types``.

    Columns are ``c0, c1, ...``; empty fields are empty symbols, never NULL. (A table function's
    file and column list cannot be bound parameters; the path is quoted as a SQL string.)
    """
    columns = ", ".join(f"'c{i}': '{SQL_TYPES[t]}'" for i, t in enumerate(types)) or "'c0': 'varchar'"
    symbols = [f"'c{i}'" for i, t in enumerate(types) if t == "symbol"]
    not_null = f", force_not_null = [{', '.join(symbols)}]" if symbols else ""
    return (
        f"read_csv({_string(str(path))}, delim = {_string(delimiter)}, header = false, quote = '', escape = '', "
        f"auto_detect = false, columns = {{{columns}}}{not_null})"
    )


def _csv_problem(error: duckdb.Error, path: Path) -> DatalogError:
    """DuckDB's CSV error as ``FILE:LINE: what``."""
    text = str(error)
    line_match = re.search(r"CSV Error on Line: (\d+)", text)
    line = int(line_match.group(1)) if line_match else None
    found = re.search(r"Expected Number of Columns: (\d+) Found: (\d+)", text)
    converted = re.search(r'Could not convert string "(.*?)" to', text)
    if found:
        what = f"expected {found.group(1)} column(s), found {found.group(2)}"
    elif converted:
        what = f"{converted.group(1)!r} is not a number"
    else:
        from foonkb.runtime.database import one_line

        what = one_line(error)
    return DatalogError(path, line, what)


def load_fact_file(
    con: duckdb.DuckDBPyConnection, target: str, path: str | Path, types: Sequence[str], delimiter: str = "\t"
) -> None:
    """Insert the distinct tuples of the fact file at ``path`` into the table ``target`` (columns
    ``c0, ...`` of ``types``), leaving out those it holds already."""
    file = Path(path)
    if not file.is_file():
        raise DatalogError(file, None, "cannot open fact file")
    if not types:  # a nullary relation: true when the file has a line (Soufflé writes "()")
        text = file.read_bytes()
        if text.strip():
            con.execute(f"insert into {target} select true where not exists (select 1 from {target})")
        return
    if file.stat().st_size == 0:
        return
    try:
        con.execute(f"insert into {target} select distinct * from {read_csv_sql(file, types, delimiter)} except select * from {target}")
    except duckdb.InterruptException:
        raise
    except duckdb.Error as error:
        raise _csv_problem(error, file) from None


def read_fact_rows(path: str | Path, types: Sequence[str], delimiter: str = "\t") -> list[tuple]:  # type: ignore[type-arg]
    """The tuples of a fact file, in file order (duplicates kept); errors name the file and line."""
    file = Path(path)
    if not file.is_file():
        raise DatalogError(file, None, "cannot open fact file")
    if file.stat().st_size == 0:
        return []
    con = duckdb.connect()
    try:
        return con.execute(f"select * from {read_csv_sql(file, types, delimiter)}").fetchall()
    except duckdb.Error as error:
        raise _csv_problem(error, file) from None
    finally:
        con.close()


def uncarried_symbol(con: duckdb.DuckDBPyConnection, select: str, types: Sequence[str], delimiter: str = "\t") -> str | None:
    """The first symbol of ``select`` (columns ``c0, ...``) that a fact file cannot carry: one
    holding the delimiter or a line break. None when every symbol fits."""
    symbols = [f"c{i}" for i, t in enumerate(types) if t == "symbol"]
    if not symbols:
        return None
    bad = " or ".join(
        f"contains({c}, {_string(delimiter)}) or contains({c}, chr(10)) or contains({c}, chr(13))" for c in symbols
    )
    values = ", ".join(symbols)
    rows = con.execute(f"select list_value({values}) from ({select}) where {bad} limit 1").fetchall()
    if not rows:
        return None
    return next(v for v in rows[0][0] if delimiter in v or "\n" in v or "\r" in v)


def write_fact_file(
    con: duckdb.DuckDBPyConnection, select: str, path: str | Path, types: Sequence[str], delimiter: str = "\t"
) -> int:
    """Write the rows of ``select`` (columns ``c0, ...``) as a fact file, sorted; returns how many.
    The caller checks :func:`uncarried_symbol` first."""
    file = Path(path)
    if not types:  # nullary: Soufflé writes "()" for true and nothing for false
        ((count,),) = con.execute(f"select count(*) from ({select})").fetchall()
        file.write_text("()\n" if count else "", encoding="utf-8")
        return 1 if count else 0
    try:
        ((count,),) = con.execute(  # COPY answers with the number of rows it wrote
            f"copy (select * from ({select}) order by all) to {_string(str(file))} "
            f"(format csv, delimiter {_string(delimiter)}, header false, quote '', escape '')"
        ).fetchall()
    except duckdb.IOException as error:  # a full disk, say: an OSError as Python's own writes give
        import os

        number = re.search(r'"errno":"(\d+)"', str(error))
        if number is None:
            raise
        raise OSError(int(number.group(1)), os.strerror(int(number.group(1))), str(file)) from None
    return int(count)


def read_outputs(
    con: duckdb.DuckDBPyConnection, program, column_types: dict[str, list[str]], out_dir: Path, prefix: str  # type: ignore[no-untyped-def]
) -> dict[str, str]:
    """Soufflé's ``.output`` files of ``program`` (an ast.Program) in ``out_dir``, each read into a
    new temp table ``"<prefix><relation>"``; relation -> table."""
    tables = {}
    for directive in program.io("output"):
        types = column_types[directive.relation]
        name = f'"{prefix}{directive.relation}"'
        columns = ", ".join(f"c{i} {SQL_TYPES[t]}" for i, t in enumerate(types)) or "c0 boolean"
        con.execute(f"create or replace temp table {name} ({columns})")
        filename = str(directive.options.get("filename", f"{directive.relation}.csv"))
        load_fact_file(con, name, out_dir / filename, types, str(directive.options.get("delimiter", "\t")))
        tables[directive.relation] = name
    return tables
