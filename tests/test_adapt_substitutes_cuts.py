"""Issue 44: substitutes and cuts a cook would accept, in the composed design (``adapt --design
skeleton``). On hand-made knowledge bases:

1. a substitute a cook rejects is refused by rules/cook.dl's ``rejected_substitute``: chocolate chip
   for the chip of a salad (a savoury dish type), relish for the flavoring of a cake (a sweet one),
   cooked pasta for uncooked spaghetti; a form of the ingredient's own label whose state does not
   fit the listed one (the kitchen's watermelon juice for diced watermelon) gives way to one that
   fits, where one is offered;
2. a cut cloned from another food's cutting unit comes from a food of the same kind (WordNet,
   queries/adapt/food_kinds.sql) by a motion that makes that cut (rules/cook.dl's ``clone_source``,
   ``cut motion`` in rules/cook_term.facts), and the step's reason says both; a cooked food is
   never cut by a unit that cuts its food raw.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from foonkb.loader.recipes import Ingredient, Recipe

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.measures import measure_trees, substitute_rejections
from foonkb.adapt.model import Mapping
from foonkb.foon.model import FoonObject as O
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database


def _unit(inputs: list[str], motion: str, outputs: list[str]) -> str:
    return "\n".join([*inputs, f"M\t{motion}", *outputs, "//"])


def _obj(label: str, states: list[str], container: str | None = None) -> dict:
    return {"label": label, "states": states, "ingredients": [], "container": container}


def _kb(folder: Path, foon: str, kitchen: list[dict], utensils: str, categories: dict):
    (folder / "recipe.txt").write_text(foon)
    (folder / "kitchen.json").write_text(json.dumps(kitchen))
    (folder / "utensils.txt").write_text(utensils)
    (folder / "recipe_category.json").write_text(json.dumps(categories))
    (folder / "default_ingredients.txt").write_text("")
    kb = foonkb.connect(folder / "kb.duckdb")
    kb.load(folder)
    kb.derive()
    return kb


def _mapping(adapted, label: str) -> Mapping:
    (m,) = [m for m in adapted.mappings if m.ingredient.object == label]
    return m


# ---- 1. substitutes ----------------------------------------------------------------------------


def test_the_rules_reject_a_sweet_chip_in_a_salad_relish_in_a_cake_and_cooked_for_uncooked():
    candidates = [
        ("salad", "chip", "pieces", "chocolate chip", ("pieces",), ()),  # 0: sweet in a savoury dish
        ("cake", "chip", "pieces", "chocolate chip", ("pieces",), ()),  # 1: a cake's chip is chocolate
        ("cake", "flavoring", "juice", "relish", ("sauce",), ()),  # 2: savoury in a sweet dish
        ("bread", "flavoring", "juice", "relish", ("sauce",), ()),  # 3: bread is no sweet dish type
        ("cake", "flavoring", "juice", "garlic", ("minced",), ()),  # 4: garlic is savoury too
        ("noodle", "spaghetti", "uncooked", "pasta", ("cooked",), ()),  # 5: cooked for uncooked
        ("noodle", "spaghetti", "uncooked", "penne", ("uncooked",), ()),  # 6: as listed
        ("salad", "garlic", "sliced", "garlic", ("fried",), ()),  # 7: cooked for cut (its own label)
        ("drinks", "watermelon", "diced", "watermelon", ("juice",), ()),  # 8: reduced for cut (its own label)
    ]
    assert substitute_rejections(candidates) == {
        0: ("sweet in a savoury dish",),
        2: ("savoury in a sweet dish",),
        4: ("savoury in a sweet dish",),
        5: ("cooked for uncooked",),
        7: ("cooked for cut",),
        8: ("reduced for cut",),
    }


SUB_FOON = "//\n" + "\n".join([
    _unit(["O\tbowl\nS\tempty", "O\tlettuce\nS\tchopped", "O\tspoon"], "toss",
          ["O\tsalad\nS\tmixed\nS\tcontains\t{lettuce}\nS\tin\t[bowl]"]),
    _unit(["O\tmixing bowl\nS\tempty", "O\tflour\nS\tpowder", "O\tspoon"], "stir",
          ["O\tbatter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[mixing bowl]"]),
    _unit(["O\tbatter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[mixing bowl]", "O\toven\nS\ton"], "bake",
          ["O\tcake\nS\tbaked\nS\tcontains\t{flour}\nS\tin\t[mixing bowl]"]),
    _unit(["O\tpot\nS\tempty", "O\tnoodle\nS\tuncooked", "O\tstove\nS\ton"], "boil",
          ["O\tnoodle dish\nS\tboiled\nS\tcontains\t{noodle}\nS\tin\t[pot]"]),
    _unit(["O\tblender\nS\tempty", "O\tbanana\nS\tpeeled"], "blend",
          ["O\tsmoothie\nS\tblended\nS\tcontains\t{banana}\nS\tin\t[blender]"]),
    # The FOON chops a whole watermelon (and never dices one).
    _unit(["O\twatermelon\nS\twhole\nS\tin\t[cutting board]", "O\tknife"], "chop",
          ["O\twatermelon\nS\tchopped\nS\tin\t[cutting board]"]),
    # And moves a food into a bowl as it is (units are numbered from 0); the kitchen's other food
    # is what these units take.
    _unit(["O\tbanana\nS\tpeeled"], "pick-and-place", ["O\tbanana\nS\tpeeled\nS\tin\t[bowl]"]),
    *(_unit([f"O\t{label}\nS\t{state}" + (f"\nS\tin\t[{inside}]" if inside else "")], "pick-and-place",
            [f"O\t{label}\nS\t{state}\nS\tin\t[plate]"])
      for label, state, inside in (("chocolate chip", "pieces", None), ("relish", "sauce", None), ("pasta", "cooked", "bowl"),
                                   ("watermelon", "juice", "blender"), ("lemon", "juice", "bowl"))),
]) + "\n"
SUB_KITCHEN = [
    _obj("bowl", ["empty"]), _obj("lettuce", ["chopped"]), _obj("spoon", []), _obj("mixing bowl", ["empty"]),
    _obj("flour", ["powder"]), _obj("oven", ["on"]), _obj("pot", ["empty"]), _obj("noodle", ["uncooked"]),
    _obj("stove", ["on"]), _obj("blender", ["empty"]), _obj("banana", ["peeled"]), _obj("knife", []),
    _obj("chocolate chip", ["pieces"]), _obj("relish", ["sauce"]), _obj("pasta", ["cooked"], "bowl"),
    _obj("watermelon", ["juice"], "blender"),
    _obj("watermelon", ["whole"], "cutting board"), _obj("lemon", ["juice"], "bowl"),
]
SUB_CATEGORIES = {
    "salad": [{"label": "salad", "states": ["mixed"], "ingredients": ["lettuce"], "container": "bowl"}],
    "cake": [{"label": "cake", "states": ["baked"], "ingredients": ["flour"], "container": "mixing bowl"}],
    "noodle": [{"label": "noodle dish", "states": ["boiled"], "ingredients": ["noodle"], "container": "pot"}],
    "drinks": [{"label": "smoothie", "states": ["blended"], "ingredients": ["banana"], "container": "blender"}],
}
SUB_RECIPES = [
    Recipe("salsa salad", "salad", (Ingredient("lettuce", "chopped", 1), Ingredient("chip", "pieces", 2)), "s.json"),
    Recipe("cake", "cake", (Ingredient("flour", "powder", 1), Ingredient("flavoring", "juice", 2)), "c.json"),
    Recipe("spaghetti", "noodle", (Ingredient("spaghetti", "uncooked", 1),), "n.json"),
    Recipe("melon drink", "drinks", (Ingredient("banana", "peeled", 1), Ingredient("watermelon", "diced", 2),
                                     Ingredient("lemon", "sliced", 3)), "d.json"),
]


@pytest.fixture(scope="module")
def substituted(tmp_path_factory):
    kb = _kb(tmp_path_factory.mktemp("substitutes"), SUB_FOON, SUB_KITCHEN,
             "bowl\nspoon\nmixing bowl\noven\npot\nstove\nblender\nknife\ncutting board\n", SUB_CATEGORIES)
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")
    yield adapter, {a.recipe.id: a for a in adapter.adapt_many(SUB_RECIPES)}
    kb.close()


@pytest.mark.slow  # loads and derives a knowledge base
def test_no_chocolate_chip_goes_into_a_salad(substituted):
    _, trees = substituted
    m = _mapping(trees["salsa salad"], "chip")
    assert m.standing_label != "chocolate chip"
    assert "a cook rejects chocolate chip (pieces) for chip: sweet in a savoury dish (rules/cook.dl)" in m.note


@pytest.mark.slow
def test_no_relish_flavours_a_cake(substituted):
    _, trees = substituted
    m = _mapping(trees["cake"], "flavoring")
    assert m.standing_label != "relish"
    assert "a cook rejects relish (sauce) for flavoring: savoury in a sweet dish (rules/cook.dl)" in m.note


@pytest.mark.slow
def test_uncooked_spaghetti_is_never_the_kitchens_cooked_pasta(substituted):
    """The kitchen's cooked pasta is refused; its uncooked noodle, another pasta, stands in as listed."""
    adapter, trees = substituted
    m = _mapping(trees["spaghetti"], "spaghetti")
    assert m.object == O("noodle", ("uncooked",))
    assert m.reason == "noodle for spaghetti: both kinds of pasta"
    pasta = adapter.planner.ids_of([O("pasta", ("cooked",), (), "bowl"), O("pasta", ("cooked",), (), "plate")])
    refused = {i: why for (kind, label, state, i), why in adapter._rejected.items() if (kind, label, state) == ("noodle", "spaghetti", "uncooked")}
    assert refused == {i: ("cooked for uncooked",) for i in pasta.values()} and len(pasta) == 2


@pytest.mark.slow
def test_diced_watermelon_is_not_the_kitchens_juice_where_a_whole_one_is_had(substituted):
    """Its own label in a state that fits (the whole watermelon, chopped by the FOON's unit, a near
    cut) before the kitchen's juice; a lemon listed sliced, which the kitchen has only as juice,
    stays juice."""
    adapter, trees = substituted
    drink = trees["melon drink"]
    assert _mapping(drink, "watermelon").object == O("watermelon", ("whole",), (), "cutting board")
    (chop,) = [s for s in drink.steps if s.prepares == "watermelon"]
    assert (chop.unit_id, chop.motion, chop.outputs) == (5, "chop", (O("watermelon", ("chopped",), (), "cutting board"),))
    assert _mapping(drink, "lemon").object == O("lemon", ("juice",), (), "bowl")
    assert drink.replays and drink.covers
    (measured,) = measure_trees([drink], adapter.not_food, senses=adapter.senses)
    assert measured.rejected == ()
