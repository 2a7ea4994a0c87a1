"""Issue 44, item 1: each listed ingredient gets its preparation before it enters. An egg in its
shell is cracked first, by the FOON's own cracking unit (the motions that crack are
rules/cook_term.facts' class ``cracking``), and the entry step takes the cracked egg. On a
hand-made knowledge base."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from foonkb.loader.recipes import Ingredient, Recipe

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.measures import measure_trees
from foonkb.adapt.model import cook_terms
from foonkb.foon.model import FoonObject as O
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database

CAKE_FOON = """//
O\tbowl
S\tempty
O\tegg
S\tuncracked
M\tcrack
O\tbowl
S\tcontains\t{egg white and yolk}
O\tegg
S\tcracked
S\tin\t[bowl]
//
O\tflour
S\tpowder
O\tmixing bowl
S\tempty
O\tspoon
M\tstir
O\tbatter
S\tmixed
S\tcontains\t{flour}
S\tin\t[mixing bowl]
//
O\tbatter
S\tmixed
S\tcontains\t{flour}
S\tin\t[mixing bowl]
O\toven
S\ton
M\tbake
O\tcake
S\tbaked
S\tcontains\t{flour}
S\tin\t[mixing bowl]
//
O\tegg
S\tuncracked
M\tcrack
O\tegg
S\tcracked
//
"""
CAKE_KITCHEN = [
    {"label": "egg", "states": ["uncracked"], "ingredients": [], "container": None},
    {"label": "flour", "states": ["powder"], "ingredients": [], "container": None},
    {"label": "bowl", "states": ["empty"], "ingredients": [], "container": None},
    {"label": "mixing bowl", "states": ["empty"], "ingredients": [], "container": None},
    {"label": "spoon", "states": [], "ingredients": [], "container": None},
    {"label": "oven", "states": ["on"], "ingredients": [], "container": None},
]
CAKE = {"label": "cake", "states": ["baked"], "ingredients": ["flour"], "container": "mixing bowl"}


def _adapter(folder: Path, foon: str, kitchen: list[dict], utensils: str, categories: dict):
    (folder / "recipe.txt").write_text(foon)
    (folder / "kitchen.json").write_text(json.dumps(kitchen))
    (folder / "utensils.txt").write_text(utensils)
    (folder / "recipe_category.json").write_text(json.dumps(categories))
    (folder / "default_ingredients.txt").write_text("")
    kb = foonkb.connect(folder / "kb.duckdb")
    kb.load(folder)
    kb.derive()
    return kb, Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="edit")


@pytest.fixture(scope="module")
def cake_adapter(tmp_path_factory):
    kb, adapter = _adapter(
        tmp_path_factory.mktemp("cake"), CAKE_FOON, CAKE_KITCHEN, "bowl\nmixing bowl\nspoon\noven\n", {"cake": [CAKE]}
    )
    yield adapter
    kb.close()


def test_the_motions_that_crack_are_data():
    assert {t for kind, t, c in cook_terms() if kind == "motion" and c == "cracking"} == {"crack", "break"}


@pytest.mark.slow  # loads and derives a knowledge base
def test_an_egg_is_cracked_before_it_enters(cake_adapter):
    """The cake's tree has no egg: the kitchen's egg (uncracked) is added, and the FOON's crack
    unit runs first; the stir takes the cracked egg in [bowl], never the egg in its shell. Of the
    two crack units, the one cracking it into a bowl, not the one leaving it loose."""
    recipe = Recipe("r", "cake", (Ingredient("flour", None, 1), Ingredient("egg", None, 2)), "r.json")
    adapted = cake_adapter.adapt(recipe)
    assert adapted.replays and adapted.covers
    motions = [s.motion for s in adapted.steps]
    assert motions == ["crack", "stir", "bake"]
    crack, stir, _ = adapted.steps
    assert crack.change == "added" and crack.inputs == (O("bowl", ("empty",)), O("egg", ("uncracked",)))
    assert crack.changes == ("cracks egg (uncracked) before it enters, as unit 0 of the FOON does",)
    assert O("egg", ("cracked",), (), "bowl") in stir.inputs and O("egg", ("uncracked",)) not in stir.inputs
    assert "egg" in adapted.goal.ingredients
    (m,) = measure_trees([adapted], cake_adapter.not_food)
    assert m.uncracked == () and m.not_reaching == ()
    ingredients = {i["object"]: i for i in adapted.to_json()["ingredients"]}
    assert ingredients["egg"]["preparation"] == [1] and ingredients["flour"]["preparation"] == []


SALAD_FOON = """//
O\tlettuce
S\twhole
S\tin\t[cutting board]
O\tknife
M\tchop
O\tlettuce
S\tchopped
S\tin\t[cutting board]
//
O\ttomato
S\twhole
S\tin\t[cutting board]
O\tknife
M\tchop
O\ttomato
S\tchopped
S\tin\t[cutting board]
//
O\tonion
S\twhole
S\tin\t[cutting board]
O\tknife
M\tdice
O\tonion
S\tdiced
S\tin\t[cutting board]
//
O\tlettuce
S\tchopped
S\tin\t[cutting board]
O\tbowl
S\tempty
O\tspoon
M\ttoss
O\tsalad
S\tmixed
S\tcontains\t{lettuce}
S\tin\t[bowl]
//
"""
SALAD_KITCHEN = [
    {"label": "lettuce", "states": ["whole"], "ingredients": [], "container": "cutting board"},
    {"label": "tomato", "states": ["whole"], "ingredients": [], "container": None},
    {"label": "tomato", "states": ["whole"], "ingredients": [], "container": "cutting board"},
    {"label": "onion", "states": ["whole"], "ingredients": [], "container": None},
    {"label": "onion", "states": ["whole"], "ingredients": [], "container": "cutting board"},
    {"label": "knife", "states": [], "ingredients": [], "container": None},
    {"label": "bowl", "states": ["empty"], "ingredients": [], "container": None},
    {"label": "spoon", "states": [], "ingredients": [], "container": None},
]
SALAD = {"label": "salad", "states": ["mixed"], "ingredients": ["lettuce"], "container": "bowl"}


@pytest.fixture(scope="module")
def salad_adapter(tmp_path_factory):
    """One step at most for an added ingredient (max_added_steps 1; 0 would allow no cutting at
    all): the FOON chops a tomato in one step, and only dices an onion (a near cut)."""
    kb, adapter = _adapter(
        tmp_path_factory.mktemp("salad"), SALAD_FOON, SALAD_KITCHEN, "bowl\nknife\nspoon\ncutting board\n", {"salad": [SALAD]}
    )
    adapter.max_added_steps = 1
    yield adapter
    kb.close()


@pytest.mark.slow  # loads and derives a knowledge base
def test_a_tomato_listed_chopped_gets_its_chop_step(salad_adapter):
    recipe = Recipe("r", "salad", (Ingredient("lettuce", "chopped", 1), Ingredient("tomato", "chopped", 2)), "r.json")
    adapted = salad_adapter.adapt(recipe)
    assert adapted.replays and adapted.covers
    chop = adapted.steps[0]
    assert (chop.motion, chop.change, chop.outputs) == ("chop", "added", (O("tomato", ("chopped",), (), "cutting board"),))
    (toss,) = [s for s in adapted.steps if s.motion == "toss"]
    assert O("tomato", ("chopped",), (), "cutting board") in toss.inputs
    (m,) = measure_trees([adapted], salad_adapter.not_food)
    assert m.whole == () and m.not_reaching == ()
    ingredients = {i["object"]: i for i in adapted.to_json()["ingredients"]}
    # Made chopped by the FOON's own chop as the ingredient's form (one step, within the bound): its
    # `form` says so; `preparation` lists only steps added to prepare what the kitchen gave.
    assert (ingredients["tomato"]["form"], ingredients["tomato"]["preparation"]) == ("made in 1 steps", [])


@pytest.mark.slow  # loads and derives a knowledge base
def test_a_near_cut_is_said_so(salad_adapter):
    """The FOON only dices an onion: an onion listed chopped is diced, and the step says why."""
    recipe = Recipe("r", "salad", (Ingredient("lettuce", "chopped", 1), Ingredient("onion", "chopped", 2)), "r.json")
    adapted = salad_adapter.adapt(recipe)
    assert adapted.replays and adapted.covers
    (dice,) = [s for s in adapted.steps if s.motion == "dice"]
    assert dice.change == "added" and dice.outputs == (O("onion", ("diced",), (), "cutting board"),)
    assert dice.changes == ((
        "cuts onion (whole) in [cutting board] into onion (diced) in [cutting board] before it enters, as unit 2 of the FOON "
        "does (diced for the listed chopped, a near cut: no unit of the FOON makes it chopped)"
    ),)
    (m,) = measure_trees([adapted], salad_adapter.not_food)
    assert m.whole == ()


def test_the_near_cuts_are_data():
    near = [(t, c) for kind, t, c in cook_terms() if kind == "near cut"]
    assert near[0] == ("chopped", "diced") and ("grated", "shredded") in near
