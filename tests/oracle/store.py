"""The reference loader: FOON files parsed and normalised in Python, and written from its records.

``foonkb load`` parsed and normalised this way before the SQL loader; it is kept as the oracle
the SQL loader is tested against (``tests/test_loader_sql.py``: the same files give the same
tables either way) and timed by ``bench/load.py``. Nothing in ``foonkb/`` or ``loader/`` imports it.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

import duckdb
from foonkb.loader import loading
from foonkb.loader.loading import Sidecars
from foonkb.loader.read import read_foon_paths
from foonkb.loader.stage import transpose
from foonkb.loader.store import (
    _insert_columns,
    _replace_schema,
    new_or_existing,
    side_columns,
)

from foonkb.runtime.database import transaction

from .normalise import KnowledgeBase, build_knowledge_base


def read_knowledge_base(
    paths: Sequence[str | Path], sidecars: Sidecars, skip_bad_blocks: bool = False, progress: bool = False
) -> KnowledgeBase:
    """Parse and normalise everything in Python; touches no database.

    The reference the SQL loader is tested against (``tests/test_loader_sql.py``): the same
    files give the same tables either way.
    """
    found = loading.find_sidecars(paths, sidecars)
    sources = read_foon_paths(paths, progress=progress, skip_bad_blocks=skip_bad_blocks, exclude=loading.not_foon_files(paths, found))
    side = loading._read_side_files(found, {}, loading.NOTHING_STORED)
    return build_knowledge_base(sources, **side.__dict__)


def columns(kb: KnowledgeBase, sidecars: dict[str, str]) -> dict[str, dict[str, list]]:  # type: ignore[type-arg]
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
        return transpose(rows, ("unit_id", "position", "object_id", "in_motion"))

    return {
        "sources": transpose(
            [(i, os.path.abspath(s.path), s.form, s.recipe, list(s.urls)) for i, s in enumerate(kb.sources)],
            ("source_id", "path", "form", "recipe", "urls"),
        ),
        "objects": {
            "object_id": list(range(len(objects))),
            "label": [o.label for o in objects],
            "container": [o.container for o in objects],
            "is_bare_tool": [o.is_bare_tool for o in objects],
            "in_foon": in_foon,
        },
        "object_states": transpose(
            [(i, p, s) for i, o in enumerate(objects) for p, s in enumerate(o.states)],
            ("object_id", "position", "state"),
        ),
        "object_ingredients": transpose(
            [(i, p, s) for i, o in enumerate(objects) for p, s in enumerate(o.ingredients)],
            ("object_id", "position", "ingredient"),
        ),
        "motions": {"motion": motions, "success_rate": [kb.motion_rates.get(m) for m in motions]},
        "units": transpose(
            [(i, u.motion, len(u.inputs), len(u.outputs)) for i, u in enumerate(kb.units)],
            ("unit_id", "motion", "n_inputs", "n_outputs"),
        ),
        "unit_inputs": side("inputs", "input_flags"),
        "unit_outputs": side("outputs", "output_flags"),
        "unit_written": transpose(
            [
                (u, side, p, o, None if f is None else bool(f))
                for u, unit in enumerate(kb.units)
                for side, objects, flags in (
                    ("input", unit.written_inputs, unit.written_input_flags),
                    ("output", unit.written_outputs, unit.written_output_flags),
                )
                for p, (o, f) in enumerate(zip(objects, flags))
            ],
            ("unit_id", "side", "position", "object_id", "in_motion"),
        ),
        "unit_sources": transpose(
            [
                (o.unit_id, o.source_id, o.line, o.block, o.motion_tag, o.motion_times, o.starred)
                for o in kb.occurrences
            ],
            ("unit_id", "source_id", "line", "block", "motion_tag", "motion_times", "starred"),
        ),
        "kitchen_items": transpose(
            [(i, k.object_id, in_foon[k.object_id], k.line, k.source) for i, k in enumerate(kb.kitchen)],
            ("item_id", "object_id", "in_foon", "line", "source"),
        ),
        "goals": transpose(
            [
                (i, g.object_id, objects[g.object_id].label, in_foon[g.object_id], g.line, g.source)
                for i, g in enumerate(kb.goals)
            ],
            ("goal_id", "object_id", "label", "in_foon", "line", "source"),
        ),
        "load_warnings": transpose(
            [(os.path.abspath(e.path), e.line or 0, "skipped block", e.message) for s in kb.sources for e in s.skipped]
            + [(os.path.abspath(e.path), e.line or 0, "note", e.message) for s in kb.sources for e in s.notes],
            ("path", "line", "kind", "message"),
        ),
        "dishes": transpose(
            [
                (c, p, d.object_id, in_foon[d.object_id], d.line, d.source)
                for c, (_, dishes) in enumerate(kb.dish_categories)
                for p, d in enumerate(dishes)
            ],
            ("category_id", "position", "object_id", "in_foon", "line", "source"),
        ),
        **side_columns(kb.utensils, kb.dish_categories, kb.default_ingredients, kb.ingredient_mappings, sidecars),
    }


def write_tables(con: duckdb.DuckDBPyConnection, kb: KnowledgeBase, sidecars: dict[str, str] | None = None) -> None:
    """Replace foonkb's tables by ``kb`` (the caller owns the transaction); leave every other one."""
    _replace_schema(con)
    _insert_columns(con, columns(kb, sidecars or {}))


def store(con: duckdb.DuckDBPyConnection, kb: KnowledgeBase, sidecars: dict[str, str], where: str) -> None:
    """Replace foonkb's tables in the connection's database by ``kb``, all or nothing."""
    with transaction(con, where):
        write_tables(con, kb, sidecars)


def load_database(kb: KnowledgeBase, db_path: str | Path, sidecars: dict[str, str] | None = None) -> None:
    """Replace the knowledge base held in ``db_path`` by ``kb``, all or nothing."""
    with new_or_existing(db_path) as con:
        store(con, kb, sidecars or {}, str(db_path))
