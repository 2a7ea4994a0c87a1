"""Issue 44: the cooking process of a composed tree (``adapt --design skeleton``,
foonkb/adapt/compose.py), on a hand-made knowledge base.

1. Fat and browning: raw meat (``food ... browned`` in rules/cook_term.facts) goes into the hot fat
   with the aromatics and is cooked before the liquids go in; a fried dish whose recipe lists no
   fat takes the pantry's oil, and says so.
2. One vessel: a soup's food goes straight into the pot, never mixed cold in a bowl and poured in;
   a noodle dish's food is never collected on a plate to be poured into the pot; an omelette's egg
   mix is still beaten in a bowl, and the egg cracked into that bowl is never poured into it; a
   bread (``dish type ... baked``) whose reference never heats is baked in the oven's tray.
3. A staple cooked on its own: uncooked spaghetti and rice (``food ... staple``) are cooked in water
   in their own pot by the FOON's unit that boils a staple (queries/adapt/staple_units.sql), then
   join the dish's line cooked; raw rice never goes into the wok."""

from __future__ import annotations

import pytest
from adapt_kb import assert_sound as _sound
from adapt_kb import composed_kb
from adapt_kb import foon_unit as _unit
from adapt_kb import kitchen_item as _obj
from foonkb.loader.recipes import Ingredient, Recipe

from foonkb.adapt.adapt import Adapter
from foonkb.adapt.compose import motion_classes
from foonkb.adapt.quality import measure
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database

