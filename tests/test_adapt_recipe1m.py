"""foonkb adapt on the 960 Recipe1M recipes and the universal FOON 2022: the figures docs/adapt.md
states, and every tree called `replays` replayed again from its FOON text by the validator."""

from __future__ import annotations

from collections import Counter

import pytest
from conftest import FOON, need_shared
from foonkb.loader.recipes import read_recipe, recipe_paths

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.analogy import brought_kitchen
from foonkb.adapt.batch import summarise
from foonkb.adapt.model import MISSING, SUBSTITUTE, dish_holds
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database, read_tree, replay

pytestmark = pytest.mark.slow  # the 960 Recipe1M recipes on the universal FOON 2022

TYPES = ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")


@pytest.fixture(scope="module")
def adapted(tmp_path_factory):
    need_shared()
    db = tmp_path_factory.mktemp("u22") / "u22.duckdb"
    kb = foonkb.connect(db)
    kb.load(FOON / "universal-2022")
    kb.derive()
    recipes = [read_recipe(p) for p in recipe_paths(FOON / "recipe1m" / t for t in TYPES)]
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="edit")
    yield kb, adapter.adapt_many(recipes)
    kb.close()


def test_the_summary_docs_adapt_states(adapted):
    _, results = adapted
    rows = {row.type: row for row in summarise(results)}
    everything = rows["all"]
    assert (everything.recipes, everything.trees, everything.replaying) == (960, 960, 960)
    # The three recipes listing an ingredient with no name (two salads, an omelette) do not cover,
    # nor the 13 where what stands for a listed ingredient never reaches the dish (issue 44).
    assert (everything.covering, everything.replaying_and_covering, everything.as_listed) == (857, 857, 1)
    assert sum(1 for a in results if a.unreached) == 13
    assert everything.median_steps == 16
    # (drinks 12, omelette 15, salad 16 before a vaguer kind and a sibling of many kinds stopped
    # standing in, issue 44: the cook brings the listed food, which needs no steps to be made)
    assert {t: rows[t].median_steps for t in TYPES} == {
        "bread": 13, "cake": 18, "drinks": 11, "noodle": 18, "omelette": 14.5, "rice": 17, "salad": 15, "soup": 22,
    }
    assert [(t, rows[t].recipes, rows[t].covering) for t in TYPES] == [
        ("bread", 120, 113), ("cake", 120, 113), ("drinks", 120, 108), ("noodle", 120, 95),
        ("omelette", 120, 106), ("rice", 120, 111), ("salad", 120, 101), ("soup", 120, 110),
    ]
    unmatched = [a for a in results if any(m.how == MISSING and m.note.startswith("no object") for m in a.mappings)]
    assert len(unmatched) == 89
    assert sum(1 for a in results if a.missing) == 89


def test_what_the_cook_brings_is_listed_and_nothing_else(adapted):
    """536 trees assume the cook brings something (811 ingredients); each object brought is a
    listed ingredient, under its own label, taken in by a step; 379 trees cover with the cook
    bringing nothing. (365, 479 and 529 before a cook's rejected substitutes were refused, issue 44
    item 3: an almond the kitchen lacks is brought, not had as its peanut; 395, 530 and 498 before
    chocolate chip stopped standing for a salad's chip and relish for a cake's flavoring.)"""
    _, results = adapted
    # 396, 533 and 497 before a vaguer kind (honey -> sweetener, cheddar cheese -> cheese), a
    # sibling of many kinds (spinach -> salad green) and a sibling for the dish's named food were
    # refused (issue 44): the cook brings the listed food.
    assert sum(1 for a in results if a.brought) == 536
    assert sum(1 for a in results for m in a.mappings if m.match == "brought") == 811
    assert sum(1 for a in results if a.replays and a.covers and not a.brought) == 379
    for adaptation in results:
        listed = {i.object for i in adaptation.recipe.ingredients}
        brought = [m for m in adaptation.mappings if m.match == "brought"]
        assert {o.label for o in adaptation.brought} <= listed, adaptation.recipe.path
        assert all(m.object is not None and m.object.label == m.ingredient.object for m in brought)
        in_steps = {o.key for s in adaptation.steps for o in s.inputs}
        assert all(o.key in in_steps for o in adaptation.brought), adaptation.recipe.path
    cloned = [a for a in results if any(s.changes and s.changes[0].startswith("cloned from unit") for s in a.steps)]
    # 29 before a vaguer kind and a sibling of many kinds stopped standing in (issue 44): more foods
    # are brought, prepared by a clone of their nearest kind's units (rules/analogy.dl).
    assert len(cloned) == 41


