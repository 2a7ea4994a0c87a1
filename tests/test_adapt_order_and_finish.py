"""Issue 44: a composed tree (``adapt --design skeleton``, foonkb/adapt/compose.py) orders its food
as a cook does and ends as a cook does. On a hand-made knowledge base: every tree ends by serving
the dish into the vessel rules/cook_term.facts' ``serve`` lists for its type (a soup into a bowl,
the rest onto a plate) by the FOON's own unit moving a mixture there; garlic goes into the hot fat
after the meat browned (the onion with the meat); a soup's cream goes in after the simmer and is
only warmed; the dish's defining finish follows its heat where the FOON has a unit for it (an
omelette folded, a soup simmered); the honey for pancakes goes over them once served, never into the batter; a fried rice's
egg is scrambled in the hot fat first, and the carrot cooked before the sauce and the rice."""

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
    # The reference soup: tomato stirred in the pot, never heated; ladled into a bowl.
    _unit(["O\tpot\nS\tempty", "O\ttomato\nS\tchopped", "O\tspoon"], "stir",
          ["O\tsoup\nS\tmixed\nS\tcontains\t{tomato}\nS\tin\t[pot]"]),
    _unit(["O\tsoup\nS\tmixed\nS\tcontains\t{tomato}\nS\tin\t[pot]", "O\tladle", "O\tbowl\nS\tempty"], "scoop and pour",
          ["O\tsoup\nS\tmixed\nS\tcontains\t{tomato}\nS\tin\t[bowl]"]),
    # The FOON heats water in a pot: the pot's heating unit.
    _unit(["O\twater\nS\tliquid\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil", ["O\twater\nS\tboiling\nS\tin\t[pot]"]),
    # The reference omelette: eggs whisked in a bowl, poured into the frying pan, fried, onto a plate.
    _unit(["O\tbowl\nS\tempty", "O\tegg\nS\tcracked\nS\tin\t[bowl]", "O\twhisk"], "whisk",
          ["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[bowl]"]),
    _unit(["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[bowl]", "O\tfrying pan\nS\tempty"], "pour",
          ["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[frying pan]"]),
    _unit(["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[frying pan]", "O\tstove\nS\ton"], "fry",
          ["O\tomelette\nS\tfried\nS\tcontains\t{egg}\nS\tin\t[frying pan]"]),
    _unit(["O\tomelette\nS\tfried\nS\tcontains\t{egg}\nS\tin\t[frying pan]", "O\tplate\nS\tempty"], "pick-and-place",
          ["O\tomelette\nS\tfried\nS\tcontains\t{egg}\nS\tin\t[plate]"]),
    _unit(["O\tbowl\nS\tempty", "O\tegg\nS\tuncracked"], "crack",
          ["O\tbowl\nS\tcontains\t{egg white and yolk}", "O\tegg\nS\tcracked\nS\tin\t[bowl]"]),
    _unit(["O\ttomato\nS\twhole\nS\tin\t[cutting board]", "O\tknife"], "chop", ["O\ttomato\nS\tchopped\nS\tin\t[cutting board]"]),
    _unit(["O\tbroth\nS\tliquid"], "pour", ["O\tbroth\nS\tliquid\nS\tin\t[bowl]"]),
    _unit(["O\tonion\nS\twhole\nS\tin\t[cutting board]"], "pick-and-place", ["O\tonion\nS\twhole\nS\tin\t[bowl]"]),
    # The reference fried rice: cooked rice stirred in the frying pan.
    _unit(["O\tfrying pan\nS\tempty", "O\trice\nS\tcooked\nS\tin\t[bowl]", "O\tspoon"], "stir",
          ["O\tfried rice\nS\tmixed\nS\tcontains\t{rice}\nS\tin\t[frying pan]"]),
    # The FOON folds an omelette in its pan and simmers a soup in its pot: the defining finishes.
    _unit(["O\tomelette\nS\tfried\nS\tcontains\t{egg}\nS\tin\t[frying pan]", "O\tspatula"], "fold",
          ["O\tomelette\nS\tfolded\nS\tcontains\t{egg}\nS\tin\t[frying pan]"]),
    _unit(["O\tsoup\nS\tmixed\nS\tcontains\t{tomato}\nS\tin\t[pot]", "O\tstove\nS\ton"], "simmer",
          ["O\tsoup\nS\tsimmered\nS\tcontains\t{tomato}\nS\tin\t[pot]"]),
    # The reference pancake: a batter whisked in a bowl, poured into the frying pan, fried.
    _unit(["O\tbowl\nS\tempty", "O\tflour\nS\tpowder\nS\tin\t[bowl]", "O\twhisk"], "whisk",
          ["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[bowl]"]),
    _unit(["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[bowl]", "O\tfrying pan\nS\tempty"], "pour",
          ["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[frying pan]"]),
    _unit(["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[frying pan]", "O\tstove\nS\ton"], "fry",
          ["O\tpancake\nS\tfried\nS\tcontains\t{flour}\nS\tin\t[frying pan]"]),
]) + "\n"


