"""Write a knowledge base into a DuckDB file, in one transaction.

The database is created from ``schema.sql``; every table is filled from Arrow columns in bulk.
A load replaces what the file held before; if anything fails, the transaction rolls back and the
file is left exactly as it was (a file that did not exist before is removed again).
"""

from __future__ import annotations

from collections.abc import Iterable
from importlib import resources
from pathlib import Path

import duckdb
import pyarrow as pa

from foonkb.errors import InputError

from .normalise import KnowledgeBase

BASE_TABLES = (
    "sources",
    "objects",
    "object_states",
    "object_ingredients",
    "motions",
    "units",
    "unit_inputs",
    "unit_outputs",
    "unit_sources",
    "utensils",
    "kitchen_items",
    "goals",
    "load_warnings",
)


def schema_sql() -> str:
    """The DDL of the base relations (``loader/schema.sql``)."""
    return resources.files("foonkb.loader").joinpath("schema.sql").read_text(encoding="utf-8")


def _columns(kb: KnowledgeBase) -> dict[str, dict[str, list]]:  # type: ignore[type-arg]
    """Every base table as a dict of columns, in schema order."""
    objects = kb.objects
    in_foon = [i < kb.foon_object_count for i in range(len(objects))]
    used_motions = {unit.motion for unit in kb.units}
    motions = sorted(used_motions | set(kb.motion_rates))

    def side(attribute: str, flags: str) -> dict[str, list]:  # type: ignore[type-arg]
        rows = [
            (u, p, o, None if f is None else bool(f))
            for u, unit in enumerate(kb.units)
            for p, (o, f) in enumerate(zip(getattr(unit, attribute), getattr(unit, flags)))
        ]
        return _transpose(rows, ("unit_id", "position", "object_id", "in_motion"))

    return {
        "sources": _transpose(
            [(i, s.path, s.form, s.recipe, list(s.urls)) for i, s in enumerate(kb.sources)],
            ("source_id", "path", "form", "recipe", "urls"),
        ),
        "objects": {
            "object_id": list(range(len(objects))),
            "label": [o.label for o in objects],
            "container": [o.container for o in objects],
            "is_bare_tool": [o.is_bare_tool for o in objects],
            "in_foon": in_foon,
        },
        "object_states": _transpose(
            [(i, p, s) for i, o in enumerate(objects) for p, s in enumerate(o.states)],
            ("object_id", "position", "state"),
        ),
        "object_ingredients": _transpose(
            [(i, p, s) for i, o in enumerate(objects) for p, s in enumerate(o.ingredients)],
            ("object_id", "position", "ingredient"),
        ),
        "motions": {"motion": motions, "success_rate": [kb.motion_rates.get(m) for m in motions]},
        "units": _transpose(
            [(i, u.motion, len(u.inputs), len(u.outputs)) for i, u in enumerate(kb.units)],
            ("unit_id", "motion", "n_inputs", "n_outputs"),
        ),
        "unit_inputs": side("inputs", "input_flags"),
        "unit_outputs": side("outputs", "output_flags"),
        "unit_sources": _transpose(
            [
                (o.unit_id, o.source_id, o.line, o.block, o.motion_tag, o.motion_times, o.starred)
                for o in kb.occurrences
            ],
            ("unit_id", "source_id", "line", "block", "motion_tag", "motion_times", "starred"),
        ),
        "utensils": {"label": list(kb.utensils)},
        "kitchen_items": _transpose(
            [(i, k.object_id, in_foon[k.object_id], k.line, k.source) for i, k in enumerate(kb.kitchen)],
            ("item_id", "object_id", "in_foon", "line", "source"),
        ),
        "goals": _transpose(
            [
                (i, g.object_id, objects[g.object_id].label, in_foon[g.object_id], g.line, g.source)
                for i, g in enumerate(kb.goals)
            ],
            ("goal_id", "object_id", "label", "in_foon", "line", "source"),
        ),
        "load_warnings": _transpose(
            [(e.path, e.line or 0, e.message) for s in kb.sources for e in s.skipped],
            ("path", "line", "message"),
        ),
    }


def _transpose(rows: Iterable[tuple], names: tuple[str, ...]) -> dict[str, list]:  # type: ignore[type-arg]
    columns: dict[str, list] = {name: [] for name in names}  # type: ignore[type-arg]
    lists = list(columns.values())
    for row in rows:
        for column, value in zip(lists, row):
            column.append(value)
    return columns


def write_tables(con: duckdb.DuckDBPyConnection, kb: KnowledgeBase) -> None:
    """Drop every foonkb table, create the schema and fill it (the caller owns the transaction)."""
    existing = {row[0] for row in con.execute("select table_name from information_schema.tables").fetchall()}
    for table in sorted(existing):
        con.execute(f'drop table if exists "{table}" cascade')
    con.execute(schema_sql())
    for table, columns in _columns(kb).items():
        types = {f.name: f.type for f in con.sql(f'select * from "{table}" limit 0').to_arrow_table().schema}
        arrow = pa.table({name: pa.array(values, type=types[name]) for name, values in columns.items()})
        con.register("_foonkb_rows", arrow)
        con.execute(f'insert into "{table}" select * from _foonkb_rows')
        con.unregister("_foonkb_rows")


def load_database(kb: KnowledgeBase, db_path: str | Path) -> None:
    """Replace the knowledge base held in ``db_path`` by ``kb``, all or nothing."""
    path = Path(db_path)
    existed = path.exists()
    try:
        con = duckdb.connect(str(path))
    except duckdb.Error as error:
        raise InputError(path, None, f"cannot open database: {error}") from None
    try:
        con.execute("begin transaction")
        write_tables(con, kb)
        con.execute("commit")
    except BaseException:
        con.execute("rollback")
        con.close()
        if not existed:
            path.unlink(missing_ok=True)
            Path(str(path) + ".wal").unlink(missing_ok=True)
        raise
    con.close()
