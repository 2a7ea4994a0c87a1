"""Opening and creating knowledge base files, with errors a user can act on.

A file foonkb creates is written in DuckDB's storage format of version 1.0 (``STORAGE_VERSION``),
so every DuckDB client from 1.0 on opens it (the DuckDB CLI, R, DBeaver, older Python clients), not
only DuckDB 2.x. The version is fixed when a file is created; later connections need no setting,
so a notebook's plain ``duckdb.connect(path)`` and foonkb's own share the file without conflict.
"""

from __future__ import annotations

import contextlib
import functools
import os
import re
import signal
import threading
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import duckdb

from foonkb.runtime.errors import CommittedDespiteInterrupt, FoonkbError

STORAGE_VERSION = "v1.0.0"  # what every file foonkb creates is written in (DuckDB 1.0 and newer read it)


def open_database(db_path: str | Path, read_only: bool = True) -> duckdb.DuckDBPyConnection:
    """Connect to an existing foonkb database; a missing or foreign file is a FoonkbError."""
    path = Path(db_path)
    if not path.is_file():
        raise FoonkbError(f"{path}: no such database; create it with 'foonkb load FOON_FILES --db {path}'")
    try:
        con = duckdb.connect(str(path), read_only=read_only)
    except duckdb.Error as error:
        held = re.search(r"Conflicting lock is held in (.+?) \(PID (\d+)\)", str(error))
        if held:
            # Readers share a file: a holder that blocks a reader writes. One that blocks a writer
            # may only read, which DuckDB tells by offering read-only access.
            if read_only or "open this database in read-only mode" not in str(error):
                how = "which holds it for writing"
            else:
                how = "which has it open for reading; this command writes, which needs it alone"
            raise FoonkbError(
                f"{path}: in use by another process ({held.group(1)}, PID {held.group(2)}), {how}: "
                "close the database there (a notebook's kb.close()), then run this again"
            ) from None
        raise FoonkbError(f"{path}: cannot open as a DuckDB database ({one_line(error)})") from None
    problem = foreign_tables(con)
    if problem:
        con.close()
        raise FoonkbError(f"{path}: not a foonkb knowledge base ({problem}); load one with 'foonkb load'")
    _readable_objects(con)
    return con


@functools.cache
def expected_columns() -> dict[str, list[str]]:
    """The columns of each base table as ``loader/schema.sql`` declares them, as DuckDB's catalog
    names them (``unit_id INTEGER``): read from the file's text, which keeps one column a line
    (creating the schema in a scratch database to ask DuckDB costs a twentieth of a second)."""
    from foonkb.runtime.resources import schema_sql

    return _declared_columns(schema_sql())


def _declared_columns(text: str) -> dict[str, list[str]]:
    """The columns each ``create table`` of ``text`` declares (one column a line), as DuckDB's
    catalog names them."""
    tables: dict[str, list[str]] = {}
    current: list[str] | None = None
    for line in text.splitlines():
        code = line.split("--")[0].strip()
        opened = re.match(r"create (?:or replace )?table (?:if not exists )?(\w+) \($", code)
        if opened:
            current = tables.setdefault(opened.group(1), [])
        elif code.startswith(")"):
            current = None
        elif current is not None and code and not code.startswith("primary key"):
            name, kind = code.rstrip(",").split()[:2]
            current.append(f"{name.strip(chr(34))} {kind.upper()}")
    return tables


# foonkb's record tables: what derive stored, and what `datalog --db` stored (their query files).
RECORD_TABLES = {
    "derivation": ("derive/derivation.sql", "its record of what derive stored"),
    "datalog_outputs": ("datalog/outputs.sql", "its record of what datalog --db stored"),
}


def record_table_problems(con: duckdb.DuckDBPyConnection) -> dict[str, str]:
    """Why a table or view named like one of foonkb's record tables (``derivation``,
    ``datalog_outputs``) is not foonkb's (a user's, with other columns), by name: foonkb would
    read and write it as its own and fail inside a query."""
    from foonkb.runtime.resources import query_text

    kinds = relations(con)
    named = [name for name in RECORD_TABLES if name in kinds]
    if not named:
        return {}
    columns = dict(con.execute(query_text("catalog/record_columns.sql"), {"names": named}).fetchall())
    problems = {}
    for name in named:
        source, what = RECORD_TABLES[name]
        expected = _declared_columns(query_text(source))[name]
        # An older foonkb's record had the first five columns only: still foonkb's own.
        if kinds[name] != "BASE TABLE" or columns.get(name, [])[:5] != expected[:5]:
            kind = "view" if kinds[name] == "VIEW" else "table"
            problems[name] = (
                f"the {kind} {name!r} (columns {', '.join(columns.get(name, []))}) is not foonkb's, which keeps "
                f"{what} under that name: rename yours (alter {kind} {name} rename to my_{name})"
            )
    return problems


