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
from foonkb.adapt.compose import Composer
from foonkb.adapt.measures import clone_sources, measure_trees, substitute_rejections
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
        ("bread", "nut", "dried", "pine nut", ("toasted",), ()),  # 9: a nut need not be cooked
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
    """The kitchen's cooked pasta is refused, and so is its uncooked noodle: a sibling that has
    kinds of its own (issue 44: any noodle would do, ramen too), so the cook brings the spaghetti
    (before that rule the noodle stood in, `noodle for spaghetti: both kinds of pasta`)."""
    adapter, trees = substituted
    m = _mapping(trees["spaghetti"], "spaghetti")
    assert (m.how, m.match, m.object) == ("added", "brought", O("spaghetti", ("uncooked",)))
    pasta = adapter.planner.ids_of([O("pasta", ("cooked",), (), "bowl"), O("pasta", ("cooked",), (), "plate")])
    noodle = adapter.planner.ids_of([O("noodle", ("uncooked",))])
    refused = {i: why for (kind, label, state, i, _title), why in adapter._rejected.items() if (kind, label, state) == ("noodle", "spaghetti", "uncooked")}
    assert refused == {
        **{i: ("a vaguer kind (the listed food is a kind of it)", "cooked for uncooked") for i in pasta.values()},
        **{i: ("a sibling that is a kind of many",) for i in noodle.values()},
    } and len(pasta) == 2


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


# ---- 2. cuts cloned from another food's unit ------------------------------------------------------

CUT_FOON = "//\n" + "\n".join([
    _unit(["O\tbowl\nS\tempty", "O\tcarrot\nS\tgrated", "O\tspoon"], "toss",
          ["O\tsalad\nS\tmixed\nS\tcontains\t{carrot}\nS\tin\t[bowl]"]),
    # Unit 1 grates gruyere, unit 2 a carrot: lettuce, a vegetable, is grated as the carrot is.
    _unit(["O\tgruyere\nS\tblock", "O\tgrater"], "grate", ["O\tgruyere\nS\tgrated\nS\tin\t[cutting board]"]),
    _unit(["O\tcarrot\nS\twhole", "O\tgrater", "O\tcutting board"], "grate", ["O\tcarrot\nS\tgrated\nS\tin\t[cutting board]"]),
    # Unit 3 "chops" an onion into slices (no motion that slices), unit 4 slices a mushroom.
    _unit(["O\tonion\nS\twhole", "O\tknife"], "chop", ["O\tonion\nS\tsliced\nS\tin\t[cutting board]"]),
    _unit(["O\tmushroom\nS\twhole", "O\tknife", "O\tcutting board"], "slice",
          ["O\tmushroom\nS\tsliced\nS\tin\t[cutting board]"]),
    # Unit 5 minces raw garlic.
    _unit(["O\tgarlic\nS\tpeeled", "O\tknife"], "mince", ["O\tgarlic\nS\tminced\nS\tin\t[cutting board]"]),
    _unit(["O\tcarrot\nS\twhole"], "pick-and-place", ["O\tcarrot\nS\twhole\nS\tin\t[bowl]"]),
    *(_unit([f"O\t{label}\nS\t{state}"], "pick-and-place", [f"O\t{label}\nS\t{state}\nS\tin\t[plate]"])
      for label, state in (("lettuce", "whole"), ("scallion", "whole"), ("ginger", "peeled"), ("cheddar", "block"),
                           ("garlic", "clove"))),
]) + "\n"
CUT_KITCHEN = [
    _obj("bowl", ["empty"]), _obj("spoon", []), _obj("grater", []), _obj("knife", []), _obj("cutting board", []),
    _obj("gruyere", ["block"]), _obj("carrot", ["whole"]), _obj("onion", ["whole"]), _obj("mushroom", ["whole"]),
    _obj("garlic", ["peeled"]), _obj("lettuce", ["whole"]), _obj("scallion", ["whole"]), _obj("ginger", ["peeled"]),
    _obj("cheddar", ["block"]), _obj("garlic", ["clove"]),
]
CUT_CATEGORIES = {"salad": [{"label": "salad", "states": ["mixed"], "ingredients": ["carrot"], "container": "bowl"}]}
SALAD = Recipe("salad", "salad", (
    Ingredient("lettuce", "shredded", 1), Ingredient("scallion", "sliced", 2), Ingredient("ginger", "minced", 3),
    Ingredient("cheddar", "grated", 4),
), "salad.json")


