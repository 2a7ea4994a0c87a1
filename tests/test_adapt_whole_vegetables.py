"""Issue 44, a cook's review of composed trees (``adapt --design skeleton``): a vegetable a cook
cuts before it goes into a cooked mixture (``food ... cut before cooking`` in
rules/cook_term.facts), listed ``whole veg`` or ``whole`` for a soup (``dish type ... cuts whole
vegetables``), is chopped by the cutting machinery of a listed cut, said so; in a salad, where
whole is meant, it is not. On a hand-made knowledge base."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from foonkb.loader.recipes import Ingredient, Recipe

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.compose import motion_classes
from foonkb.foon.model import FoonObject as O
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database


def _unit(inputs: list[str], motion: str, outputs: list[str]) -> str:
    return "\n".join([*inputs, f"M\t{motion}", *outputs, "//"])


FOON = "//\n" + "\n".join([
    _unit(["O\tpot\nS\tempty", "O\tbutter\nS\tsolid", "O\tspoon"], "stir",
          ["O\tsoup\nS\tmixed\nS\tcontains\t{butter}\nS\tin\t[pot]"]),
    _unit(["O\tbowl\nS\tempty", "O\tlettuce\nS\tchopped", "O\tspoon"], "toss",
          ["O\tsalad\nS\tmixed\nS\tcontains\t{lettuce}\nS\tin\t[bowl]"]),
    _unit(["O\twater\nS\tliquid\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil", ["O\twater\nS\tboiling\nS\tin\t[pot]"]),
    # The FOON chops tomatoes, and never carrots.
    _unit(["O\ttomato\nS\twhole\nS\tin\t[cutting board]", "O\tknife"], "chop", ["O\ttomato\nS\tchopped\nS\tin\t[cutting board]"]),
    _unit(["O\tcarrot\nS\twhole\nS\tin\t[cutting board]"], "pick-and-place", ["O\tcarrot\nS\twhole\nS\tin\t[bowl]"]),
]) + "\n"


def _obj(label: str, states: list[str], container: str | None = None) -> dict:
    return {"label": label, "states": states, "ingredients": [], "container": container}


KITCHEN = [
    _obj("pot", ["empty"]), _obj("butter", ["solid"]), _obj("spoon", []), _obj("water", ["liquid"], "pot"),
    _obj("stove", ["on"]), _obj("tomato", ["whole"], "cutting board"), _obj("knife", []), _obj("bowl", ["empty"]),
    _obj("carrot", ["whole"], "cutting board"), _obj("lettuce", ["chopped"]),
]
CATEGORIES = {
    "soup": [{"label": "soup", "states": ["mixed"], "ingredients": ["butter"], "container": "pot"}],
    "salad": [{"label": "salad", "states": ["mixed"], "ingredients": ["lettuce"], "container": "bowl"}],
    # Recipe1M's spellings of one type, as the universal FOON's recipe_category.json groups them.
    "omelette,omelettes,omelet": [{"label": "salad", "states": ["mixed"], "ingredients": ["lettuce"], "container": "bowl"}],
}
SOUP = Recipe("s", "soup", (Ingredient("carrot", "whole veg", 1), Ingredient("tomato", "whole", 2)), "s.json")
OMELET = Recipe("o", "omelet", (Ingredient("tomato", "whole veg", 1), Ingredient("carrot", "whole", 2)), "o.json")
SALAD = Recipe("l", "salad", (Ingredient("lettuce", "chopped", 1), Ingredient("tomato", "whole", 2)), "l.json")


@pytest.fixture(scope="module")
def adapted(tmp_path_factory):
    folder: Path = tmp_path_factory.mktemp("whole")
    (folder / "recipe.txt").write_text(FOON)
    (folder / "kitchen.json").write_text(json.dumps(KITCHEN))
    (folder / "utensils.txt").write_text("pot\nspoon\nstove\nknife\nbowl\ncutting board\n")
    (folder / "recipe_category.json").write_text(json.dumps(CATEGORIES))
    (folder / "default_ingredients.txt").write_text("")
    kb = foonkb.connect(folder / "kb.duckdb")
    kb.load(folder)
    kb.derive()
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")
    yield {a.recipe.id: a for a in adapter.adapt_many([SOUP, SALAD, OMELET])}
    kb.close()


@pytest.mark.slow  # loads and derives a knowledge base
def test_a_whole_vegetable_is_chopped_before_it_goes_into_the_soup(adapted):
    soup = adapted["s"]
    assert soup.replays and soup.covers
    for label, why in (
        ("tomato", ("cuts tomato (whole) in [cutting board] into tomato (chopped) in [cutting board] before it enters, as unit 3 "
                   "of the FOON does; "
                   "chopped: a cook cuts a whole tomato before it goes into the soup")),
        ("carrot", ("cuts carrot (whole) in [cutting board] into carrot (chopped) in [cutting board] before it enters: "
                   "cloned from unit 3 of the FOON, carrot in the place of tomato (no unit of the FOON cuts carrot so; both kinds of "
                   "vegetable in WordNet, and chop makes it chopped); "
                   "chopped: a cook cuts a whole carrot before it goes into the soup")),
    ):
        cut = next(n for n, s in enumerate(soup.steps) if s.prepares == label and s.motion == "chop")
        assert "; ".join(soup.steps[cut].changes) == why
        entry = next(n for n, s in enumerate(soup.steps) if s.enters == label)
        assert cut < entry and O(label, ("chopped",), (), "cutting board") in soup.steps[entry].inputs


@pytest.mark.slow
def test_a_whole_tomato_in_a_salad_stays_whole(adapted):
    salad = adapted["l"]
    assert salad.replays and salad.covers
    assert not any(s.motion == "chop" for s in salad.steps)
    entry = next(s for s in salad.steps if s.enters == "tomato")
    assert any(o.label == "tomato" and "whole" in o.states for o in entry.inputs)


@pytest.mark.slow
def test_an_omelet_is_an_omelette_cooked_with_its_vegetables_cut(adapted):
    """``omelet``, Recipe1M's other spelling, is a dish type that must be cooked as ``omelette`` is
    (rules/cook_term.facts, data): the uncooked reference gets the FOON's heating unit."""
    omelet = adapted["o"]
    assert omelet.replays and omelet.covers
    heat = next(n for n, s in enumerate(omelet.steps) if "heating" in motion_classes(s.motion))
    assert omelet.steps[heat].motion == "boil"
    for label in ("tomato", "carrot"):
        cut = next(s for s in omelet.steps if s.prepares == label and s.motion == "chop")
        assert cut.changes[-1] == f"chopped: a cook cuts a whole {label} before it goes into the omelet"
        assert next(n for n, s in enumerate(omelet.steps) if s.enters == label) < heat
