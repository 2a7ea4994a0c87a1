"""Issue 44, item 3: substitutes by sense and role. rules/cook.dl's rejected_substitute, over the
classes of rules/cook_term.facts, rejects a nut for another nut, sweet for savoury (and the
reverse), a sweet food in a savoury dish, a WordNet sense the dish type does not fit (cocoa the
beverage in a cake) and a ground food for a cut one; `adapt` refuses those candidates, prefers the
kitchen's label of the ingredient's own name and a form word (cocoa powder) to a synonym, and
takes green onion and scallion as one food. On a hand-made knowledge base."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from foonkb.loader.recipes import Ingredient, Recipe

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.measures import (
    measure_trees,
    report_lines,
    substitute_rejections,
    summarise,
)
from foonkb.adapt.model import (
    ADDED,
    SUBSTITUTE,
    Adaptation,
    AdaptedStep,
    Mapping,
    cook_terms,
)
from foonkb.foon.model import FoonObject as O
from foonkb.plan.planner import Planner
from foonkb.plan.replay import Replay, kitchen_from_database


def test_the_classes_are_data():
    terms = cook_terms()
    assert ("allergen", "peanut", "nut") in terms and ("allergen", "nut", "nut") not in terms  # "nut" is any nut
    assert ("flavour", "cinnamon", "sweet") in terms and ("flavour", "seasoning", "savoury") in terms
    assert ("sense", "beverage", "drinks") in terms and ("same food", "green onion", "scallion") in terms
    assert ("dish type", "soup", "savoury") in terms and ("form word", "powder", "form") in terms


def test_the_rules_reject_what_a_cook_rejects():
    candidates = [
        ("cake", "almond", "sliced", "peanut", ("dried",), ()),  # 0: another nut
        ("cake", "roasted almond", None, "pine nut", (), ()),  # 1: by their last words, both nuts
        ("soup", "seasoning", "ground", "cinnamon", ("ground",), ()),  # 2: sweet for savoury
        ("cake", "cinnamon", None, "cumin", (), ()),  # 3: savoury for sweet
        ("soup", "chip", "pieces", "chocolate chip", ("pieces",), ()),  # 4: sweet in a savoury dish
        ("cake", "cocoa", "ground", "chocolate", ("bar",), ("beverage",)),  # 5: the beverage sense in a cake
        ("drinks", "cocoa", None, "chocolate", ("bar",), ("beverage",)),  # 6: in a drink it fits
        ("salad", "bell pepper", "chopped", "pepper", ("ground",), ()),  # 7: ground for chopped
        ("cake", "nut", "chopped", "pine nut", ("toasted",), ()),  # 8: any nut: a pine nut is one
        ("cake", "chip", "pieces", "chocolate chip", ("pieces",), ()),  # 9: a cake is no savoury dish
        ("cake", "honey", None, "sugar", ("granulated",), ()),  # 10: both sweet
        ("soup", "wine", None, "white wine", (), ()),  # 11: no sense of wine is not a beverage
        ("cake", "coffee", "juice", "instant coffee", ("powder",), ("beverage",)),  # 12: listed as a drink
    ]
    rejected = substitute_rejections(candidates)
    assert rejected == {
        0: ("another nut",),
        1: ("another nut",),
        2: ("sweet for savoury", "sweet in a savoury dish"),
        3: ("savoury for sweet", "savoury in a sweet dish"),
        4: ("sweet in a savoury dish",),
        5: ("sense not of the dish",),
        7: ("reduced for cut",),
    }


def _tree(kind: str, listed: str, state: str | None, standing: O) -> Adaptation:
    ingredient = Ingredient(listed, state, 1)
    dish = O("dish", ("mixed",), (standing.label,), "bowl")
    steps = (AdaptedStep(1, "stir", (standing, O("bowl")), (dish,), "unchanged"),)
    mapping = Mapping(ingredient, SUBSTITUTE, standing, "sibling", None, True, reason=f"{standing.label} for {listed}: both kinds of x")
    return Adaptation(Recipe("r", kind, (ingredient,), "r.json"), "fewest-units", None, 1, steps, dish, (mapping,), (),
                      Replay(1, None, True, dish, True))


def test_the_cook_measures_count_rejected_substitutes():
    trees = [_tree("cake", "almond", "sliced", O("peanut", ("dried",))), _tree("cake", "honey", None, O("sugar", ("granulated",))),
             _tree("cake", "cocoa", None, O("chocolate", ("bar",)))]
    first, second, third = measure_trees(trees, frozenset({"bowl"}), senses={("cocoa", "chocolate"): ("beverage",)})
    assert first.rejected == (("almond", "peanut", "another nut"),)
    assert second.rejected == () and second.substitutes == (("honey", "sugar", "sugar for honey: both kinds of x"),)
    assert third.rejected == (("cocoa", "chocolate", "sense not of the dish"),)
    s = summarise([first, second, third])
    assert (s.rejected, s.rejected_uses) == (2, 2)
    (line,) = [x for x in report_lines([first, second, third]) if x.startswith("rejected substitutes")]
    assert line == ("rejected substitutes (rules/cook.dl rejected_substitute): 2 of 3 (66.7%), 2 uses (target 0): "
                    "almond -> peanut (another nut) 1, cocoa -> chocolate (sense not of the dish) 1")


CAKE_FOON = """//
O\tflour
S\tpowder
O\tchocolate
S\tbar
O\tmixing bowl
S\tempty
O\tspoon
M\tstir
O\tbatter
S\tmixed
S\tcontains\t{flour, chocolate}
S\tin\t[mixing bowl]
//
O\tbatter
S\tmixed
S\tcontains\t{flour, chocolate}
S\tin\t[mixing bowl]
O\toven
S\ton
M\tbake
O\tcake
S\tbaked
S\tcontains\t{flour, chocolate}
S\tin\t[mixing bowl]
//
O\tcocoa powder
S\tpowder
O\tpeanut
S\tdried
O\tscallion
S\twhole
O\tmixing bowl
S\tempty
M\tmix
O\tsnack
S\tmixed
S\tcontains\t{cocoa powder, peanut, scallion}
S\tin\t[mixing bowl]
//
"""
KITCHEN = [
    {"label": label, "states": states, "ingredients": [], "container": None}
    for label, states in (
        ("flour", ["powder"]), ("chocolate", ["bar"]), ("cocoa powder", ["powder"]), ("peanut", ["dried"]),
        ("scallion", ["whole"]), ("mixing bowl", ["empty"]), ("spoon", []), ("oven", ["on"]),
    )
]
CAKE = {"label": "cake", "states": ["baked"], "ingredients": ["flour", "chocolate"], "container": "mixing bowl"}


@pytest.fixture(scope="module")
def adapter(tmp_path_factory):
    folder: Path = tmp_path_factory.mktemp("substitutes")
    (folder / "recipe.txt").write_text(CAKE_FOON)
    (folder / "kitchen.json").write_text(json.dumps(KITCHEN))
    (folder / "utensils.txt").write_text("mixing bowl\nspoon\noven\n")
    (folder / "recipe_category.json").write_text(json.dumps({"cake": [CAKE]}))
    (folder / "default_ingredients.txt").write_text("")
    kb = foonkb.connect(folder / "kb.duckdb")
    kb.load(folder)
    kb.derive()
    # Substitutes are chosen before either design builds its tree; this one-unit knowledge base
    # has no vessel line for the skeleton design (it refuses: no unit that moves food in a vessel).
    yield Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="edit")
    kb.close()


def _mapping(adapted: Adaptation, label: str) -> Mapping:
    (m,) = [m for m in adapted.mappings if m.ingredient.object == label]
    return m


@pytest.mark.slow  # loads and derives a knowledge base
def test_cocoa_in_a_cake_is_the_kitchens_cocoa_powder_not_the_beverage(adapter):
    """The tree's chocolate is kin to cocoa only through the beverage cocoa (WordNet's first sense):
    refused in a cake; the kitchen's cocoa powder, cocoa's own name and a form word, stands for it."""
    recipe = Recipe("r", "cake", (Ingredient("flour", "powder", 1), Ingredient("cocoa", "ground", 2)), "r.json")
    adapted = adapter.adapt(recipe)
    assert adapter.senses[("cocoa", "chocolate")] == ("beverage",)
    m = _mapping(adapted, "cocoa")
    assert (m.how, m.match, m.standing_label) == (SUBSTITUTE, "named", "cocoa powder")
    assert m.reason == "cocoa powder for cocoa: cocoa itself, as the form its name says"
    assert adapted.replays and adapted.covers and "chocolate" in adapted.dropped
    (measured,) = measure_trees([adapted], adapter.not_food, senses=adapter.senses)
    assert measured.rejected == ()


@pytest.mark.slow  # loads and derives a knowledge base
def test_an_almond_is_never_the_kitchens_peanut(adapter):
    recipe = Recipe("r", "cake", (Ingredient("flour", "powder", 1), Ingredient("almond", "sliced", 2)), "r.json")
    adapted = adapter.adapt(recipe)
    m = _mapping(adapted, "almond")
    assert m.standing_label != "peanut" and m.how in (ADDED, "missing")
    assert "a cook rejects peanut (dried) for almond: another nut (rules/cook.dl)" in (m.note or m.reason)


@pytest.mark.slow  # loads and derives a knowledge base
def test_green_onion_is_the_kitchens_scallion_itself(adapter):
    recipe = Recipe("r", "cake", (Ingredient("flour", "powder", 1), Ingredient("green onion", None, 2)), "r.json")
    adapted = adapter.adapt(recipe)
    m = _mapping(adapted, "green onion")
    assert (m.how, m.match, m.standing_label) == (ADDED, "same", "scallion")
    assert m.reason == "scallion for green onion: one food (rules/cook_term.facts: same food)"
    assert adapted.covers_as_listed  # one food: as listed, no substitute
    (measured,) = measure_trees([adapted], adapter.not_food)
    assert measured.substitutes == ()


@pytest.mark.slow  # loads and derives a knowledge base
def test_an_object_and_state_read_in_either_order_are_one_label(adapter):
    """Recipe1M splits "bean sprouts" into sprout (bean): the two read as one label, either way round,
    find the kitchen's own food (here: "cocoa powder" from powder (cocoa)), no substitute."""
    recipe = Recipe("r", "cake", (Ingredient("flour", "powder", 1), Ingredient("powder", "cocoa", 2)), "r.json")
    m = _mapping(adapter.adapt(recipe), "powder")
    assert (m.how, m.match, m.standing_label) == (ADDED, "compound", "cocoa powder")
