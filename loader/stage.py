"""Staging: every parsed unit occurrence into DuckDB temp tables, whichever parser read it.

The SQL parser (:mod:`.text_sql`) writes its rows there itself; this module writes the records
of the Python parsers (JSON subgraphs, text files the SQL leaves to Python, the sources of a
knowledge base appended to) and the kitchen, goals and dishes; :func:`stage_foon_paths` sends
each FOON file to one parser or the other. ``queries/load/normalise.sql``
then gives objects and units their identity, and ``queries/load/fill.sql`` the base tables.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from collections.abc import Set as AbstractSet
from pathlib import Path

import duckdb

from foonkb.foon.model import FoonObject
from foonkb.runtime.database import unnest_select
from foonkb.runtime.errors import InputError
from foonkb.runtime.resources import query_text

from .read import SourceFile, expand_paths, read_foon_file
from .recipe_tables import DishCategory


def create_staging(con: duckdb.DuckDBPyConnection) -> None:
    """The empty staging tables (``queries/load/staging.sql``)."""
    con.execute(query_text("load/staging.sql"))


def drop_staging(con: duckdb.DuckDBPyConnection) -> None:
    """Drop every temp table of a load, the SQL parser's included."""
    for script in ("load/text_drop.sql", "load/text_end.sql", "load/drop_staging.sql"):
        con.execute(query_text(script))


def insert_columns(con: duckdb.DuckDBPyConnection, table: str, columns: dict[str, list]) -> None:  # type: ignore[type-arg]
    """Append ``columns`` (name: values, in the table's order) to ``table``, typed as the table is."""
    _insert(con, table, columns, _column_types(con, table))


def insert_rows(con: duckdb.DuckDBPyConnection, table: str, rows: Iterable[tuple]) -> None:  # type: ignore[type-arg]
    """Append ``rows`` (tuples in the table's column order) to ``table``."""
    types = _column_types(con, table)
    _insert(con, table, transpose(rows, list(types)), types)


def _column_types(con: duckdb.DuckDBPyConnection, table: str) -> dict[str, str]:
    relation = con.table(table)
    return {name: str(kind) for name, kind in zip(relation.columns, relation.types)}


def _insert(con: duckdb.DuckDBPyConnection, table: str, columns: dict[str, list], types: dict[str, str]) -> None:  # type: ignore[type-arg]
    # Each column goes to DuckDB as one bound list (foonkb.runtime.database.unnest_select: no pyarrow, which
    # a load that stages a few side-file rows should not pay for importing). Only the table's own
    # name and column types, from its catalog, are written into the statement.
    names = ", ".join(f'"{name}"' for name in columns)
    select = unnest_select([(name, types[name]) for name in columns])
    con.execute(f'insert into "{table}" ({names}) select {select}', list(columns.values()))


def transpose(rows: Iterable[tuple], names: Sequence[str]) -> dict[str, list]:  # type: ignore[type-arg]
    """Rows as columns: ``{name: [values]}``, for :func:`insert_columns`."""
    columns: dict[str, list] = {name: [] for name in names}  # type: ignore[type-arg]
    lists = list(columns.values())
    for row in rows:
        for column, value in zip(lists, row):
            column.append(value)
    return columns


