"""Issue 44, the cook's round 1, defect 1: a composed tree (``adapt --design skeleton``,
foonkb/adapt/compose.py) cooks the dish by its own method and in its own vessel, not by the FOON's
most frequent heating unit for some vessel. On a hand-made knowledge base:

- a cake's melted butter goes into the batter, never heated first in the cake pan on the stove
  (staging is for a dish cooked on the stove, never a batter baked: ``dish type ... baked``);
- penne, a staple (``food penne staple``), is cooked in water in its own pot before it joins the
  sauce, never poured raw into the sauce, and drained by the FOON's unit that drains it (a
  strainer), else said not to be;
- pancakes, whose reference is the FOON's pancake batter (no heat), are poured into the pan, flipped
  and cooked there by the FOON's own units that go on from that batter
  (queries/adapt/forward_dish.sql), never baked in a tray by its most frequent heating unit;
- egg fried rice (a title word ``fried``) is fried in the kitchen's frying pan (``place ... frying
  vessel``), never in the reference's pot.
"""

from __future__ import annotations

import pytest
from adapt_kb import composed_kb
from adapt_kb import foon_unit as _unit
from adapt_kb import kitchen_item as _obj
from foonkb.loader.recipes import Ingredient, Recipe

from foonkb.adapt.adapt import Adapter
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database