KITCHEN = [
    _obj("pot", ["empty"]), _obj("bowl", ["empty"]), _obj("frying pan", ["empty"]), _obj("stove", ["on"]),
    _obj("plate", ["empty"]), _obj("ladle", []), _obj("spatula", []),
    _obj("spoon", []), _obj("whisk", []), _obj("knife", []), _obj("water", ["liquid"], "pot"),
    _obj("oil", ["liquid"]), _obj("onion", ["whole"], "cutting board"), _obj("garlic", ["minced"]),
    _obj("tomato", ["whole"], "cutting board"), _obj("broth", ["liquid"]), _obj("egg", ["uncracked"]),
    _obj("milk", ["liquid"]), _obj("butter", ["solid"]), _obj("beef", ["raw"]), _obj("cream", ["liquid"]),
    _obj("flour", ["powder"]), _obj("honey", ["liquid"]),
    _obj("rice", ["cooked"], "bowl"), _obj("carrot", ["diced"]), _obj("soy sauce", ["liquid"]),
]
SOUP = {"label": "soup", "states": ["mixed"], "ingredients": ["tomato"], "container": "bowl"}
PANCAKE = {"label": "pancake", "states": ["fried"], "ingredients": ["flour"], "container": "frying pan"}
FRIED_RICE = {"label": "fried rice", "states": ["mixed"], "ingredients": ["rice"], "container": "frying pan"}
OMELETTE = {"label": "omelette", "states": ["fried"], "ingredients": ["egg"], "container": "plate"}
TOMATO_SOUP = Recipe("s", "soup", (
    Ingredient("oil", None, 1), Ingredient("onion", "chopped", 2), Ingredient("garlic", "minced", 3),
    Ingredient("tomato", "chopped", 4), Ingredient("broth", None, 5),
), "s.json")
BEEF_SOUP = Recipe("b", "soup", (
    Ingredient("oil", None, 1), Ingredient("garlic", "minced", 2), Ingredient("onion", "chopped", 3),
    Ingredient("beef", "raw", 4), Ingredient("broth", None, 5), Ingredient("cream", None, 6),
), "b.json")
PANCAKES = Recipe("p", "cake", (
    Ingredient("flour", None, 1), Ingredient("egg", None, 2), Ingredient("milk", None, 3), Ingredient("honey", None, 4),
), "p.json", title="Pancakes")
EGG_RICE = Recipe("r", "rice", (
    Ingredient("rice", "cooked", 1), Ingredient("egg", None, 2), Ingredient("carrot", "diced", 3),
    Ingredient("soy sauce", None, 4), Ingredient("oil", None, 5),
), "r.json")
EGGS = Recipe("o", "omelette", (Ingredient("egg", None, 1), Ingredient("milk", None, 2), Ingredient("butter", None, 3)), "o.json")


@pytest.fixture(scope="module")
def adapter(tmp_path_factory):
    with composed_kb(tmp_path_factory.mktemp("order"), FOON, KITCHEN, ['pot', 'spoon', 'stove', 'knife', 'bowl', 'cutting board', 'whisk', 'frying pan', 'plate', 'ladle', 'spatula'],
                     {"soup": [SOUP], "omelette": [OMELETTE], "cake": [PANCAKE], "rice": [FRIED_RICE]}) as kb:
        yield Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")


def _entry(adapted, label: str) -> int:
    return next(n for n, s in enumerate(adapted.steps) if s.enters == label or label in s.takes)


def _heats(adapted) -> list[int]:
    return [n for n, s in enumerate(adapted.steps) if "heating" in motion_classes(s.motion)]


@pytest.mark.slow  # loads and derives a knowledge base
def test_a_soup_is_served_into_a_bowl_by_the_foons_own_unit(adapter):
    adapted = adapter.adapt(TOMATO_SOUP)
    _sound(adapter, adapted)
    last = adapted.steps[-1]
    assert (last.unit_id, last.motion) == (1, "scoop and pour")
    assert _heats(adapted)[-1] == len(adapted.steps) - 2
    assert adapted.goal.container == "bowl" and adapted.goal.label == "soup"
    assert set(adapted.goal.ingredients) == {"oil", "onion", "garlic", "tomato", "broth"}
    assert adapted.skeleton[-1] == {"step": len(adapted.steps), "role": "serve", "motion": "scoop and pour", "unit_id": 1,
                                    "vessel": "bowl", "from": "the FOON's most frequent scoop and pour of a mixture into [bowl]"}


