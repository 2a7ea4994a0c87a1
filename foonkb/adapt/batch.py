"""The summaries of many adapted recipes: per dish type, how many trees replay and cover
(:func:`summarise`: the rows of ``summary.csv`` and of the table ``foonkb adapt`` prints), and
one row per recipe (:func:`recipe_table`: ``recipes.csv``), as ``foonkb adapt`` writes them. It reads
:class:`foonkb.adapt.model.Adaptation` records only; :mod:`foonkb.adapt.adapt` makes them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import duckdb

from foonkb.adapt.model import SUBSTITUTE, Adaptation


@dataclass(frozen=True)
class TypeSummary:
    """One row of the summary table: a dish type's recipes and how their trees fared."""

    type: str
    recipes: int
    trees: int
    replaying: int
    covering: int
    replaying_and_covering: int
    as_listed: int
    median_steps: float | None


def summarise(adaptations: Sequence[Adaptation]) -> list[TypeSummary]:
    """Per type (and ``all``): recipes, trees, replaying, full coverage, median tree size."""
    import statistics

    rows = []
    types = sorted({a.recipe.type for a in adaptations})
    for kind in types + ["all"]:
        group = [a for a in adaptations if kind in ("all", a.recipe.type)]
        sizes = [len(a.steps) for a in group if a.steps]
        rows.append(
            TypeSummary(
                kind,
                len(group),
                sum(1 for a in group if a.steps),
                sum(1 for a in group if a.replays),
                sum(1 for a in group if a.covers),
                sum(1 for a in group if a.replays and a.covers),
                sum(1 for a in group if a.replays and a.covers_as_listed),
                statistics.median(sizes) if sizes else None,
            )
        )
    return rows


SUMMARY_COLUMNS = ("type", "recipes", "trees", "replaying", "covering", "replaying and covering", "as listed", "median steps")


def summary_rows(summary: Sequence[TypeSummary]) -> list[list[object]]:
    return [
        [s.type, s.recipes, s.trees, s.replaying, s.covering, s.replaying_and_covering, s.as_listed, s.median_steps]
        for s in summary
    ]


def recipe_table(adaptations: Sequence[Adaptation]) -> tuple[list[str], list[list[object]]]:
    """One row per recipe: what ``recipes.csv`` holds."""
    columns = [
        "recipe", "type", "path", "dish_object_id", "dish", "matched", "steps", "reference_steps",
        "replays", "covers", "covers_as_listed", "added", "substitutes", "missing", "dropped",
    ]
    rows = [
        [
            a.recipe.id,
            a.recipe.type,
            a.recipe.path,
            a.dish.object_id if a.dish else None,
            a.dish.dish.describe() if a.dish else None,
            a.dish.matched if a.dish else None,
            len(a.steps),
            a.reference_steps,
            a.replays,
            a.covers,
            a.covers_as_listed,
            sum(1 for m in a.mappings if m.note.startswith("added")),
            sum(1 for m in a.mappings if m.how == SUBSTITUTE),
            "; ".join(m.ingredient.object for m in a.missing),
            "; ".join(a.dropped),
        ]
        for a in adaptations
    ]
    return columns, rows


def write_csv(table: tuple[Sequence[str], Sequence[Sequence[object]]], path: Path) -> None:
    """A table as CSV, by DuckDB's writer (header, quoting as DuckDB does it)."""
    from foonkb.query import rows_relation

    columns, rows = table
    con = duckdb.connect()
    try:
        rows_relation(con, columns, rows).write_csv(str(path), header=True)
    finally:
        con.close()