def record_table_problem(con: duckdb.DuckDBPyConnection) -> str | None:
    """The first of :func:`record_table_problems`, or None."""
    return next(iter(record_table_problems(con).values()), None)


def refuse_record_table_impostor(con: duckdb.DuckDBPyConnection, where: str) -> None:
    """A one-line :class:`FoonkbError` (``WHERE: ...``) for :func:`record_table_problem`."""
    problem = record_table_problem(con)
    if problem is not None:
        raise FoonkbError(f"{where}: {problem}")


def _readable_objects(con: duckdb.DuckDBPyConnection) -> None:
    """A knowledge base loaded before the ``object_text`` view existed gets it as a temporary view
    (read-only files too), so the analytics scripts that use it run on every knowledge base."""
    from foonkb.runtime.resources import query_text

    if "object_text" not in relations(con):
        con.execute(query_text("load/object_text.sql").replace("create or replace view", "create or replace temp view", 1))


def foreign_tables(con: duckdb.DuckDBPyConnection) -> str | None:
    """Why the connection's database is not a foonkb knowledge base, or None when it is one."""
    from foonkb.runtime.resources import query_text

    kinds = relations(con)
    if "units" not in kinds:
        return "no 'units' table"
    columns = dict(con.execute(query_text("catalog/columns.sql")).fetchall())
    for table, expected in expected_columns().items():
        if table not in kinds:
            return f"no {table!r} table"
        if kinds[table] != "BASE TABLE":
            return f"{table!r} is a {kinds[table].lower()}, not foonkb's table"
        if columns.get(table) != expected:
            return f"{table!r} has columns {', '.join(columns.get(table, []))}, not foonkb's {', '.join(expected)}"
    return None


def _execute_commit(con: duckdb.DuckDBPyConnection) -> None:
    con.execute("commit")


def commit(con: duckdb.DuckDBPyConnection) -> None:
    """COMMIT with Ctrl-C and SIGTERM held until it returns, so the outcome is known: either the
    commit failed (a DuckDB error, nothing changed) or it happened, and a signal that came meanwhile
    is then reported as :class:`CommittedDespiteInterrupt` instead of pretending the work was aborted."""
    from foonkb.runtime.interrupts import holding, signals_held

    global _commits
    # SIGTERM too: its handler would raise as the commit returns, before it is counted, and the
    # command would say nothing was committed.
    with signals_held() as received, holding():
        _execute_commit(con)
        _commits += 1
    if received:
        raise CommittedDespiteInterrupt(terminated=signal.SIGTERM in received)


_commits = 0  # commits of this process that completed


def commit_count() -> int:
    """How many commits of this process have completed (after one, a Ctrl-C cannot undo its changes)."""
    return _commits


def close_holding_interrupts(con: duckdb.DuckDBPyConnection) -> list[int]:
    """Close ``con`` with Ctrl-C and SIGTERM held until it returns (closing checkpoints the file);
    the signals that came meanwhile."""
    from foonkb.runtime.interrupts import holding, signals_held

    with signals_held() as received, holding():  # nor is a checkpoint interrupted, however long it takes
        con.close()
    return received


def checkpoint_in_background(con: duckdb.DuckDBPyConnection) -> threading.Thread:
    """Checkpoint the file on a cursor of ``con`` in a thread of its own (``catalog/checkpoint.sql``),
    while the caller goes on with other queries: join the thread before closing ``con``.

    What it writes is committed already, in the write-ahead log, so a checkpoint that fails (the
    connection busy, interrupted, closed) loses nothing: closing the file checkpoints it then."""
    from foonkb.runtime.resources import query_text

    cursor = con.cursor()
    statement = query_text("catalog/checkpoint.sql")

    def run() -> None:
        try:
            cursor.execute(statement)
        except duckdb.Error:
            pass  # closing the connection checkpoints instead
        finally:
            with contextlib.suppress(duckdb.Error):
                cursor.close()

    thread = threading.Thread(target=run, name="foonkb-checkpoint")
    thread.start()
    return thread


@contextlib.contextmanager
def reported(where: str) -> Iterator[None]:
    """A DuckDB error in the block (out of memory, a full disk) as one line, ``WHERE: message``:
    for a transaction's work and for work outside one (a load's staging, in temp tables only)."""
    try:
        yield
    except duckdb.Error as error:
        raise FoonkbError(f"{where}: {one_line(error)}") from None