def test_the_levels_of_detail_the_trees_cover_at(adapted):
    """Recipe1M's states are noisy: nearly every covering tree covers at level 1 only."""
    _, results = adapted
    # {3: 6, 2: 1, 1: 850} before a vaguer kind stopped standing in (issue 44): brought as listed.
    assert Counter(a.detail for a in results) == {3: 8, 1: 849, 0: 103}


def test_the_quality_docs_adapt_states(adapted):
    """Issue 21's measures, from the trees: no food from nowhere, no detour, no utensil standing
    in, every substitute with its WordNet reason."""
    kb, results = adapted
    from foonkb.adapt.quality import measure_all

    qualities = measure_all(Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="edit"), results)
    assert sum(not q.foreign for q in qualities) == 960
    assert sum(len(q.foreign) >= 3 for q in qualities) == 0
    assert sum(not q.has_detour for q in qualities) == 960
    # Each addition in at most 4 added steps (--max-added-steps), and some take all 4.
    assert max(q.longest_addition for q in qualities) == 4
    assert not any(tool for q in qualities for _, _, tool in q.substitutes)
    assert sum(q.added_last for q in qualities) == 114
    # Added at a step that heats without mixing, as no FOON unit of that motion takes it in: 127,
    # in 26 trees, before the dish's line followed food through its vessel (baking soda at bake).
    at_heat = [pair for q in qualities for pair in q.added_at_heat]
    assert (len(at_heat), sum(bool(q.added_at_heat) for q in qualities)) == (12, 3)
    assert {motion for _, motion in at_heat} == {"bake"}
    # No step a drop left doing nothing to food (994 such steps, in 475 trees, before they went).
    assert sum(q.empty_handed for q in qualities) == 0
    substitutes = [m for a in results for m in a.mappings if m.how == SUBSTITUTE and m.object is not None]
    assert substitutes and all(m.reason or m.match in ("exact", "plural", "fixed", "compound") for m in substitutes)
    pairs = {(m.ingredient.object, m.standing_label) for m in substitutes}
    # What the string measures took, and a cook would not: none of it is left. (WordNet does call
    # sour cream a kind of cream, docs/adapt.md names it among the limits; but the kitchen has cream
    # itself, and another kind stands in only when the ingredient itself cannot be had.)
    assert not pairs & {("vanilla", "vanilla wafer"), ("chicken", "chicken stock"), ("olive", "olive oil"),
                        ("buttermilk", "butter"), ("salsa", "salad"), ("chickpea", "chicken"), ("chili", "chili sauce")}
    assert sum(1 for m in substitutes if (m.ingredient.object, m.standing_label) == ("cream", "sour cream")) == 0
    # A word WordNet knows no food sense of takes a label it is the last word of, and only those.
    headed = Counter((m.ingredient.object, m.standing_label) for m in substitutes if "the last word of its name" in m.reason)
    # (Vanilla extract 52 and lemon extract 18 before a sweet food stopped standing in, in a
    # savoury dish, for an ingredient that is not sweet: issue 44, item 3.)
    assert headed == {("extract", "vanilla extract"): 48, ("seed", "sesame seed"): 50, ("nut", "pine nut"): 21,
                      ("extract", "lemon extract"): 22}


def test_every_tree_called_replaying_replays_from_its_foon_text(adapted, tmp_path):
    """The adapter's verdict, checked again on the file a user gets: parsed back by the loader's
    reader and replayed by the validator, goal included, from the kitchen and what the cook brings
    (from the kitchen alone where the cook brings nothing)."""
    kb, results = adapted
    kitchen = kitchen_from_database(kb.con)
    checked = 0
    for adaptation in results:
        assert adaptation.replays
        path = tmp_path / f"{adaptation.recipe.id}.txt"
        path.write_text(adaptation.text(), encoding="utf-8")
        steps, _ = read_tree(path)
        assert len(steps) == len(adaptation.steps)
        assert replay(steps, brought_kitchen(kitchen, adaptation.brought), adaptation.goal).ok, adaptation.recipe.path
        checked += 1
    assert checked == 960