FOON = "//\n" + "\n".join([
    # The reference cake: flour and egg mixed in a bowl, poured into the pan, baked there.
    _unit(["O\tbowl\nS\tempty", "O\tflour\nS\tpowder", "O\twhisk"], "mix",
          ["O\tcake batter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[bowl]"]),
    _unit(["O\tcake batter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[bowl]", "O\tpan\nS\tempty"], "pour",
          ["O\tcake batter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[pan]"]),
    _unit(["O\tcake batter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[pan]", "O\toven\nS\ton"], "bake",
          ["O\tchocolate cake\nS\tbaked\nS\tcontains\t{flour}\nS\tin\t[pan]"]),
    # The FOON heats oil in a pan on the stove: the pan's heating unit.
    _unit(["O\toil\nS\tliquid\nS\tin\t[pan]", "O\tstove\nS\ton"], "heat", ["O\toil\nS\thot\nS\tin\t[pan]"]),
    # The reference noodle dish: tomato sauce stirred in the pot and cooked there.
    _unit(["O\tpot\nS\tempty", "O\ttomato sauce\nS\tliquid", "O\tspoon"], "stir",
          ["O\tsauce\nS\tmixed\nS\tcontains\t{tomato sauce}\nS\tin\t[pot]"]),
    _unit(["O\tsauce\nS\tmixed\nS\tcontains\t{tomato sauce}\nS\tin\t[pot]", "O\tstove\nS\ton"], "cook",
          ["O\tpasta sauce\nS\tcooked\nS\tcontains\t{tomato sauce}\nS\tin\t[pot]"]),
    # The FOON boils noodles in a pot of water: a staple's unit.
    _unit(["O\tnoodle\nS\tuncooked\nS\tin\t[pot]", "O\twater\nS\tliquid\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil",
          ["O\tnoodle\nS\tboiled\nS\tin\t[pot]"]),
    # The reference pancakes: a batter mixed in a bowl, which the FOON goes on to pour into the pan,
    # flip and cook there; and the FOON bakes a muffin batter in a baking tray (its only oven unit).
    _unit(["O\tbowl\nS\tempty", "O\tflour\nS\tpowder", "O\tmilk\nS\tliquid", "O\twhisk"], "whisk",
          ["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour,milk}\nS\tin\t[bowl]"]),
    _unit(["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour,milk}\nS\tin\t[bowl]", "O\tpan\nS\tempty"], "pour",
          ["O\tpancake batter\nS\tcontains\t{flour,milk}\nS\tin\t[pan]"]),
    _unit(["O\tpancake batter\nS\tcontains\t{flour,milk}\nS\tin\t[pan]", "O\tturner"], "flip",
          ["O\tpancake\nS\tpartly cooked\nS\tcontains\t{flour,milk}\nS\tin\t[pan]"]),
    _unit(["O\tpancake\nS\tpartly cooked\nS\tcontains\t{flour,milk}\nS\tin\t[pan]", "O\tstove\nS\ton"], "cook",
          ["O\tpancake\nS\tcooked\nS\tcontains\t{flour,milk}\nS\tin\t[pan]"]),
    _unit(["O\tmuffin batter\nS\tmixed\nS\tin\t[baking tray]", "O\toven\nS\ton"], "bake",
          ["O\tmuffin\nS\tbaked\nS\tin\t[baking tray]"]),
    # The reference rice dish: cooked rice stirred and cooked in a pot.
    _unit(["O\tpot\nS\tempty", "O\trice\nS\tcooked", "O\tspoon"], "cook and stir",
          ["O\tgarlic rice\nS\tcooked\nS\tcontains\t{rice}\nS\tin\t[pot]"]),
    # The FOON fries an egg in a frying pan: the frying pan's heating unit.
    _unit(["O\tegg\nS\tcracked\nS\tin\t[frying pan]", "O\tstove\nS\ton"], "fry",
          ["O\tegg\nS\tfried\nS\tin\t[frying pan]"]),
    # The FOON drains boiled noodles into a strainer (unit 14).
    _unit(["O\tnoodle\nS\tboiled\nS\tin\t[pot]", "O\tstrainer"], "pour", ["O\tnoodle\nS\tboiled\nS\tin\t[strainer]"]),
    _unit(["O\tegg\nS\tuncracked", "O\tbowl\nS\tempty"], "crack",
          ["O\tbowl\nS\tcontains\t{egg white and yolk}", "O\tegg\nS\tcracked\nS\tin\t[bowl]"]),
]) + "\n"


KITCHEN = [
    _obj("pot", ["empty"]), _obj("bowl", ["empty"]), _obj("pan", ["empty"]), _obj("stove", ["on"]),
    _obj("oven", ["on"]), _obj("spoon", []), _obj("whisk", []), _obj("water", ["liquid"], "pot"),
    _obj("flour", ["powder"]), _obj("egg", ["uncracked"]), _obj("milk", ["liquid"]),
    _obj("butter", ["melted"]), _obj("oil", ["liquid"]), _obj("tomato sauce", ["liquid"]),
    _obj("penne", ["uncooked"], "box"), _obj("frying pan", ["empty"]), _obj("rice", ["cooked"]),
    _obj("turner", []), _obj("strainer", []), _obj("noodle", ["uncooked"], "packet"), _obj("baking tray", ["empty"]),
]
CAKE = {"label": "chocolate cake", "states": ["baked"], "ingredients": ["flour"], "container": "pan"}
BATTER = {"label": "pancake batter", "states": ["mixed"], "ingredients": ["flour", "milk"], "container": "bowl"}
RICE = {"label": "garlic rice", "states": ["cooked"], "ingredients": ["rice"], "container": "pot"}
SAUCE = {"label": "pasta sauce", "states": ["cooked"], "ingredients": ["tomato sauce"], "container": "pot"}
CHOCOLATE_CAKE = Recipe("c", "cake", (
    Ingredient("flour", None, 1), Ingredient("egg", None, 2), Ingredient("butter", "melted", 3), Ingredient("milk", None, 4),
), "c.json", None, "Chocolate cake")
PANCAKES = Recipe("k", "cake", (
    Ingredient("flour", None, 1), Ingredient("milk", None, 2), Ingredient("egg", None, 3), Ingredient("butter", "melted", 4),
), "k.json", None, "Pancakes")
NOODLES = Recipe("n", "noodle", (Ingredient("noodle", "uncooked", 1), Ingredient("tomato sauce", None, 2)), "n.json", None,
                 "Noodles in tomato sauce")
FRIED_RICE = Recipe("r", "rice", (Ingredient("rice", "cooked", 1), Ingredient("egg", None, 2), Ingredient("oil", None, 3)),
                    "r.json", None, "Egg fried rice")
PASTA = Recipe("p", "noodle", (Ingredient("penne", "uncooked", 1), Ingredient("tomato sauce", None, 2)), "p.json", None,
               "Penne in tomato sauce")


@pytest.fixture(scope="module")
def adapter(tmp_path_factory):
    with composed_kb(tmp_path_factory.mktemp("dish_method"), FOON, KITCHEN, ['pot', 'spoon', 'stove', 'oven', 'bowl', 'whisk', 'pan', 'frying pan', 'turner', 'baking tray', 'strainer'],
                     {"cake": [CAKE, BATTER], "noodle": [SAUCE], "rice": [RICE]}) as kb:
        yield Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")


def _entry(adapted, label: str):
    return next(s for s in adapted.steps if s.enters == label or label in s.takes)


@pytest.mark.slow  # loads and derives a knowledge base
def test_a_cakes_melted_butter_goes_into_the_batter_not_heated_in_the_pan(adapter):
    adapted = adapter.adapt(CHOCOLATE_CAKE)
    assert adapted.replays and adapted.covers and adapted.unreached == ()
    assert [(x["role"], x["vessel"]) for x in adapted.skeleton] == [("combine", "bowl"), ("transfer", "pan"), ("heat", "pan")]
    butter = _entry(adapted, "butter").outputs[0]
    assert butter.container == "bowl" and "butter" in butter.ingredients
    assert [s.motion for s in adapted.steps][-3:] == ["mix", "pour", "bake"]


@pytest.mark.slow
def test_penne_a_staple_is_boiled_in_its_own_pot_before_it_joins_the_sauce(adapter):
    adapted = adapter.adapt(PASTA)
    assert adapted.replays and adapted.covers and adapted.unreached == ()
    boil = next(s for s in adapted.steps if s.prepares == "penne")
    assert (boil.unit_id, boil.motion) == (6, "boil")
    assert [(o.label, o.states, o.container) for o in boil.outputs] == [("penne", ("boiled",), "pot")]
    assert {i.label for i in boil.inputs} >= {"penne", "water"}
    joins = _entry(adapted, "penne")
    assert joins.inputs[0].states == ("boiled",)
    assert "from its own pot, where it was cooked" in joins.changes[0]
    # Penne is cooked and drained as noodles are: both kinds of pasta in WordNet (food_kinds.sql).
    boiled, drained = (s for s in adapted.steps if s.prepares == "penne")
    assert boiled.changes == ((
        "cooks penne (uncooked) in [box] in water in its own [pot] before it joins the dish, an uncooked staple "
        "(rules/cook_term.facts): boil, as unit 6 of the FOON cooks noodle (no unit of the FOON cooks penne so; "
        "both kinds of pasta in WordNet); the pantry's water"),)
    assert drained.changes == (("drains penne (boiled) in [pot] into [strainer] before it joins the dish: pour, "
                                "as unit 14 of the FOON drains noodle (a food of its kind)"),)
    assert joins.inputs[0].container == "strainer"


@pytest.mark.slow
def test_boiled_noodles_are_drained_into_the_strainer_before_they_join_the_sauce(adapter):
    adapted = adapter.adapt(NOODLES)
    assert adapted.replays and adapted.covers and adapted.unreached == ()
    boil, drain = (s for s in adapted.steps if s.prepares == "noodle")
    assert (boil.unit_id, boil.motion, drain.unit_id, drain.motion) == (6, "boil", 14, "pour")
    assert [i.label for i in drain.inputs] == ["noodle", "strainer"]
    assert [(o.label, o.states, o.container) for o in drain.outputs] == [("noodle", ("boiled",), "strainer")]
    assert drain.changes == (("drains noodle (boiled) in [pot] into [strainer] before it joins the dish: pour, "
                              "as unit 14 of the FOON drains noodle"),)
    assert _entry(adapted, "noodle").inputs[0].container == "strainer"


@pytest.mark.slow
def test_a_fried_rice_is_fried_in_the_frying_pan_not_the_references_pot(adapter):
    adapted = adapter.adapt(FRIED_RICE)
    assert adapted.replays and adapted.covers and adapted.unreached == ()
    assert [(x["role"], x["motion"], x["vessel"]) for x in adapted.skeleton] == [
        ("first heat", "fry", "frying pan"), ("scramble", "fry", "frying pan"), ("heat", "fry", "frying pan")]
    assert adapted.skeleton[-1]["from"] == (
        "the FOON's most frequent heating unit in [frying pan], a fried dish in a frying vessel, not [pot]")
    assert {s.outputs[0].container for s in adapted.steps if s.enters} == {"frying pan"}
    assert adapted.goal.container == "frying pan"


@pytest.mark.slow
def test_pancakes_are_poured_flipped_and_cooked_in_the_pan_as_the_foon_goes_on_from_the_batter(adapter):
    adapted = adapter.adapt(PANCAKES)
    assert adapted.replays and adapted.covers and adapted.unreached == ()
    assert adapted.dish.dish.label == "pancake batter"
    assert [(x["role"], x["motion"], x["unit_id"], x["vessel"]) for x in adapted.skeleton] == [
        ("combine", "whisk", 7, "bowl"), ("transfer", "pour", 8, "pan"), ("heat", "flip", 9, "pan"), ("heat", "cook", 10, "pan")]
    assert [x["from"] for x in adapted.skeleton[1:]] == [
        "the FOON's own way on from pancake batter: into [pan]",
        "the FOON's own way on from pancake batter: pancake (partly cooked) in [pan]",
        "the FOON's own way on from pancake batter: pancake (cooked) in [pan]"]
    flip = adapted.steps[adapted.skeleton[2]["step"] - 1]
    assert [i.label for i in flip.inputs][1:] == ["turner"]
    assert [(o.states, o.container) for o in flip.outputs] == [(("partly cooked",), "pan")]
    assert (adapted.goal.states, adapted.goal.container) == (("cooked",), "pan")
    assert set(adapted.goal.ingredients) == {"flour", "milk", "egg", "butter"}
    assert not any(o.container == "baking tray" for s in adapted.steps for o in s.outputs)