@contextlib.contextmanager
def transaction(con: duckdb.DuckDBPyConnection, where: str) -> Iterator[None]:
    """One transaction, all or nothing, reported truthfully: the block's work is committed with
    :func:`commit` (Ctrl-C held); on any failure it is rolled back, and a DuckDB error (a full
    disk at commit, say) becomes one line (:func:`reported`)."""
    con.execute("begin transaction")
    with reported(where):
        try:
            yield
            commit(con)
        except CommittedDespiteInterrupt:
            raise  # the work is saved: not a failure to roll back
        except BaseException:
            try:
                con.execute("rollback")
            except duckdb.Error:
                pass  # the failure ended the transaction already
            raise


@contextlib.contextmanager
def memory_limit(con: duckdb.DuckDBPyConnection, limit: str | None) -> Iterator[None]:
    """DuckDB's memory limit set to ``limit`` ('3GB') for the block, then put back as it was; None
    leaves it alone. Past the limit DuckDB spills to disk rather than grow."""
    if limit is None:
        yield
        return
    from foonkb.runtime.resources import query_text

    if not isinstance(limit, str) or not _SIZE.fullmatch(limit):
        raise FoonkbError(f"memory limit {limit!r}: give a size such as 3GB or 500MB")
    ((before,),) = con.execute(query_text("settings/memory_limit.sql")).fetchall()
    try:
        con.execute(query_text("settings/set_memory_limit.sql"), [limit])
    except duckdb.Error as error:
        raise FoonkbError(f"memory limit {limit!r}: {one_line(error)} (give a size such as 3GB or 500MB)") from None
    try:
        yield
    except BaseException:
        # The block's own error is what to report: putting the limit back must not replace it
        # (after an error inside a transaction DuckDB refuses every statement until a rollback).
        with contextlib.suppress(duckdb.Error):
            con.rollback()  # refused when no transaction is open: nothing to undo then
        with contextlib.suppress(duckdb.Error):
            _put_memory_limit_back(con, before)
        raise
    _put_memory_limit_back(con, before)


def current_threads(con: duckdb.DuckDBPyConnection) -> int:
    """DuckDB's number of threads on the connection now (its default: one per core)."""
    from foonkb.runtime.resources import query_text

    return int(con.execute(query_text("settings/threads.sql")).fetchall()[0][0])


def set_threads(con: duckdb.DuckDBPyConnection, count: int) -> None:
    """Set DuckDB's number of threads on the connection."""
    from foonkb.runtime.resources import query_text

    con.execute(query_text("settings/set_threads.sql"), [count])


@contextlib.contextmanager
def threads(con: duckdb.DuckDBPyConnection, count: int | None) -> Iterator[None]:
    """DuckDB's threads set to ``count`` for the block, then put back to the number they were (a
    notebook's own setting included); None leaves them alone. A job of many small statements runs
    faster on one thread than on a pool that must be woken for each."""
    if count is None:
        yield
        return
    before = current_threads(con)
    if before == count:
        yield
        return
    set_threads(con, count)
    try:
        yield
    except BaseException:
        # As memory_limit: after an error inside a transaction DuckDB refuses every statement
        # until a rollback, and the block's own error is what to report.
        with contextlib.suppress(duckdb.Error):
            con.rollback()
        with contextlib.suppress(duckdb.Error):
            set_threads(con, before)
        raise
    set_threads(con, before)


# A memory size DuckDB takes: a number and a unit (3GB, 500 MiB, 2.5gb), or a share of RAM (80%).
_SIZE = re.compile(r"\s*\d+(\.\d+)?\s*(%|b|bytes|[kmgt]i?b)?\s*", re.IGNORECASE)


def _put_memory_limit_back(con: duckdb.DuckDBPyConnection, before: str) -> None:
    """Back to the default if it was the default (DuckDB prints the limit rounded, so setting the
    printed value again would not give it back exactly), else to the value printed."""
    from foonkb.runtime.resources import query_text

    con.execute(query_text("settings/reset_memory_limit.sql"))
    if con.execute(query_text("settings/memory_limit.sql")).fetchall() != [(before,)]:
        con.execute(query_text("settings/set_memory_limit.sql"), [before])


def connect_new(db_path: str | Path) -> duckdb.DuckDBPyConnection:
    """A connection to a new DuckDB file, readable by DuckDB 1.0 and newer (the caller checked it
    is absent); if DuckDB fails to make it (a full disk), what it made is removed again."""
    with removed_if_failed(db_path):
        return duckdb.connect(str(db_path), config={"storage_compatibility_version": STORAGE_VERSION})


@contextlib.contextmanager
def removed_if_failed(db_path: str | Path) -> Iterator[None]:
    """If the block fails, the database file and its WAL are removed, each only if it was not
    there before the block: DuckDB, failing to write a new file's header on a full disk, left it
    with 0 or 4096 bytes, which every later load refused as not a DuckDB file."""
    made = absent_files(db_path)
    try:
        yield
    except BaseException:
        for path in made:
            path.unlink(missing_ok=True)
        raise


