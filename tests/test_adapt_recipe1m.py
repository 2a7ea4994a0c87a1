"""foonkb adapt on the 960 Recipe1M recipes and the universal FOON 2022: the figures the README
states, and every tree called `replays` replayed again from its FOON text by the validator."""

from __future__ import annotations

import pytest
from conftest import FOON, need_shared
from foonkb.loader.recipes import read_recipe, recipe_paths

import foonkb
from foonkb.adapt import MISSING, Adapter, summarise
from foonkb.plan import Planner
from foonkb.validate import kitchen_from_database, read_tree, replay

TYPES = ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")


@pytest.fixture(scope="module")
def adapted(tmp_path_factory):
    need_shared()
    db = tmp_path_factory.mktemp("u22") / "u22.duckdb"
    kb = foonkb.connect(db)
    kb.load(FOON / "universal-2022")
    kb.derive()
    recipes = [read_recipe(p) for p in recipe_paths(FOON / "recipe1m" / t for t in TYPES)]
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con))
    yield kb, adapter.adapt_many(recipes)
    kb.close()


def test_the_summary_the_readme_states(adapted):
    _, results = adapted
    rows = {row.type: row for row in summarise(results)}
    everything = rows["all"]
    assert (everything.recipes, everything.trees, everything.replaying) == (960, 960, 960)
    # The three recipes listing an ingredient with no name (two salads, an omelette) do not cover.
    assert (everything.covering, everything.replaying_and_covering, everything.as_listed) == (334, 334, 1)
    assert everything.median_steps == 17
    assert [(t, rows[t].recipes, rows[t].covering) for t in TYPES] == [
        ("bread", 120, 27), ("cake", 120, 10), ("drinks", 120, 30), ("noodle", 120, 52),
        ("omelette", 120, 68), ("rice", 120, 59), ("salad", 120, 46), ("soup", 120, 42),
    ]
    unmatched = [a for a in results if any(m.how == MISSING and m.note.startswith("no object") for m in a.mappings)]
    assert len(unmatched) == 534


def test_every_tree_called_replaying_replays_from_its_foon_text(adapted, tmp_path):
    """The adapter's verdict, checked again on the file a user gets: parsed back by the loader's
    reader and replayed by the validator, goal included."""
    kb, results = adapted
    kitchen = kitchen_from_database(kb.con)
    checked = 0
    for adaptation in results:
        assert adaptation.replays
        path = tmp_path / f"{adaptation.recipe.id}.txt"
        path.write_text(adaptation.text(), encoding="utf-8")
        steps, _ = read_tree(path)
        assert len(steps) == len(adaptation.steps)
        assert replay(steps, kitchen, adaptation.goal).ok, adaptation.recipe.path
        checked += 1
    assert checked == 960


def test_coverage_is_what_the_tree_shows(adapted):
    """A recipe said to cover has each listed ingredient's object in some step; one that does
    not cover has a missing ingredient, or one whose object no step holds."""
    _, results = adapted
    for adaptation in results:
        objects = {(o.label, frozenset(o.states)) for s in adaptation.steps for o in s.inputs + s.outputs}
        shown = [
            m.object is not None and any(label == m.object.label and set(m.object.states) <= states for label, states in objects)
            for m in adaptation.mappings
            if m.how not in ("utensil", "unnamed")
        ]
        unnamed = any(m.how == "unnamed" for m in adaptation.mappings)
        assert adaptation.covers == (all(shown) and not unnamed)