@pytest.fixture(scope="module")
def cut_kb(tmp_path_factory):
    kb = _kb(tmp_path_factory.mktemp("cuts"), CUT_FOON, CUT_KITCHEN, "bowl\nspoon\ngrater\nknife\ncutting board\n", CUT_CATEGORIES)
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")
    yield adapter, adapter.adapt(SALAD)
    kb.close()


def _cut(adapted, label: str):
    (step,) = [s for s in adapted.steps if s.prepares == label]
    return step


@pytest.mark.slow  # loads and derives a knowledge base
def test_lettuce_is_shredded_as_a_carrot_is_grated_not_as_gruyere(cut_kb):
    _, adapted = cut_kb
    step = _cut(adapted, "lettuce")
    assert (step.unit_id, step.motion) == (2, "grate")
    assert step.changes == ((
        "cuts lettuce (whole) into lettuce (grated) in [cutting board] before it enters: cloned from unit 2 of the FOON, "
        "lettuce in the place of carrot (no unit of the FOON cuts lettuce so; both kinds of vegetable in WordNet, and "
        "grate makes it grated); grated for the listed shredded, a near cut"),)


@pytest.mark.slow
def test_cheddar_is_grated_as_gruyere_a_cheese(cut_kb):
    _, adapted = cut_kb
    step = _cut(adapted, "cheddar")
    assert (step.unit_id, step.motion) == (1, "grate")
    assert step.changes[0].endswith("cheddar in the place of gruyere (no unit of the FOON cuts cheddar so; both kinds of "
                                    "cheese in WordNet, and grate makes it grated)")


@pytest.mark.slow
def test_a_scallion_is_sliced_by_a_unit_that_slices_not_one_that_chops(cut_kb):
    _, adapted = cut_kb
    step = _cut(adapted, "scallion")
    assert (step.unit_id, step.motion) == (4, "slice")
    assert step.changes[0].endswith("scallion in the place of mushroom (no unit of the FOON cuts scallion so; both kinds "
                                    "of vegetable in WordNet, and slice makes it sliced)")


@pytest.mark.slow
def test_ginger_is_minced_as_garlic_both_flavorers(cut_kb):
    adapter, adapted = cut_kb
    step = _cut(adapted, "ginger")
    assert (step.unit_id, step.motion) == (5, "mince")
    assert step.changes[0].endswith("ginger in the place of garlic (no unit of the FOON cuts ginger so; both kinds of "
                                    "flavorer in WordNet, and mince makes it minced)")
    assert adapted.replays and adapted.covers
    (m,) = measure_trees([adapted], adapter.not_food)
    assert m.whole == ()


@pytest.mark.slow
def test_the_clone_source_is_a_rule_over_the_units_and_wordnet(cut_kb):
    _adapter, _ = cut_kb
    units = [("grated", 1, "gruyere", "grate"), ("grated", 2, "carrot", "grate"),
             ("sliced", 3, "onion", "chop"), ("sliced", 4, "mushroom", "slice")]
    kinds = [("lettuce", "vegetable", 3), ("carrot", "vegetable", 2), ("gruyere", "cheese", 2),
             ("onion", "vegetable", 1), ("mushroom", "vegetable", 1)]
    assert clone_sources(["lettuce"], units, kinds) == {
        ("lettuce", "grated"): [(2, "carrot", "vegetable", 5)],
        ("lettuce", "sliced"): [(4, "mushroom", "vegetable", 4)],
    }


@pytest.mark.slow
def test_a_cooked_food_is_never_cut_by_a_unit_that_cuts_it_raw(cut_kb):
    """Fried garlic is not minced as raw garlic is (unit 5); raw garlic from another form is."""
    adapter, _ = cut_kb
    composer = Composer.of(adapter, [])
    assert composer.clone_cut(O("garlic", ("fried",), (), "pan"), "minced") is None
    step, made = composer.clone_cut(O("garlic", ("clove",)), "minced")
    assert (step.unit_id, made) == (5, O("garlic", ("minced",), (), "cutting board"))
    assert step.changes == (("cuts garlic (clove) into garlic (minced) in [cutting board] before it enters: by unit 5 of "
                            "the FOON, which cuts garlic so from another form, on the kitchen's"),)