def absent_files(db_path: str | Path) -> list[Path]:
    """The database file and its WAL, those of them that are not there now."""
    return [p for p in (Path(db_path), Path(f"{db_path}.wal")) if not os.path.lexists(p)]


def remove_empty_database(db_path: str | Path) -> bool:
    """Remove ``db_path`` when it is an empty file (0 bytes: what a process killed as it created
    the database leaves, which DuckDB calls "not a valid DuckDB database file" for good) that no
    process holds (DuckDB locks a file it has open), with its WAL; whether it did. A file with
    anything in it is never touched."""
    import fcntl
    import os

    path = Path(db_path)
    try:
        if not path.is_file() or path.is_symlink() or path.stat().st_size != 0:
            return False
        descriptor = os.open(path, os.O_RDWR)
    except OSError:
        return False
    try:
        fcntl.lockf(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)  # as DuckDB's own lock: held elsewhere, it fails
        if os.fstat(descriptor).st_size != 0:
            return False
        path.unlink()
        Path(f"{path}.wal").unlink(missing_ok=True)
        return True
    except OSError:
        return False
    finally:
        os.close(descriptor)


def create_database(db_path: str | Path) -> None:
    """Create an empty DuckDB file readable by DuckDB 1.0 and newer (the caller checked it is
    absent); one that fails leaves no file."""
    try:
        with removed_if_failed(db_path):
            connect_new(db_path).close()
    except duckdb.Error as error:
        raise FoonkbError(f"{db_path}: cannot create the database ({one_line(error)})") from None


def one_line(error: BaseException) -> str:
    """A DuckDB error as one line: its first line, without the traceback DuckDB may add."""
    text = str(error).strip()
    return text.splitlines()[0] if text else type(error).__name__


def storage_version(con: duckdb.DuckDBPyConnection) -> str | None:
    """The storage version of the connection's database file (e.g. ``v1.0.0+``), if DuckDB tells."""
    from foonkb.runtime.resources import query_text

    rows = con.execute(query_text("catalog/storage_version.sql")).fetchall()
    return rows[0][0] if rows and rows[0][0] else None


def relations(con: duckdb.DuckDBPyConnection) -> dict[str, str]:
    """The tables and views of the main schema, by name: 'BASE TABLE' or 'VIEW'."""
    from foonkb.runtime.resources import query_text

    return dict(con.execute(query_text("catalog/relations.sql")).fetchall())


def table_names(con: duckdb.DuckDBPyConnection) -> set[str]:
    """The tables (and views) the connection sees, temporary ones included."""
    from foonkb.runtime.resources import query_text

    return {row[0] for row in con.execute(query_text("catalog/all_relations.sql")).fetchall()}


def private_temp_folder(prefix: str) -> str:
    """A new folder under the system temp directory, removed when the process ends (however a
    command ends: Ctrl-C and SIGTERM end it through sys.exit, which runs the removal; the exit
    :mod:`foonkb.runtime.interrupts` forces when DuckDB does not stop removes it through :mod:`foonkb.runtime.leftovers`)."""
    import atexit
    import shutil
    import tempfile

    from foonkb.runtime import leftovers

    folder, _ = leftovers.create(tempfile.gettempdir(), prefix, "", folder=True)  # noted before it is made
    atexit.register(shutil.rmtree, folder, True)
    return folder


def scratch_connection() -> duckdb.DuckDBPyConnection:
    """An in-memory DuckDB whose spill files go to a private folder under the system temp directory
    (DuckDB's own default is ``.tmp`` in the current directory, left behind when a process is killed)."""
    return duckdb.connect(config={"temp_directory": private_temp_folder("foonkb-duckdb-")})


def unnest_select(columns: Sequence[tuple[str, str | None]]) -> str:
    """The select list of columns bound as one list each, unnested side by side (how foonkb hands
    DuckDB rows from Python, with no pyarrow): ``unnest($1::TYPE[]) as "name", ...`` for
    ``(name, TYPE)`` pairs in order, positional parameters from 1; a type of None is DuckDB's
    reading of the values. Only names and types, never values, are written into the text."""
    return ", ".join(
        f'unnest(${n}{f"::{kind}[]" if kind else ""}) as "{name.replace(chr(34), chr(34) * 2)}"'
        for n, (name, kind) in enumerate(columns, 1)
    )


def transpose(rows: Iterable[Sequence[Any]], width: int) -> list[list[Any]]:
    """Rows as ``width`` columns of values, for :func:`unnest_select`'s parameters."""
    columns: list[list[Any]] = [[] for _ in range(width)]
    for row in rows:
        for column, value in zip(columns, row):
            column.append(value)
    return columns