@pytest.mark.slow
def test_an_omelette_is_served_onto_a_plate(adapter):
    adapted = adapter.adapt(EGGS)
    _sound(adapter, adapted)
    last = adapted.steps[-1]
    assert (last.unit_id, last.motion, last.outputs[0].container) == (6, "pick-and-place", "plate")
    assert last.inputs[0].container == "frying pan" and last.inputs[0].states == ("folded",)
    assert [x["role"] for x in adapted.skeleton][-3:] == ["heat", "finish", "serve"]


@pytest.mark.slow
def test_garlic_after_the_browning_and_the_cream_after_the_simmer(adapter):
    adapted = adapter.adapt(BEEF_SOUP)
    _sound(adapter, adapted)
    hot, browning, heat, simmer, warm = _heats(adapted)
    assert heat + 1 == simmer and adapted.steps[simmer].motion == "simmer"
    oil, garlic, onion, beef, broth, cream = (_entry(adapted, x) for x in ("oil", "garlic", "onion", "beef", "broth", "cream"))
    assert oil < hot < onion < beef < browning < garlic < broth < simmer < cream < warm == len(adapted.steps) - 2
    assert set(adapted.steps[browning].inputs[0].ingredients) == {"oil", "onion", "beef"}
    assert "cream" not in adapted.steps[simmer].inputs[0].ingredients
    assert [x["role"] for x in adapted.skeleton] == ["first heat", "browning", "heat", "finish", "warm", "serve"]
    assert adapted.steps[warm].changes[0].endswith("; cream in after the heat, only warmed (rules/cook_term.facts' finish)")
    assert adapted.goal.container == "bowl" and set(adapted.goal.ingredients) == {"oil", "garlic", "onion", "beef", "broth", "cream"}


@pytest.mark.slow
def test_the_honey_goes_over_the_pancakes_served(adapter):
    adapted = adapter.adapt(PANCAKES)
    _sound(adapter, adapted)
    (heat,) = _heats(adapted)
    honey = adapted.steps[-1]
    assert honey.enters == "honey" and honey.outputs[0].container == "plate"
    assert honey.inputs[1].container == "plate" and "honey" not in honey.inputs[1].ingredients
    assert honey.changes[0].endswith("; a topping over the cake served, never in it before the heat (rules/cook_term.facts' topping)")
    assert adapted.steps[-2].motion == "pick-and-place" and adapted.steps[-2].outputs[0].container == "plate"
    assert "honey" not in adapted.steps[heat].outputs[0].ingredients
    assert [x["role"] for x in adapted.skeleton][-2:] == ["heat", "serve"]  # no flip in this FOON
    assert adapted.goal.container == "plate" and set(adapted.goal.ingredients) == {"flour", "egg", "milk", "honey"}


@pytest.mark.slow
def test_the_egg_scrambled_first_and_the_carrot_cooked_before_the_sauce_and_the_rice(adapter):
    adapted = adapter.adapt(EGG_RICE)
    _sound(adapter, adapted)
    hot, scramble, fry, heat = _heats(adapted)
    oil, egg, carrot, soy, rice = (_entry(adapted, x) for x in ("oil", "egg", "carrot", "soy sauce", "rice"))
    assert oil < hot < egg < scramble < carrot < fry < soy < rice < heat
    assert adapted.steps[scramble].inputs[0].ingredients == ("oil", "egg")
    assert adapted.steps[fry].inputs[0].ingredients == ("oil", "egg", "carrot")
    assert [x["role"] for x in adapted.skeleton] == ["first heat", "scramble", "vegetables", "heat", "serve"]
    assert adapted.steps[scramble].changes[0].endswith(
        "; egg scrambled in the hot fat before the rest goes in (rules/cook_term.facts)")
    assert adapted.steps[fry].changes[0].endswith("; carrot cooked before the sauces and the staple go in (rules/cook_term.facts)")


@pytest.mark.slow
def test_the_omelette_is_folded_and_the_soup_simmered_after_the_heat(adapter):
    adapted = adapter.adapt(EGGS)
    heat = _heats(adapted)[-1]
    fold = adapted.steps[heat + 1]
    assert (fold.unit_id, fold.motion, fold.outputs[0].container, fold.outputs[0].states) == (12, "fold", "frying pan", ("folded",))
    assert [i.label for i in fold.inputs] == ["omelette", "spatula"]
    assert adapted.skeleton[-2]["from"] == "the FOON's fold of omelette in [frying pan]: the dish's defining finish (rules/cook_term.facts)"
    soup = adapter.adapt(TOMATO_SOUP)
    _sound(adapter, soup)
    simmer = soup.steps[-2]
    assert (simmer.unit_id, simmer.motion, simmer.outputs[0].states) == (13, "simmer", ("simmered",))
    assert soup.steps[-3].motion == "boil" and [x["role"] for x in soup.skeleton][-3:] == ["heat", "finish", "serve"]
