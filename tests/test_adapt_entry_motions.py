"""Issue 44, a cook's review of composed trees (``adapt --design skeleton``, foonkb/adapt/compose.py):
a liquid enters by a pouring motion, never picked and placed; a solid the FOON never moves itself
is not poured where the vessel has a placing unit; an ingredient already in the vessel is no entry
step of its own. On a hand-made knowledge base."""

from __future__ import annotations

import pytest
from adapt_kb import composed_kb
from adapt_kb import foon_unit as _unit
from adapt_kb import kitchen_item as _obj
from foonkb.loader.recipes import Ingredient, Recipe

from foonkb.adapt.adapt import Adapter
from foonkb.adapt.compose import motion_classes
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database

FOON = "//\n" + "\n".join([
    # The reference soup: stirred in the pot.
    _unit(["O\tpot\nS\tempty", "O\tbutter\nS\tsolid", "O\tspoon"], "stir",
          ["O\tsoup\nS\tmixed\nS\tcontains\t{butter}\nS\tin\t[pot]"]),
    _unit(["O\twater\nS\tliquid\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil", ["O\twater\nS\tboiling\nS\tin\t[pot]"]),
    # The FOON picks and places milk (a liquid) onto a plate: no way for a cook to move milk.
    _unit(["O\tmilk\nS\tliquid"], "pick-and-place", ["O\tmilk\nS\tliquid\nS\tin\t[plate]"]),
    # The pot's transfers: pouring most (broth, oil), picking and placing once (salt).
    _unit(["O\tbroth\nS\tliquid"], "pour", ["O\tbroth\nS\tliquid\nS\tin\t[pot]"]),
    _unit(["O\toil\nS\tliquid"], "pour", ["O\toil\nS\tliquid\nS\tin\t[pot]"]),
    _unit(["O\tsalt\nS\tgranulated"], "pick-and-place", ["O\tsalt\nS\tgranulated\nS\tin\t[pot]"]),
]) + "\n"


KITCHEN = [
    _obj("pot", ["empty"]), _obj("butter", ["solid"]), _obj("spoon", []), _obj("water", ["liquid"], "pot"),
    _obj("stove", ["on"]), _obj("milk", ["liquid"]), _obj("broth", ["liquid"]), _obj("oil", ["liquid"]),
    _obj("salt", ["granulated"]), _obj("chicken", ["raw"]), _obj("parsley", ["chopped"], "pot"),
]
SOUP = {"label": "soup", "states": ["mixed"], "ingredients": ["butter"], "container": "pot"}
RECIPE = Recipe(
    "r", "soup",
    (Ingredient("chicken", "raw", 1), Ingredient("milk", None, 2), Ingredient("water", None, 3)),
    "r.json",
)
# Parsley, a garnish, kept in the pot: it joins after the heat, and no step follows to take it in.
GARNISHED = Recipe("g", "soup", (Ingredient("chicken", "raw", 1), Ingredient("parsley", "chopped", 2)), "g.json")


@pytest.fixture(scope="module")
def composed(tmp_path_factory):
    with composed_kb(tmp_path_factory.mktemp("entry"), FOON, KITCHEN, ['pot', 'spoon', 'stove', 'plate'],
                     {"soup": [SOUP]}) as kb:
        adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")
        yield {a.recipe.id: a for a in adapter.adapt_many([RECIPE, GARNISHED])}


def _entry(adapted, label: str):
    return next(s for s in adapted.steps if s.enters == label)


@pytest.mark.slow  # loads and derives a knowledge base
def test_a_liquid_the_foon_picks_and_places_is_poured(composed):
    composed = composed["r"]
    assert composed.replays and composed.covers
    milk = _entry(composed, "milk")
    assert "pouring" in motion_classes(milk.motion) and milk.motion == "pour"
    assert milk.changes == (("puts milk (liquid) into [pot] by pouring, a liquid, as 2 unit(s) of the FOON pour food "
                            "into [pot] (unit 3; the FOON's pick-and-place of milk is no way to move a liquid)"),)


@pytest.mark.slow
def test_a_solid_the_foon_never_moves_is_placed_not_poured(composed):
    composed = composed["r"]
    chicken = _entry(composed, "chicken")
    assert chicken.motion == "pick-and-place"
    assert chicken.changes == (("puts chicken (raw) into [pot], as 1 unit(s) of the FOON pick-and-place food into [pot] "
                               "(unit 5; none moves chicken itself)"),)


@pytest.mark.slow
def test_no_liquid_is_picked_and_placed_and_none_enters_from_its_own_vessel(composed):
    composed = composed["r"]
    for step in composed.steps:
        if step.enters:
            assert not ("pick-and-place" == step.motion and step.enters in {"milk", "water"})
    # The water the kitchen keeps in the pot is in the pot already: no step pours it from the pot
    # into the pot; the next step takes it in.
    assert not any(s.enters == "water" for s in composed.steps)
    holder = next(s for s in composed.steps if any(o.label == "water" and o.container == "pot" for o in s.inputs))
    assert "water" in holder.outputs[0].ingredients


@pytest.mark.slow
def test_food_in_the_vessel_that_no_step_takes_in_is_stirred_in(composed):
    garnished = composed["g"]
    assert garnished.replays and garnished.covers
    last = garnished.steps[-1]
    assert (last.motion, last.unit_id, last.takes) == ("stir", 0, ("parsley",))
    assert last.changes == (("combine: stir the recipe's food in [pot] (unit 0: the FOON's most frequent mixing unit in [pot]), "
                            "with parsley (chopped) in [pot] there already"),)
    assert garnished.to_json()["ingredients"][1]["entry"] == len(garnished.steps)
