"""Opening a knowledge base file, with errors a user can act on."""

from __future__ import annotations

from pathlib import Path

import duckdb

from foonkb.errors import FoonkbError


def open_database(db_path: str | Path, read_only: bool = True) -> duckdb.DuckDBPyConnection:
    """Connect to an existing foonkb database; a missing or foreign file is a FoonkbError."""
    path = Path(db_path)
    if not path.is_file():
        raise FoonkbError(f"{path}: no such database; create it with 'foonkb load FOON_FILES --db {path}'")
    try:
        con = duckdb.connect(str(path), read_only=read_only)
    except duckdb.Error as error:
        raise FoonkbError(f"{path}: cannot open as a DuckDB database ({error})") from None
    if "units" not in table_names(con):
        con.close()
        raise FoonkbError(f"{path}: not a foonkb knowledge base (no 'units' table); load one with 'foonkb load'")
    return con


def table_names(con: duckdb.DuckDBPyConnection) -> set[str]:
    """The tables (and views) the connection sees, temporary ones included."""
    return {row[0] for row in con.execute("select table_name from information_schema.tables").fetchall()}
