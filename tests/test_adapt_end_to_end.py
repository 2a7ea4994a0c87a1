"""Issue 44, item 4 and the vessel: an ingredient covers only if it reaches the dish, an addition
enters where the outputs carry it into the dish, and food goes into the pot on the stove, never
onto the stove. On hand-made trees and a hand-made knowledge base."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from foonkb.loader.recipes import Ingredient, Recipe

import foonkb
from foonkb.adapt.adapt import Adapter, rewrite
from foonkb.adapt.measures import measure_trees
from foonkb.adapt.model import IN_TREE, Transfer, dish_holds
from foonkb.foon.model import FoonObject as O
from foonkb.plan.planner import Planner, Step
from foonkb.plan.replay import kitchen_from_database


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_an_addition_goes_into_the_pot_on_the_stove_not_onto_the_stove():
    """The mixing step works in a pot on the stove (what it makes for the dish is the pot holding
    the onion, in [stove]): soy sauce is poured into [pot]; it was poured into [stove]."""
    utensils = frozenset({"pot", "stove", "spoon", "bottle", "bowl"})
    onion = O("onion", ("chopped",))
    pot = O("pot", ("hot",), (), "stove")
    with_onion = O("pot", ("hot",), ("onion",), "stove")
    soup = O("soup", (), ("onion",), "bowl")
    steps = [
        Step(1, "cook and stir", (pot, onion, O("spoon")), (with_onion,), 1, None, 3),
        Step(2, "pour", (with_onion, O("bowl")), (soup,), 2, None, 2),
    ]
    soy = O("soy sauce", ("liquid",), (), "bottle")
    pour = {("soy sauce", ("liquid",)): Transfer("pour", 5, 42, "pan")}
    adapted, goal = rewrite(steps, soup, [], [soy], [], utensils, transfers=pour, kitchen={pot.key, onion.key, soy.key})
    (move,) = [s for s in adapted if s.change == "added"]
    assert move.outputs == (O("soy sauce", ("liquid",), (), "pot"),)
    assert move.changes[0].startswith("puts soy sauce (liquid) in [bottle] into [pot], as 5 unit(s)")
    assert O("soy sauce", ("liquid",), (), "pot") in adapted[1].inputs and "soy sauce" in goal.ingredients
    assert not any(o.container == "stove" and o.label not in utensils for s in adapted for o in s.outputs)
    (measured,) = measure_trees([_adaptation(adapted, goal)], utensils)
    assert measured.non_vessel == ()


def _adaptation(steps, goal):
    from foonkb.adapt.model import Adaptation

    return Adaptation(Recipe("r", "soup", (), "r.json"), "fewest-units", None, len(steps), tuple(steps), goal, (), (), None)


def coffee_tree() -> tuple[list[Step], O]:
    """A drink whose line has no mixing step: coffee scooped onto a spoon, milk poured into a
    glass, the spoon's coffee sprinkled over the milk (the FOON's dalgona coffee, in small)."""
    jar = O("jar", (), ("coffee",))
    in_jar = O("coffee", ("powder",), (), "jar")
    spoon = O("spoon", (), ("coffee",))
    on_spoon = O("coffee", ("powder",), (), "spoon")
    glass = O("glass", (), ("milk",))
    milk = O("milk", ("liquid",), (), "glass")
    drink = O("drink", ("mixed",), ("coffee", "milk"), "glass")
    return [
        Step(1, "scoop", (jar, in_jar, O("spoon", ("empty",))), (spoon, on_spoon), 1, None, 3),
        Step(2, "pour", (O("glass", ("empty",)), O("milk", ("liquid",), (), "carton")), (glass, milk), 1, None, 2),
        Step(3, "sprinkle", (glass, spoon, on_spoon, milk), (drink,), 2, None, 4),
    ], drink


def test_a_vessel_holding_an_addition_carries_it_into_the_dish():
    """The banana joins the spoon of coffee at the scoop; the spoon, which before stood only for
    the coffee in it, now holds the banana too and is taken on to the sprinkle: the drink holds
    it. (It was left out there as a vessel only standing for its coffee, and the banana lost.)"""
    utensils = frozenset({"jar", "spoon", "glass", "carton"})
    steps, drink = coffee_tree()
    banana = O("banana", ("sliced",))
    adapted, goal = rewrite(steps, drink, [], [banana], [], utensils)
    assert "banana" in goal.ingredients
    assert "banana" in dish_holds(adapted, goal, utensils)
    (sprinkle,) = [s for s in adapted if s.motion == "sprinkle"]
    assert O("spoon", (), ("coffee", "banana")) in sprinkle.inputs


def test_what_the_dish_holds_end_to_end():
    """Through nested ingredient lists, a food changed, two names of one food, a mixture poured in;
    never what a step hands on to nothing."""
    nothing = frozenset({"bowl", "plate", "cup", "pot"})
    dressing = O("dressing", ("mixed",), ("oil", "vinegar"), "bowl")
    broth = O("broth", ("liquid",), ("chicken broth", "flour"), "cup")
    soup = O("soup", (), ("chicken broth", "flour", "dressing", "egg white and yolk"), "pot")
    steps = [
        (("whisk", (O("oil"), O("vinegar"), O("bowl")), (dressing,))),
        (("crack", (O("egg", ("uncracked",)), O("bowl")), (O("bowl", (), ("egg white and yolk",)), O("egg", ("cracked",), (), "bowl")))),
        (("toast", (O("bread"),), (O("toast"),))),
        (("stir", (broth, dressing, O("egg", ("cracked",), (), "bowl"), O("pot")), (soup,))),
    ]
    from foonkb.adapt.model import AdaptedStep

    adapted = [AdaptedStep(1, m, i, o, "unchanged") for m, i, o in steps]
    holds = dish_holds(adapted, soup, nothing)
    assert holds == {"soup", "chicken broth", "flour", "dressing", "oil", "vinegar", "egg white and yolk", "egg", "broth"}
    assert "bread" not in holds and "toast" not in holds


FOON_TEXT = """//
O	faucet
S	off
M	turn on
O	faucet
S	on
O	water
S	liquid
S	in	[faucet]
//
O	faucet
S	on
O	water
S	liquid
S	in	[faucet]
O	celery
S	whole
M	wash
O	celery
S	washed
//
O	pot
S	empty
O	celery
S	washed
M	pick-and-place
O	pot
S	contains	{celery}
O	celery
S	washed
S	in	[pot]
//
O	pot
S	contains	{celery}
O	celery
S	washed
S	in	[pot]
O	spoon
M	stir
O	soup
S	mixed
S	contains	{celery}
S	in	[pot]
//
O	soup
S	mixed
S	contains	{celery}
S	in	[pot]
O	stove
S	on
M	boil
O	soup
S	cooked
S	contains	{celery}
S	in	[pot]
//
"""
KITCHEN = [
    {"label": "faucet", "states": ["off"], "ingredients": [], "container": None},
    {"label": "celery", "states": ["whole"], "ingredients": [], "container": None},
    {"label": "pot", "states": ["empty"], "ingredients": [], "container": None},
    {"label": "spoon", "states": [], "ingredients": [], "container": None},
    {"label": "stove", "states": ["on"], "ingredients": [], "container": None},
]
SOUP = {"label": "soup", "states": ["cooked"], "ingredients": ["celery"], "container": "pot"}


@pytest.fixture(scope="module")
def adapter(tmp_path_factory):
    folder = tmp_path_factory.mktemp("soup")
    (folder / "soup.txt").write_text(FOON_TEXT)
    (folder / "kitchen.json").write_text(json.dumps(KITCHEN))
    (folder / "utensils.txt").write_text("faucet\npot\nspoon\nstove\n")
    (folder / "recipe_category.json").write_text(json.dumps({"soup": [SOUP]}))
    (folder / "default_ingredients.txt").write_text("")
    path = Path(folder) / "soup.duckdb"
    kb = foonkb.connect(path)
    kb.load(folder)
    kb.derive()
    yield Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="edit")
    kb.close()


@pytest.mark.slow  # loads and derives a knowledge base
def test_a_listed_ingredient_the_tree_has_off_the_dish_goes_into_the_dish(adapter):
    """The reference's water washes the celery and never reaches the soup: the recipe's water is
    added to the soup's stirring as the kitchen has it, and the tree covers (it did not cover
    before: the water only washed the celery, and coverage asked only that it appear)."""
    recipe = Recipe("r", "soup", (Ingredient("celery", None, 1), Ingredient("water", None, 2)), "r.json")
    adapted = adapter.adapt(recipe)
    assert adapted.replays and adapted.covers and adapted.unreached == ()
    water = {m.ingredient.object: m for m in adapted.mappings}["water"]
    assert water.how == IN_TREE
    assert "water" in adapted.goal.ingredients
    (stir,) = [s for s in adapted.steps if s.motion == "stir"]
    assert O("water", ("liquid",), (), "faucet") in stir.inputs
    (m,) = measure_trees([adapted], adapter.not_food)
    assert m.not_reaching == () and m.non_vessel == ()
    assert adapted.to_json()["verdict"]["not_reaching_the_dish"] == []


def test_the_adapter_and_the_bench_agree_on_what_reaches_the_dish():
    """adapt.dish_holds (the verdict) and rules/cook.dl's in_dish (the bench) on one tree: each
    listed label not held is the one not reaching."""
    from foonkb.adapt.model import Adaptation, AdaptedStep, Mapping

    utensils = frozenset({"jar", "spoon", "glass", "carton", "bowl"})
    steps, drink = coffee_tree()
    steps.append(Step(4, "pour", (O("water"), O("bowl")), (O("bowl", (), ("water",)),), 1, None, 2))
    adapted = [AdaptedStep(s.unit_id, s.motion, s.inputs, s.outputs, "unchanged") for s in steps]
    labels = ["coffee", "milk", "water", "banana"]
    listed = tuple(Ingredient(label, None, n) for n, label in enumerate(labels, 1))
    mappings = tuple(Mapping(i, IN_TREE, O(i.object), "exact", None, True) for i in listed)
    a = Adaptation(Recipe("r", "drinks", listed, "r.json"), "fewest-units", None, 4, tuple(adapted), drink, mappings, (), None)
    (m,) = measure_trees([a], utensils)
    held = dish_holds(adapted, drink, utensils)
    assert m.not_reaching == tuple(sorted(label for label in labels if label not in held)) == ("banana", "water")
