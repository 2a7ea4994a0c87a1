"""Issue 44, item 7: the tables of docs/adapt.md of a cook's measures and of the leave-one-out are what
bench/adapt_quality.py computes. Each test reads the page's table and runs the measure (the
960 Recipe1M recipes on the universal FOON 2022; the lab's recipes held out one by one, 5-10
minutes), and compares every figure the table states."""

from __future__ import annotations

import importlib.util
import re

import pytest
from conftest import FOON, REPO, need_shared
from foonkb.loader.recipes import read_recipe, recipe_paths

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.measures import measure_trees, summarise
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database

TYPES = ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")


def _table(first_header: str) -> dict[str, list[str]]:
    """The table of docs/adapt.md whose header row starts with ``first_header``: each row's first cell
    (up to its first parenthesis) -> its other cells."""
    lines = (REPO / "docs" / "adapt.md").read_text(encoding="utf-8").splitlines()
    start = next(n for n, line in enumerate(lines) if line.startswith(f"| {first_header}"))
    rows = {}
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        rows[cells[0].split(" (")[0]] = cells[1:]
    return rows


def _number(cell: str) -> float:
    return float(re.match(r"[\d.]+", cell.replace(",", "")).group())  # type: ignore[union-attr]


def test_the_tables_are_read():
    cook = _table("measure (960 Recipe1M trees")
    assert {"raw food served", "rejected substitutes", "replaying"} <= set(cook)
    held = _table("measure (107 recipes held out)")
    assert {"trees", "motion-multiset Jaccard with the true tree"} <= set(held)


@pytest.mark.slow
def test_the_cook_measures_table_is_the_benchmarks(tmp_path):
    need_shared()
    recipes = [read_recipe(p) for p in recipe_paths(FOON / "recipe1m" / t for t in TYPES)]
    with foonkb.connect(tmp_path / "u22.duckdb") as kb:
        kb.load(FOON / "universal-2022")
        kb.derive()
        adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="edit")
        s = summarise(measure_trees(adapter.adapt_many(recipes), adapter.not_food, senses=adapter.senses))
    now = {name: _number(cells[1]) for name, cells in _table("measure (960 Recipe1M trees").items()}
    assert now == {
        "raw food served": s.raw_served,
        "cut ingredients arriving whole": s.whole,
        "uncracked eggs": s.uncracked,
        "unlisted food": s.unlisted,
        "listed ingredients not reaching the dish": s.not_reaching,
        "food on a non-vessel": s.non_vessel,
        "trees with a substitute of another label": s.substituting,
        "rejected substitutes": s.rejected,
        "replaying": s.replaying,
    }


@pytest.mark.slow
def test_the_leave_one_out_table_is_the_benchmarks():
    need_shared()
    spec = importlib.util.spec_from_file_location("adapt_quality", REPO / "bench" / "adapt_quality.py")
    assert spec is not None and spec.loader is not None
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    f = bench.leave_one_out("fewest-units", None, design="edit")
    table = _table("measure (107 recipes held out)")
    assert f["held out"] == 107
    stated = {
        "trees": _number(table["trees"][0]),
        "recall": _number(table["ingredient recall, under the ingredient's own label"][0]),
        "base recall": _number(table["ingredient recall, under the ingredient's own label"][1]),
        "covered": _number(table["ingredient recall, own label, justified substitute or brought by the cook"][0]),
        "jaccard": _number(table["motion-multiset Jaccard with the true tree"][0]),
        "base jaccard": _number(table["motion-multiset Jaccard with the true tree"][1]),
        "steps": _number(table["median steps"][0]),
        "base steps": _number(table["median steps"][1]),
        "raw after heat": _number(table["trees taking must-cook food in after their last heating step, or with none"][0]),
    }
    assert stated == {key: f[key] for key in stated}