def test_coverage_is_what_the_tree_shows(adapted):
    """A recipe said to cover has each listed ingredient's object in some step, and in the dish;
    one that does not cover has a missing ingredient, one whose object no step holds, or one
    that never reaches the dish (foonkb.adapt.model.dish_holds, as rules/cook.dl measures it)."""
    kb, results = adapted
    not_food = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="edit").not_food
    for adaptation in results:
        objects = {(o.label, frozenset(o.states)) for s in adaptation.steps for o in s.inputs + s.outputs}
        shown = [
            m.object is not None and any(label == m.object.label and set(m.object.states) <= states for label, states in objects)
            for m in adaptation.mappings
            if m.how not in ("utensil", "unnamed")
        ]
        unnamed = any(m.how == "unnamed" for m in adaptation.mappings)
        reaches = {m.standing_label for m in adaptation.mappings if m.how not in ("utensil", "unnamed", "missing")} <= (
            dish_holds(adaptation.steps, adaptation.goal, not_food) if adaptation.goal else set()
        )
        assert adaptation.covers == (all(shown) and not unnamed and reaches)


def test_the_transfers_docs_adapt_names(adapted):
    """How the universal FOON 2022 moves a food, in given states, into a container unchanged
    (queries/adapt/transfers.sql), as docs/adapt.md quotes it, and the step adapt writes from it."""
    kb, results = adapted
    from foonkb.runtime.resources import query_text

    objects = [{"label": "salt", "states": ["granulated"]}, {"label": "olive oil", "states": []},
               {"label": "egg", "states": ["whole"]}, {"label": "chive", "states": ["whole", "leaf"]}]
    rows = kb.con.execute(query_text("adapt/transfers.sql"), {"objects": objects}).fetchall()
    assert [(label, states, motion, units) for label, states, motion, units, _, _ in rows] == [
        ("chive", ["leaf", "whole"], "pick-and-place", 2), ("egg", ["whole"], "pick-and-place", 1),
        ("olive oil", [], "pour", 4), ("salt", ["granulated"], "sprinkle", 21),
    ]
    puts = [(s.unit_id, c) for a in results for s in a.steps for c in s.changes if c.startswith("puts chive (leaf, whole) into [cooking pan]")]
    assert puts and puts[0][1].startswith("puts chive (leaf, whole) into [cooking pan], as 2 unit(s) of the FOON pick-and-place chive")
    assert puts[0][0] == rows[0][4] == 1103  # the step names the lowest of the units it follows
    assert not any(c.startswith("puts egg (whole)") and " pour egg " in c for a in results for s in a.steps for c in s.changes)
    # Where the kitchen holds the food in the vessel already (egg (whole) in [bowl]), no step puts it there.
    transfers = [s for a in results for s in a.steps if s.change == "added" and s.changes and s.changes[0].startswith("puts ")]
    # 3,457 before an addition went into the pot on the stove rather than onto the stove, and a
    # listed ingredient the tree has off the dish into the dish (issue 44); 3,613 before an egg in
    # its shell was cracked before it enters (a crack step, not a move, puts it into its bowl);
    # 3,556 before a cook's rejected substitutes were refused (issue 44, item 3: the ingredients
    # had otherwise, brought or added, 51 more brought, are put into the vessel where the FOON moves
    # them), 3,568 before an object and its state were read as one label in either order, 3,567
    # before chocolate chip stopped standing for a salad's chip and relish for a cake's flavoring.
    # 3,566 before a vaguer kind and a sibling of many kinds stopped standing in (issue 44): the
    # cook brings the listed food, moved as its analogy is, or already where it goes.
    assert len(transfers) == 3410
    assert not any(s.changes[0].startswith("puts egg (whole) into [bowl]") for s in transfers)
