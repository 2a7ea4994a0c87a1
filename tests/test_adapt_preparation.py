"""Issue 44, item 1: each listed ingredient gets its preparation before it enters. An egg in its
shell is cracked first, by the FOON's own cracking unit (the motions that crack are
rules/cook_term.facts' class ``cracking``), and the entry step takes the cracked egg. On a
hand-made knowledge base."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from foonkb.loader.model import FoonObject as O
from foonkb.loader.recipes import Ingredient, Recipe

import foonkb
from foonkb.adapt import Adapter, cook_terms
from foonkb.adapt_measures import measure_trees
from foonkb.plan import Planner
from foonkb.validate import kitchen_from_database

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
    return kb, Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con))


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
    unit runs first; the stir takes the cracked egg in [bowl], never the egg in its shell."""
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