FOON = "//\n" + "\n".join([
    # The reference soup: tomato mixed in a bowl, never heated; the FOON boils water in a pot and
    # pours a mixture from a bowl into a pot.
    _unit(["O\tbowl\nS\tempty", "O\ttomato\nS\tchopped", "O\tspoon"], "mix",
          ["O\tsoup\nS\tmixed\nS\tcontains\t{tomato}\nS\tin\t[bowl]"]),
    _unit(["O\twater\nS\tliquid\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil", ["O\twater\nS\tboiling\nS\tin\t[pot]"]),
    _unit(["O\tgravy\nS\tmixed\nS\tcontains\t{tomato}\nS\tin\t[bowl]", "O\tpot\nS\tempty"], "pour",
          ["O\tgravy\nS\tmixed\nS\tcontains\t{tomato}\nS\tin\t[pot]"]),
    # The reference noodle dish: noodle boiled in a pot, put on a plate and mixed with its sauce there.
    _unit(["O\tnoodle\nS\tuncooked\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil", ["O\tnoodle\nS\tcooked\nS\tin\t[pot]"]),
    _unit(["O\tnoodle\nS\tcooked\nS\tin\t[pot]", "O\tplate\nS\tempty"], "pick-and-place", ["O\tnoodle\nS\tcooked\nS\tin\t[plate]"]),
    _unit(["O\tnoodle\nS\tcooked\nS\tin\t[plate]", "O\tsauce\nS\tliquid", "O\tspoon"], "mix",
          ["O\tnoodle dish\nS\tmixed\nS\tcontains\t{noodle,sauce}\nS\tin\t[plate]"]),
    # The reference fried rice: cooked rice fried with an egg in a wok.
    _unit(["O\trice\nS\tcooked\nS\tin\t[bowl]", "O\twok\nS\tempty"], "pour", ["O\trice\nS\tcooked\nS\tin\t[wok]"]),
    _unit(["O\trice\nS\tcooked\nS\tin\t[wok]", "O\tegg\nS\tbeaten", "O\tspoon"], "fry",
          ["O\tfried rice\nS\tfried\nS\tcontains\t{rice,egg}\nS\tin\t[wok]"]),
    # The reference bread: flour and milk mixed in a bowl, never baked; the FOON pours a batter into
    # a baking tray and bakes it there.
    _unit(["O\tbowl\nS\tempty", "O\tflour\nS\tpowder", "O\tmilk\nS\tliquid", "O\tspoon"], "mix",
          ["O\tdough\nS\tmixed\nS\tcontains\t{flour,milk}\nS\tin\t[bowl]"]),
    _unit(["O\tbatter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[bowl]", "O\tbaking tray\nS\tempty"], "pour",
          ["O\tbatter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[baking tray]"]),
    _unit(["O\tbatter\nS\tmixed\nS\tcontains\t{flour}\nS\tin\t[baking tray]", "O\toven\nS\ton"], "bake",
          ["O\tcake\nS\tbaked\nS\tcontains\t{flour}\nS\tin\t[baking tray]"]),
    # The reference omelette: eggs cracked into a bowl, whisked, poured into the frying pan, fried.
    _unit(["O\tbowl\nS\tempty", "O\tegg\nS\tuncracked"], "crack",
          ["O\tbowl\nS\tcontains\t{egg white and yolk}", "O\tegg\nS\tcracked\nS\tin\t[bowl]"]),
    _unit(["O\tbowl\nS\tempty", "O\tegg\nS\tcracked\nS\tin\t[bowl]", "O\twhisk"], "whisk",
          ["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[bowl]"]),
    _unit(["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[bowl]", "O\tfrying pan\nS\tempty"], "pour",
          ["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[frying pan]"]),
    _unit(["O\tomelette mixture\nS\tmixed\nS\tcontains\t{egg}\nS\tin\t[frying pan]", "O\tstove\nS\ton"], "fry",
          ["O\tomelette\nS\tfried\nS\tcontains\t{egg}\nS\tin\t[frying pan]"]),
]) + "\n" + "\n".join(
    # The kitchen's food, each moved into a bowl by a unit of its own (so the FOON knows it).
    _unit([f"O\t{label}\nS\t{state}" + (f"\nS\tin\t[{at}]" if at else "")], motion, [f"O\t{label}\nS\t{state}\nS\tin\t[bowl]"])
    for label, state, at, motion in [
        ("olive oil", "liquid", "bottle", "pour"), ("vegetable oil", "liquid", "bottle", "pour"), ("onion", "chopped", "", "pick-and-place"),
        ("garlic", "minced", "", "scrape"), ("ground beef", "raw", "packet", "pick-and-place"),
        ("chicken breast", "diced", "", "pick-and-place"), ("spaghetti", "uncooked", "packet", "pick-and-place"),
        ("rice", "uncooked", "packet", "pour"), ("tomato sauce", "liquid", "", "pour"), ("soy sauce", "liquid", "bottle", "pour"),
        ("broth", "liquid", "", "pour"), ("milk", "liquid", "", "pour"), ("butter", "solid", "", "pick-and-place"),
    ]
) + "\n"


KITCHEN = [
    _obj("pot", ["empty"]), _obj("bowl", ["empty"]), _obj("plate", ["empty"]), _obj("wok", ["empty"]),
    _obj("stove", ["on"]), _obj("spoon", []), _obj("water", ["liquid"]), _obj("vegetable oil", ["liquid"], "bottle"),
    _obj("olive oil", ["liquid"], "bottle"), _obj("tomato", ["chopped"]), _obj("broth", ["liquid"]),
    _obj("onion", ["chopped"]), _obj("garlic", ["minced"]), _obj("ground beef", ["raw"], "packet"),
    _obj("chicken breast", ["diced"]), _obj("spaghetti", ["uncooked"], "packet"), _obj("rice", ["uncooked"], "packet"),
    _obj("tomato sauce", ["liquid"]), _obj("soy sauce", ["liquid"], "bottle"), _obj("sauce", ["liquid"]),
    _obj("rice", ["cooked"], "bowl"), _obj("egg", ["beaten"]), _obj("noodle", ["uncooked"], "pot"),
    _obj("baking tray", ["empty"]), _obj("oven", ["on"]), _obj("flour", ["powder"]),
    _obj("frying pan", ["empty"]), _obj("whisk", []), _obj("egg", ["uncracked"]), _obj("milk", ["liquid"]), _obj("butter", ["solid"]),
]
SOUP = {"label": "soup", "states": ["mixed"], "ingredients": ["tomato"], "container": "bowl"}
NOODLE = {"label": "noodle dish", "states": ["mixed"], "ingredients": ["noodle", "sauce"], "container": "plate"}
FRIED_RICE = {"label": "fried rice", "states": ["fried"], "ingredients": ["rice", "egg"], "container": "wok"}
BREAD = {"label": "dough", "states": ["mixed"], "ingredients": ["flour", "milk"], "container": "bowl"}
OMELETTE = {"label": "omelette", "states": ["fried"], "ingredients": ["egg"], "container": "frying pan"}

TOMATO_SOUP = Recipe("s", "soup", (Ingredient("tomato", "chopped", 1), Ingredient("broth", None, 2)), "s.json")
BOLOGNESE = Recipe("b", "noodle", (
    Ingredient("spaghetti", "uncooked", 1), Ingredient("ground beef", "raw", 2), Ingredient("onion", "chopped", 3),
    Ingredient("olive oil", None, 4), Ingredient("tomato sauce", None, 5),
), "b.json")
STIR_FRY = Recipe("f", "rice", (
    Ingredient("chicken breast", "diced", 1), Ingredient("garlic", "minced", 2), Ingredient("rice", "uncooked", 3),
    Ingredient("soy sauce", None, 4),
), "f.json")
RICE_IN_WATER = Recipe("w", "rice", (*STIR_FRY.ingredients, Ingredient("water", None, 5)), "w.json")
LOAF = Recipe("l", "bread", (Ingredient("flour", "powder", 1), Ingredient("milk", None, 2)), "l.json")
EGGS = Recipe("o", "omelette", (Ingredient("egg", "uncracked", 1), Ingredient("milk", None, 2), Ingredient("butter", None, 3)), "o.json")


@pytest.fixture(scope="module")
def adapter(tmp_path_factory):
    with composed_kb(tmp_path_factory.mktemp("cooking"), FOON, KITCHEN, ['pot', 'spoon', 'stove', 'bowl', 'plate', 'wok', 'frying pan', 'whisk', 'baking tray', 'oven'],
                     
        {"soup": [SOUP], "noodle": [NOODLE], "rice": [FRIED_RICE], "omelette": [OMELETTE], "bread": [BREAD]}) as kb:
        yield Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")


def _entry(adapted, label: str) -> int:
    return next(n for n, s in enumerate(adapted.steps) if s.enters == label)


def _heats(adapted) -> list[int]:
    return [n for n, s in enumerate(adapted.steps) if "heating" in motion_classes(s.motion) and not s.prepares]


def _line_vessels(adapted) -> set[str | None]:
    """Where the dish's line (every step but the preparations) gives its food."""
    return {o.container for s in adapted.steps if not s.prepares for o in s.outputs}


# ---- 1. fat and browning -------------------------------------------------------------------------

@pytest.mark.slow  # loads and derives a knowledge base
def test_the_raw_beef_is_browned_in_the_hot_oil_with_the_onion_before_the_sauce(adapter):
    adapted = adapter.adapt(BOLOGNESE)
    _sound(adapter, adapted)
    hot, brown, last = _heats(adapted)
    oil, onion, beef = (_entry(adapted, x) for x in ("olive oil", "onion", "ground beef"))
    assert oil < hot < onion < beef < brown < _entry(adapted, "tomato sauce") < last  # into the hot oil, browned
    assert adapted.steps[hot].inputs[0].ingredients == ("olive oil",)
    assert set(adapted.steps[brown].inputs[0].ingredients) == {"olive oil", "onion", "ground beef"}
    assert adapted.steps[brown].outputs[0].container == "pot"
    assert adapted.steps[brown].changes[0].endswith("; onion, ground beef cooked in the hot fat before the rest goes in")
    assert [x["role"] for x in adapted.skeleton] == ["first heat", "browning", "heat"]


@pytest.mark.slow
def test_a_fried_dish_with_no_fat_listed_takes_the_pantry_oil_and_says_so(adapter):
    adapted = adapter.adapt(STIR_FRY)
    _sound(adapter, adapted)
    hot, brown, last = _heats(adapted)
    oil = _entry(adapted, "vegetable oil")
    # The garlic goes in after the chicken browned (`after browning`, tests/test_adapt_order_and_finish.py).
    assert oil < hot < _entry(adapted, "chicken breast") < brown < _entry(adapted, "garlic") < _entry(adapted, "soy sauce") < last
    step = adapted.steps[oil]
    assert step.inputs[0].label == "vegetable oil" and step.outputs[0].container == "wok"
    assert step.changes[0].endswith("; the recipe lists no fat and the dish is fried: the pantry's oil (rules/cook_term.facts)")
    assert adapted.pantry == ("vegetable oil", "water")
    # Declared pantry food is no foreign food to issue 21's measure either (bench/adapt_quality.py).
    assert measure(adapted, (), adapter.not_food, ()).foreign == ()


# ---- 2. one vessel: no cold bowl mix, nothing collected on a plate --------------------------------

@pytest.mark.slow
def test_the_soups_food_goes_straight_into_the_pot(adapter):
    adapted = adapter.adapt(TOMATO_SOUP)
    _sound(adapter, adapted)
    assert _line_vessels(adapted) == {"pot"}
    assert [(x["role"], x["vessel"]) for x in adapted.skeleton] == [("heat", "pot")]
    assert all(adapted.steps[_entry(adapted, x)].outputs[0].container == "pot" for x in ("tomato", "broth"))


@pytest.mark.slow
def test_nothing_is_collected_on_a_plate_to_be_poured_into_the_pot(adapter):
    adapted = adapter.adapt(BOLOGNESE)
    assert "plate" not in _line_vessels(adapted) and _line_vessels(adapted) == {"pot"}
    assert not any(x["role"] == "transfer" for x in adapted.skeleton)


@pytest.mark.slow
def test_the_omelettes_egg_mix_is_still_beaten_in_the_bowl_and_the_cracked_egg_never_poured_into_its_own_bowl(adapter):
    adapted = adapter.adapt(EGGS)
    _sound(adapter, adapted)
    assert [(x["role"], x["vessel"]) for x in adapted.skeleton] == [
        ("first heat", "frying pan"), ("combine", "bowl"), ("transfer", "frying pan"), ("heat", "frying pan")]
    milk = adapted.steps[_entry(adapted, "milk")]  # the first food into the bowl takes in the egg cracked there
    assert milk.takes == ("egg",) and milk.outputs[0].container == "bowl"
    assert not [s for s in adapted.steps if s.enters and s.inputs[0].container == s.outputs[0].container]


@pytest.mark.slow
def test_a_bread_whose_reference_never_bakes_is_baked_in_the_ovens_tray_not_heated_in_a_pot(adapter):
    adapted = adapter.adapt(LOAF)
    _sound(adapter, adapted)
    assert [(x["role"], x["motion"], x["vessel"]) for x in adapted.skeleton] == [
        ("combine", "mix", "bowl"), ("transfer", "pour", "baking tray"), ("heat", "bake", "baking tray")]
    assert adapted.skeleton[-1]["from"] == "the FOON's most frequent heating unit in [baking tray]"


# ---- 3. a staple cooked in water in its own pot --------------------------------------------------

@pytest.mark.slow
def test_uncooked_spaghetti_is_boiled_in_water_in_its_own_pot_then_joins_the_sauce(adapter):
    adapted = adapter.adapt(BOLOGNESE)
    (boil,) = [s for s in adapted.steps if s.prepares == "spaghetti"]
    assert (boil.motion, boil.unit_id) == ("boil", 3)  # the FOON's unit boiling a noodle: no unit boils spaghetti
    assert [(o.label, o.states) for o in boil.inputs] == [("spaghetti", ("uncooked",)), ("water", ("liquid",))]
    assert [(o.label, o.states, o.container) for o in boil.outputs] == [("spaghetti", ("cooked",), "pot")]
    assert boil.changes == ((
        "cooks spaghetti (uncooked) in [packet] in water in its own [pot] before it joins the dish, an uncooked staple "
        "(rules/cook_term.facts): boil, as unit 3 of the FOON cooks noodle (no unit of the FOON cooks spaghetti so; "
        "both kinds of pasta in WordNet); not drained: no unit of the FOON drains spaghetti or a food of its kind; "
        "the pantry's water"),)  # tests/test_adapt_dish_method.py: the kind and the drain
    _, brown, last = _heats(adapted)
    joins = adapted.steps[_entry(adapted, "spaghetti")]
    assert brown < _entry(adapted, "tomato sauce") < _entry(adapted, "spaghetti") < last  # the pasta joins the sauce
    assert joins.inputs[0].states == ("cooked",) and joins.changes[0].endswith("; from its own pot, where it was cooked")


@pytest.mark.slow
def test_raw_rice_never_goes_into_the_wok_it_is_cooked_in_water_first(adapter):
    adapted = adapter.adapt(STIR_FRY)
    (cook,) = [s for s in adapted.steps if s.prepares == "rice"]
    assert cook.motion == "boil" and [o.label for o in cook.inputs] == ["rice", "water"]
    into_wok = [o for s in adapted.steps if not s.prepares for o in s.inputs if o.label == "rice"]
    assert into_wok and all(o.states == ("cooked",) for o in into_wok)
    _, brown, last = _heats(adapted)
    assert brown < _entry(adapted, "rice") < last


@pytest.mark.slow
def test_a_rice_dishs_own_water_cooks_its_rice_and_is_not_poured_into_the_wok(adapter):
    adapted = adapter.adapt(RICE_IN_WATER)
    _sound(adapter, adapted)
    (cook,) = [s for s in adapted.steps if s.prepares == "rice"]
    assert cook.takes == ("water",) and cook.changes[0].endswith("; the recipe's water")
    assert [(o.label, o.ingredients) for o in cook.outputs] == [("rice", ("water",))]
    assert not [s for s in adapted.steps if s.enters == "water"]  # no water into the wok
    assert next(m for m in adapted.mappings if m.ingredient.object == "water").standing_label == "water"
