"""Issue 44: a composed tree (``adapt --design skeleton``, foonkb/adapt/compose.py) stages a dish
heated on the stove as a cook does. On a hand-made knowledge base: a tomato soup's oil goes into
the pot first and is heated, the onion and garlic (aromatics) go into the hot oil, and a heating
step cooks them before the tomato and the broth join; an omelette's butter goes into the frying pan and is heated
there, and the egg mix is poured onto it, never the butter into the egg mix."""

from __future__ import annotations

import pytest
from adapt_kb import assert_sound as _sound
from adapt_kb import composed_kb
from adapt_kb import foon_unit as _unit
from adapt_kb import kitchen_item as _obj
from foonkb.loader.recipes import Ingredient, Recipe

from foonkb.adapt.adapt import Adapter
from foonkb.adapt.compose import motion_classes
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database

FOON = "//\n" + "\n".join([
    # The reference soup: tomato stirred in the pot, never heated.
    _unit(["O\tpot\nS\tempty", "O\ttomato\nS\tchopped", "O\tspoon"], "stir",
          ["O\tsoup\nS\tmixed\nS\tcontains\t{tomato}\nS\tin\t[pot]"]),
    # The FOON heats water in a pot: the pot's heating unit.
    _unit(["O\twater\nS\tliquid\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil", ["O\twater\nS\tboiling\nS\tin\t[pot]"]),
    # The reference omelette: eggs whisked in a bowl, poured into the frying pan, fried.
    _unit(["O\tbowl\nS\tempty", "O\tegg\nS\tcracked\nS\tin\t[bowl]", "O\twhisk"], "whisk",
          ["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[bowl]"]),
    _unit(["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[bowl]", "O\tfrying pan\nS\tempty"], "pour",
          ["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[frying pan]"]),
    _unit(["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[frying pan]", "O\tstove\nS\ton"], "fry",
          ["O\tomelette\nS\tfried\nS\tcontains\t{egg}\nS\tin\t[frying pan]"]),
    _unit(["O\tbowl\nS\tempty", "O\tegg\nS\tuncracked"], "crack",
          ["O\tbowl\nS\tcontains\t{egg white and yolk}", "O\tegg\nS\tcracked\nS\tin\t[bowl]"]),
    _unit(["O\ttomato\nS\twhole\nS\tin\t[cutting board]", "O\tknife"], "chop", ["O\ttomato\nS\tchopped\nS\tin\t[cutting board]"]),
    _unit(["O\tbroth\nS\tliquid"], "pour", ["O\tbroth\nS\tliquid\nS\tin\t[bowl]"]),
    _unit(["O\tonion\nS\twhole\nS\tin\t[cutting board]"], "pick-and-place", ["O\tonion\nS\twhole\nS\tin\t[bowl]"]),
]) + "\n"


KITCHEN = [
    _obj("pot", ["empty"]), _obj("bowl", ["empty"]), _obj("frying pan", ["empty"]), _obj("stove", ["on"]),
    _obj("spoon", []), _obj("whisk", []), _obj("knife", []), _obj("water", ["liquid"], "pot"),
    _obj("oil", ["liquid"]), _obj("onion", ["whole"], "cutting board"), _obj("garlic", ["minced"]),
    _obj("tomato", ["whole"], "cutting board"), _obj("broth", ["liquid"]), _obj("egg", ["uncracked"]),
    _obj("milk", ["liquid"]), _obj("butter", ["solid"]),
]
SOUP = {"label": "soup", "states": ["mixed"], "ingredients": ["tomato"], "container": "pot"}
OMELETTE = {"label": "omelette", "states": ["fried"], "ingredients": ["egg"], "container": "frying pan"}
TOMATO_SOUP = Recipe("s", "soup", (
    Ingredient("oil", None, 1), Ingredient("onion", "chopped", 2), Ingredient("garlic", "minced", 3),
    Ingredient("tomato", "chopped", 4), Ingredient("broth", None, 5),
), "s.json")
EGGS = Recipe("o", "omelette", (Ingredient("egg", None, 1), Ingredient("milk", None, 2), Ingredient("butter", None, 3)), "o.json")


@pytest.fixture(scope="module")
def adapter(tmp_path_factory):
    with composed_kb(tmp_path_factory.mktemp("staging"), FOON, KITCHEN, ['pot', 'spoon', 'stove', 'knife', 'bowl', 'cutting board', 'whisk', 'frying pan'],
                     {"soup": [SOUP], "omelette": [OMELETTE]}) as kb:
        yield Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")


def _entry(adapted, label: str) -> int:
    """The step that puts the food onto the line, or takes it in where it is (the cracked egg in the bowl)."""
    return next(n for n, s in enumerate(adapted.steps) if s.enters == label or label in s.takes)


def _heats(adapted) -> list[int]:
    return [n for n, s in enumerate(adapted.steps) if "heating" in motion_classes(s.motion)]


@pytest.mark.slow  # loads and derives a knowledge base
def test_the_oil_and_the_aromatics_are_heated_in_the_pot_before_the_liquid_enters(adapter):
    adapted = adapter.adapt(TOMATO_SOUP)
    _sound(adapter, adapted)
    hot, first, last = _heats(adapted)
    oil, onion, garlic = (_entry(adapted, x) for x in ("oil", "onion", "garlic"))
    # The fat first and heated, then the aromatics into the hot fat (tests/test_adapt_cooking_process.py).
    assert oil < hot < onion < first and hot < garlic < first
    assert adapted.steps[hot].inputs[0].ingredients == ("oil",)
    assert first < _entry(adapted, "tomato") < _entry(adapted, "broth") < last
    sweat = adapted.steps[first]
    assert (sweat.unit_id, sweat.motion, sweat.outputs[0].container) == (1, "boil", "pot")
    assert set(sweat.inputs[0].ingredients) == {"oil", "onion", "garlic"}
    assert [(x["role"], x["vessel"]) for x in adapted.skeleton] == [("first heat", "pot"), ("browning", "pot"), ("heat", "pot")]
    assert adapted.skeleton[0]["from"] == "the FOON's most frequent heating unit in [pot]"
    assert all(o.container == "pot" for n in (oil, onion, garlic) for o in adapted.steps[n].outputs)


@pytest.mark.slow
def test_the_omelettes_butter_goes_into_the_hot_pan_and_the_egg_mix_onto_it(adapter):
    adapted = adapter.adapt(EGGS)
    _sound(adapter, adapted)
    butter = adapted.steps[_entry(adapted, "butter")]
    assert butter.outputs[0].container == "frying pan" and butter.outputs[0].ingredients == ("butter",)
    first, last = _heats(adapted)
    assert _entry(adapted, "butter") < first < _entry(adapted, "egg")
    for label in ("egg", "milk"):  # the egg mix in the bowl, without the butter
        made = adapted.steps[_entry(adapted, label)].outputs[0]
        assert made.container == "bowl" and "butter" not in made.ingredients
    pour = next(n for n, s in enumerate(adapted.steps) if n > first and s.outputs[0].container == "frying pan")
    assert pour < last and set(adapted.steps[pour].outputs[0].ingredients) == {"butter", "egg", "milk"}
    assert [(x["role"], x["vessel"]) for x in adapted.skeleton] == [
        ("first heat", "frying pan"), ("combine", "bowl"), ("transfer", "frying pan"), ("heat", "frying pan")]