def stage_sources(con: duckdb.DuckDBPyConnection, sources: Sequence[tuple[int, SourceFile]]) -> None:
    """Stage files the Python parsers read, each with its source id in the load."""
    insert_rows(con, "staged_sources", ((i, s.path, s.form, s.recipe, list(s.urls)) for i, s in sources))
    insert_rows(
        con,
        "staged_units",
        (
            (i, block, u.line, u.motion, u.motion_tag, u.motion_times, u.starred)
            for i, s in sources
            for block, u in enumerate(s.units)
        ),
    )

    def objects(i: int, block: int, side: str, objs: tuple[FoonObject, ...], flags: tuple[int | None, ...]):  # type: ignore[no-untyped-def]
        for position, obj in enumerate(objs):
            flag = flags[position] if position < len(flags) else None
            # (identity and its second hash: left to queries/load/normalise.sql)
            yield (i, block, side, position, obj.label, list(obj.states), list(obj.ingredients), obj.container, flag, None, None)

    insert_rows(
        con,
        "staged_objects",
        (
            row
            for i, s in sources
            for block, u in enumerate(s.units)
            for side, objs, flags in (("input", u.inputs, u.input_flags), ("output", u.outputs, u.output_flags))
            for row in objects(i, block, side, objs, flags)
        ),
    )
    insert_rows(
        con,
        "staged_warnings",
        (
            (i, seq, e.line or 0, kind, e.message)
            for i, s in sources
            for kind, errors in (("skipped block", s.skipped), ("note", s.notes))
            for seq, e in enumerate(errors)
        ),
    )


def stage_listed(
    con: duckdb.DuckDBPyConnection,
    kitchen: Sequence[tuple[FoonObject, int]],
    goals: Sequence[tuple[FoonObject, int]],
    dish_categories: Sequence[DishCategory],
    kitchen_path: str,
    goals_path: str,
    dishes_path: str,
) -> None:
    """Stage the kitchen items, goals and dishes, in that order (their objects' ids follow it)."""
    rows = [("kitchen", seq, obj, line, kitchen_path, None, None) for seq, (obj, line) in enumerate(kitchen)]
    rows += [("goals", seq, obj, line, goals_path, None, None) for seq, (obj, line) in enumerate(goals)]
    dishes = [(c, p, obj, line) for c, category in enumerate(dish_categories) for p, (obj, line) in enumerate(category.dishes)]
    rows += [("dishes", seq, obj, line, dishes_path, c, p) for seq, (c, p, obj, line) in enumerate(dishes)]
    insert_rows(
        con,
        "staged_listed",
        (
            (kind, seq, o.label, list(o.states), list(o.ingredients), o.container, line, source, c, p)
            for kind, seq, o, line, source, c, p in rows
        ),
    )


def stage_motion_rates(con: duckdb.DuckDBPyConnection, rates: dict[str, float]) -> None:
    """Stage the motion success rates (motions rated but never used are kept too)."""
    insert_rows(con, "staged_motion_rates", rates.items())


def stage_foon_paths(
    con: duckdb.DuckDBPyConnection,
    paths: Sequence[str | Path],
    first_source_id: int = 0,
    progress: bool = False,
    skip_bad_blocks: bool = False,
    exclude: AbstractSet[Path] = frozenset(),
) -> None:
    """Parse every FOON file under ``paths`` into the staging tables, numbered from
    ``first_source_id`` in path order.

    Errors are the Python parser's, and the first bad file in path order is the one reported.
    A progress bar (in bytes) appears when reading takes over a second.
    """
    from foonkb.runtime.progress import progress_bar, ticking

    from .text_sql import TextFile, stage_text_files

    files = expand_paths(paths, exclude)
    if not files:
        raise InputError(", ".join(map(str, paths)), None, "no FOON files found (.txt, .foon or .json)")
    sizes = {path: path.stat().st_size if path.is_file() else 0 for path in files}
    texts = [
        TextFile(source_id, path, path.stem)
        for source_id, path in enumerate(files, start=first_source_id)
        if path.suffix.lower() != ".json"
    ]
    with ticking(progress_bar(progress, total=sum(sizes.values()), desc="parsing", unit="B", unit_scale=True)) as bar:
        handed_back = stage_text_files(con, texts, progress=bar.update) if texts else set()
        sent = {file.source_id for file in texts}  # their bytes are counted as the SQL reads them
        by_python = []
        for source_id, path in enumerate(files, start=first_source_id):
            if source_id not in sent or source_id in handed_back:
                by_python.append((source_id, read_foon_file(path, skip_bad_blocks)))
                if source_id not in sent:
                    bar.update(sizes[path])
    stage_sources(con, by_python)
