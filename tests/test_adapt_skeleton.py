"""Issue 44, items 1, 4, 5 and 6: ``adapt --design skeleton`` composes a tree of the recipe's own
ingredients on a dish skeleton (foonkb/adapt/compose.py). On a hand-made knowledge base: a soup whose
reference tree has no heating step; a tomato the FOON cuts and an onion it never cuts; an egg in
its shell; raw chicken that must be cooked and parsley, a garnish; the reference's own butter and
garlic, which the recipe does not list."""

from __future__ import annotations

import itertools
import json
import re
from collections import Counter
from pathlib import Path

import pytest
from foonkb.loader.recipes import Ingredient, Recipe

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.compose import motion_classes
from foonkb.adapt.measures import measure_trees
from foonkb.adapt.model import dish_holds, foods, passes_food_through
from foonkb.foon.model import FoonObject as O
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.runtime.errors import FoonkbError


def _unit(inputs: list[str], motion: str, outputs: list[str]) -> str:
    return "\n".join([*inputs, f"M\t{motion}", *outputs, "//"])


SOUP_FOON = "//\n" + "\n".join([
    # The reference soup: butter and garlic stirred in the pot, never heated.
    _unit(["O\tpot\nS\tempty", "O\tbutter\nS\tsolid", "O\tgarlic\nS\tminced", "O\tspoon"], "stir",
          ["O\tsoup\nS\tmixed\nS\tcontains\t{butter,garlic}\nS\tin\t[pot]"]),
    # The FOON heats water in a pot: the skeleton's heat where the reference has none.
    _unit(["O\twater\nS\tliquid\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil", ["O\twater\nS\tboiling\nS\tin\t[pot]"]),
    # The FOON chops tomatoes, and never onions.
    _unit(["O\ttomato\nS\twhole\nS\tin\t[cutting board]", "O\tknife"], "chop", ["O\ttomato\nS\tchopped\nS\tin\t[cutting board]"]),
    # It cracks eggs into a bowl.
    _unit(["O\tbowl\nS\tempty", "O\tegg\nS\tuncracked"], "crack",
          ["O\tbowl\nS\tcontains\t{egg white and yolk}", "O\tegg\nS\tcracked\nS\tin\t[bowl]"]),
    # And moves food into containers as it is.
    _unit(["O\tchicken\nS\traw"], "pick-and-place", ["O\tchicken\nS\traw\nS\tin\t[bowl]"]),
    _unit(["O\tparsley\nS\tchopped\nS\tin\t[cutting board]"], "sprinkle", ["O\tparsley\nS\tchopped\nS\tin\t[bowl]"]),
    _unit(["O\tonion\nS\twhole\nS\tin\t[cutting board]"], "pick-and-place", ["O\tonion\nS\twhole\nS\tin\t[bowl]"]),
    _unit(["O\tsalt\nS\tgranulated"], "sprinkle", ["O\tsalt\nS\tgranulated\nS\tin\t[bowl]"]),
    # It peels carrots, and never avocados.
    _unit(["O\tcarrot\nS\twhole\nS\tunpeeled", "O\tpeeler"], "peel", ["O\tcarrot\nS\twhole\nS\tpeeled"]),
    _unit(["O\tavocado\nS\twhole\nS\tunpeeled"], "pick-and-place", ["O\tavocado\nS\twhole\nS\tunpeeled\nS\tin\t[bowl]"]),
]) + "\n"


def _obj(label: str, states: list[str], container: str | None = None) -> dict:
    return {"label": label, "states": states, "ingredients": [], "container": container}


SOUP_KITCHEN = [
    _obj("pot", ["empty"]), _obj("butter", ["solid"]), _obj("garlic", ["minced"]), _obj("spoon", []),
    _obj("water", ["liquid"], "pot"), _obj("stove", ["on"]), _obj("tomato", ["whole"], "cutting board"),
    _obj("knife", []), _obj("bowl", ["empty"]), _obj("egg", ["uncracked"]), _obj("chicken", ["raw"]),
    _obj("parsley", ["chopped"], "cutting board"), _obj("onion", ["whole"], "cutting board"), _obj("salt", ["granulated"]),
    _obj("carrot", ["whole", "unpeeled"]), _obj("peeler", []), _obj("avocado", ["whole", "unpeeled"]),
]
SOUP = {"label": "soup", "states": ["mixed"], "ingredients": ["butter", "garlic"], "container": "pot"}
RECIPE = Recipe(
    "r", "soup",
    (
        Ingredient("chicken", "raw", 1), Ingredient("tomato", "chopped", 2), Ingredient("onion", "chopped", 3),
        Ingredient("egg", None, 4), Ingredient("parsley", "chopped", 5), Ingredient("water", None, 6),
        Ingredient("salt", None, 7), Ingredient("carrot", None, 8), Ingredient("avocado", None, 9),
    ),
    "r.json",
)


@pytest.fixture(scope="module")
def soup_kb(tmp_path_factory):
    folder: Path = tmp_path_factory.mktemp("soup")
    (folder / "recipe.txt").write_text(SOUP_FOON)
    (folder / "kitchen.json").write_text(json.dumps(SOUP_KITCHEN))
    (folder / "utensils.txt").write_text("pot\nspoon\nstove\nknife\nbowl\ncutting board\npeeler\n")
    (folder / "recipe_category.json").write_text(json.dumps({"soup": [SOUP]}))
    (folder / "default_ingredients.txt").write_text("")
    kb = foonkb.connect(folder / "kb.duckdb")
    kb.load(folder)
    kb.derive()
    yield kb
    kb.close()


def _adapt(kb, design: str):
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design=design)
    return adapter, adapter.adapt(RECIPE)


@pytest.fixture(scope="module")
def composed(soup_kb):
    return _adapt(soup_kb, "skeleton")


def _entry(adapted, label: str) -> int:
    """The index of the step that puts ``label`` onto the dish's line (or takes it in, in the
    dish's vessel already: the kitchen's water in the pot)."""
    return next(n for n, s in enumerate(adapted.steps) if label in (s.enters, *s.takes))


def _heat(adapted) -> int:
    return next(n for n, s in enumerate(adapted.steps) if "heating" in motion_classes(s.motion))


@pytest.mark.slow  # loads and derives a knowledge base
def test_the_edit_design_serves_this_soup_raw_and_the_composed_one_does_not(soup_kb, composed):
    adapter, edited = _adapt(soup_kb, "edit")
    (before,) = measure_trees([edited], adapter.not_food)
    assert before.no_heat and before.raw_served  # the reference's tree never heats
    adapter, adapted = composed
    assert adapted.design == "skeleton" and adapted.replays and adapted.covers
    (m,) = measure_trees([adapted], adapter.not_food)
    assert (m.raw_served, m.whole, m.uncracked, m.unlisted, m.not_reaching, m.non_vessel) == (False, (), (), (), (), ())


@pytest.mark.slow
def test_a_soup_whose_reference_lacks_heat_gets_the_foons_heating_unit_for_its_pot(composed):
    _, adapted = composed
    heat = adapted.steps[_heat(adapted)]
    assert (heat.unit_id, heat.motion) == (1, "boil")
    assert heat.outputs[0].container == "pot" and "boiling" in heat.outputs[0].states
    assert adapted.goal == heat.outputs[0] or _heat(adapted) < len(adapted.steps) - 1
    (skeleton,) = [s for s in adapted.skeleton if s["role"] == "heat"]
    assert skeleton["from"] == "the FOON's most frequent heating unit in [pot]" and skeleton["vessel"] == "pot"
    assert not any(o.container == "stove" for s in adapted.steps for o in s.outputs)


@pytest.mark.slow
def test_a_cut_ingredient_is_cut_before_it_enters(composed):
    """The tomato by the FOON's own chop unit; the onion, which no unit cuts, by that unit cloned,
    said so in the step's reason."""
    _, adapted = composed
    for label, why in (
        ("tomato", "makes tomato (chopped) in [cutting board] before it enters, as unit 2 of the FOON does"),
        ("onion", ("cuts onion (whole) in [cutting board] into onion (chopped) in [cutting board] before it enters: "
                  "cloned from unit 2 of the FOON, onion in the place of tomato (no unit of the FOON cuts onion so; both kinds of "
                  "vegetable in WordNet, and chop makes it chopped)")),
    ):
        cut = next(n for n, s in enumerate(adapted.steps) if s.prepares == label and s.motion == "chop")
        assert adapted.steps[cut].changes == (why,)
        entry = _entry(adapted, label)
        assert cut < entry and O(label, ("chopped",), (), "cutting board") in adapted.steps[entry].inputs


@pytest.mark.slow
def test_an_egg_is_cracked_before_it_enters(composed):
    _, adapted = composed
    crack = next(n for n, s in enumerate(adapted.steps) if s.motion == "crack")
    entry = _entry(adapted, "egg")
    assert crack < entry and O("egg", ("cracked",), (), "bowl") in adapted.steps[entry].inputs
    assert O("egg", ("uncracked",)) not in adapted.steps[entry].inputs


@pytest.mark.slow
def test_a_food_in_its_peel_is_peeled_before_it_enters(composed):
    """The carrot by the FOON's own peel unit, the avocado, which no unit peels, by it cloned."""
    _, adapted = composed
    for label, why in (
        ("carrot", "peels carrot (whole, unpeeled) before it enters, as unit 8 of the FOON does"),
        ("avocado", ("peels avocado (whole, unpeeled) before it enters: cloned from unit 8 of the FOON, avocado in the "
                     "place of carrot (no unit of the FOON peels avocado)")),
    ):
        peel = next(n for n, s in enumerate(adapted.steps) if s.prepares == label and s.motion == "peel")
        assert adapted.steps[peel].changes == (why,)
        entry = _entry(adapted, label)
        assert peel < entry and O(label, ("whole", "peeled")) in adapted.steps[entry].inputs


@pytest.mark.slow
def test_must_cook_food_enters_before_the_heat_and_the_garnish_after(composed):
    _, adapted = composed
    heat = _heat(adapted)
    assert _entry(adapted, "chicken") < heat and _entry(adapted, "egg") < heat and _entry(adapted, "water") < heat
    assert _entry(adapted, "parsley") > heat
    ingredients = {i["object"]: i for i in adapted.to_json()["ingredients"]}
    assert ingredients["parsley"]["entry"] == _entry(adapted, "parsley") + 1  # 1-based, as the JSON numbers steps
    assert ingredients["tomato"]["preparation"] == [n + 1 for n, s in enumerate(adapted.steps) if s.prepares == "tomato"]


@pytest.mark.slow
def test_every_ingredient_reaches_the_dish_through_the_nested_mixtures(composed):
    """Each step's output holds what entered before: the dish holds every listed ingredient."""
    adapter, adapted = composed
    holds = dish_holds(adapted.steps, adapted.goal, adapter.not_food)
    assert {m.standing_label for m in adapted.mappings} <= holds
    assert adapted.unreached == ()
    line = [s for s in adapted.steps if s.enters or s.unit_id in {x["unit_id"] for x in adapted.skeleton}]
    for before, after in itertools.pairwise(line):
        assert set(before.outputs[0].ingredients) <= set(after.outputs[0].ingredients)


@pytest.mark.slow
def test_no_step_does_nothing_and_the_references_food_never_enters(composed):
    """The reference's butter and garlic are not listed: nothing moves them, no step is left
    passing food through (the drops of the edit design, and the steps they emptied, never arise)."""
    adapter, adapted = composed
    in_tree = foods((o for s in adapted.steps for o in s.inputs + s.outputs), adapter.not_food)
    assert not {"butter", "garlic"} & in_tree
    assert not any(passes_food_through(s.inputs, s.outputs, adapter.not_food) for s in adapted.steps)


@pytest.mark.slow
def test_nothing_unlisted_but_the_pantry_and_it_is_printed(composed):
    adapter, adapted = composed
    in_tree = foods((o for s in adapted.steps for o in s.inputs + s.outputs), adapter.not_food)
    listed = {i.object for i in RECIPE.ingredients} | {"egg white and yolk", adapted.goal.label}
    assert in_tree <= listed
    data = adapted.to_json()
    assert data["pantry"] == ["salt", "water"] and data["design"] == "skeleton"
    assert "# pantry food in the tree (rules/cook_term.facts): salt, water" in adapted.text().splitlines()
    assert {"steps", "ingredients", "brought", "goal", "type", "skeleton"} <= set(data)
    assert {"object", "state", "stands_for_it", "reason", "preparation", "entry"} <= set(data["ingredients"][0])


def test_a_design_no_one_knows_is_refused():
    adapter = Adapter.__new__(Adapter)  # refused before the knowledge base is touched
    adapter.level, adapter.design = 1, "graft"
    with pytest.raises(FoonkbError, match="design: one of edit, skeleton, not 'graft'"):
        Adapter.__post_init__(adapter)


# ---- the 960 Recipe1M recipes on the universal FOON 2022: the figures the README states for
# --design skeleton (bench/adapt_quality.py --design skeleton prints them) ----------------------

TYPES = ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")


@pytest.mark.slow
def test_the_cook_measures_of_the_960_composed_trees(tmp_path):
    from conftest import FOON, need_shared
    from foonkb.loader.recipes import read_recipe, recipe_paths

    from foonkb.adapt.analogy import brought_kitchen
    from foonkb.adapt.batch import summarise as summarise_types
    from foonkb.adapt.measures import summarise
    from foonkb.plan.replay import read_tree, replay

    need_shared()
    recipes = [read_recipe(p) for p in recipe_paths(FOON / "recipe1m" / t for t in TYPES)]
    with foonkb.connect(tmp_path / "u22.duckdb") as kb:
        kb.load(FOON / "universal-2022")
        kb.derive()
        kitchen = kitchen_from_database(kb.con)
        adapter = Adapter(kb.con, Planner(kb.con), kitchen, design="skeleton")
        results = adapter.adapt_many(recipes)
        measures = measure_trees(results, adapter.not_food, senses=adapter.senses, kinship=adapter.kinship)
    s = summarise(measures)
    assert (s.trees, s.replaying) == (960, 960)
    assert (s.raw_served, s.raw_entries, s.no_heat) == (0, 0, 0)
    # Recipe1M lists a cut of what no knife cuts (oil halved, water chopped): poured as it is (an
    # oil heated first in the empty pot, tests/test_adapt_staging.py, joins no mixture: not counted);
    # and foods no unit of a food of their kind cuts arrive as they are (6 before a clone had to come
    # from a food of the same kind: the pine nut was chopped as an onion, docs/adapt.md; a rice
    # dish's listed water, `water (chopped)`, now cooks its rice).
    # 29 (30) before what no knife cuts stopped counting (water 2, oil 2, vegetable oil 1, flour 1,
    # broth 1): 17 trees list such a food cut (rules/cook.dl listed_uncut), a listing error; 23 (23)
    # before a generic knife cut (chop, slice, dice) was cloned from any solid food where no food
    # of the kind has one (pine nut 11, noodle 2, butter 1, peanut 1 now cut; never from a unit
    # cutting raw meat: 5 while a pine nut could be chopped as bacon). Left: chicken listed
    # shredded (a grater's cut, never cloned across kinds) or cooked, 3 toasted pine nuts, and
    # ginger shredded.
    assert (s.whole, s.whole_ingredients) == (8, 8)
    assert Counter(label for m in measures for _, label in m.whole) == {"chicken": 4, "pine nut": 3, "ginger": 1}
    assert (s.uncut_listed, s.uncut_listed_ingredients) == (17, 17)
    assert Counter(label for m in measures for label in m.uncut_listed) == {
        "oil": 7, "water": 4, "flour": 2, "salt": 2, "vegetable oil": 1, "broth": 1}
    assert (s.uncracked, s.unlisted, s.not_reaching, s.non_vessel) == (0, 0, 0, 0)
    # No substitute a cook rejects (melon -> watermelon, the kitchen's juice for a listed diced,
    # before a form of the food's own label was judged by its state).
    assert (s.rejected, s.rejected_uses) == (0, 0)
    # No chocolate chip in a salad, no relish in a cake (tests/test_adapt_substitutes_cuts.py).
    uses = Counter((a.recipe.type, m.ingredient.object, m.standing_label) for a in results for m in a.mappings)
    assert uses[("salad", "chip", "chocolate chip")] == 0 and uses[("cake", "flavoring", "relish")] == 0
    assert uses[("cake", "chip", "chocolate chip")] == 9
    # A cut by the FOON's unit for the food itself is no clone: never "garlic in the place of garlic".
    reasons = [c for a in results for step in a.steps for c in step.changes]
    assert not [c for c in reasons if re.search(r"\b(\w[\w ]*) in the place of \1 \(", c)]
    assert any("which cuts garlic so from another form, on the kitchen's" in c for c in reasons)
    everything = summarise_types(results)[-1]
    # 12 before every tree ended by serving the dish, an omelette folded, a soup simmered (docs/adapt.md).
    assert (everything.type, everything.covering, everything.median_steps) == ("all", 868, 13)
    # Finish and serving (tests/test_adapt_order_and_finish.py): every tree served, into a bowl, a cup, a plate.
    assert Counter(x["vessel"] for a in results for x in a.skeleton if x["role"] == "serve") == {
        "plate": 720, "cup": 120, "bowl": 120}
    assert Counter((a.recipe.type, x["motion"]) for a in results for x in a.skeleton if x["role"] == "finish") == {
        ("omelette", "fold"): 120, ("soup", "simmer"): 120}
    assert [sum(any(x["role"] == r for x in a.skeleton) for a in results) for r in ("scramble", "vegetables", "warm")] == [
        10, 121, 33]
    # Staged on the stove (docs/adapt.md): the fat heated first, the aromatics and raw meat browned in it.
    # (376 before the fat and aromatics were heated first wherever the dish is cooked on the stove, and
    # 381 when a reference whose vessel line does not suit the type was refused, issue 44 item 6;
    # 474 and 337 before no vaguer kind and no sibling of many kinds stood in, issue 44: the cook
    # brings the food as listed, shallot for onion, and its role is the listed food's; and before a
    # baked type, a batter, was left unstaged, tests/test_adapt_dish_method.py.)
    assert sum(any(x["role"] == "first heat" for x in a.skeleton) for a in results) == 399
    assert sum(any(x["role"] == "browning" for x in a.skeleton) for a in results) == 327
    # docs/adapt.md, item 1: the 48 references refused for their vessel line, by (the choice before, now).
    changed = Counter(
        (int(re.search(r"\(object (\d+)\)", a.dish.refused[0]).group(1)), a.dish.object_id) for a in results if a.dish.refused
    )
    assert changed == {(326, 2137): 20, (1562, 1765): 17, (2019, 2137): 5, (2628, 291): 3, (1086, 3427): 2, (2615, 2088): 1}
    # The pantry's oil where a fried dish lists no fat; an uncooked staple boiled in its own pot; no
    # cooked dish of one vessel (soup, noodle, rice) mixed apart and poured into its pot
    # (tests/test_adapt_cooking_process.py).
    reasons_of = [[c for step in a.steps for c in step.changes] for a in results]
    # 93 and 253 before no vaguer kind stood in (spaghetti, brought as listed, is a staple; pasta
    # too) and before penne's staple role made it must-cook.
    assert sum(any(c.endswith("the pantry's oil (rules/cook_term.facts)") for c in r) for r in reasons_of) == 91
    assert sum(any("an uncooked staple (rules/cook_term.facts)" in c for c in r) for r in reasons_of) == 258
    assert sum(any(c.endswith("; the recipe's water") for c in r) for r in reasons_of) == 68
    assert not [a.recipe.id for a in results if a.recipe.type in ("soup", "noodle", "rice") and any(
        x["role"] == "transfer" and x["vessel"] in ("pot", "pan", "cooking pan", "frying pan", "skillet", "saucepan", "wok")
        for x in a.skeleton)]
    # A bread or cake whose line never heats is baked in the oven's tray, never heated in a bowl or a pot.
    assert not [a.recipe.id for a in results if a.recipe.type in ("bread", "cake") and any(
        x["role"] == "heat" and x["vessel"] in ("bowl", "pot") for x in a.skeleton)]
    # docs/adapt.md: 89 recipes name an ingredient neither the FOON nor WordNet's food nouns know
    # (the same 89 as the edit design's, tests/test_adapt_recipe1m.py).
    assert sum(1 for a in results if a.missing) == 89
    # The three trees the README reads as a cook would: a soup, a cake, a salad.
    by_id = {a.recipe.id: a for a in results}
    assert [s.motion for s in by_id["04745dea7e"].steps] == [
        "chop", "simmer", "pour", "pick-and-place", "pour", "pick-and-place", "cook and stir", "simmer", "pour", "cook and stir",
        "pour", "scoop and pour"]
    assert by_id["04745dea7e"].steps[0].changes == (
        ("cuts chive (leaf, whole) into chive (chopped) in [cutting board] before it enters: by unit 1104 of the FOON, "
        "which cuts chive so from another form, on the kitchen's"),)
    assert [(x["role"], x["unit_id"]) for x in by_id["04745dea7e"].skeleton] == [("heat", 53), ("finish", 517), ("warm", 53), ("serve", 307)]
    assert [s.motion for s in by_id["0087d4702e"].steps] == [
        "crack", "pour", "pour", "pour", "mix", "pour", "bake", "pick-and-place"]
    assert [(x["role"], x["vessel"]) for x in by_id["0087d4702e"].skeleton] == [
        ("combine", "bowl"), ("transfer", "muffin pan"), ("heat", "muffin pan"), ("serve", "plate")]
    assert [s.motion for s in by_id["029b20f1ec"].steps] == [
        "chop", "pick-and-place", "cook and stir", "pour", "scoop and pour", "pour", "pour", "pour", "sprinkle",
        "pick-and-place", "pick-and-place", "mix and mash", "pick-and-place"]
    # In the vessel already (the chopped onion in the pot, the cracked egg in the bowl): taken in by
    # the next step, no step pours it from the vessel into itself.
    assert by_id["04745dea7e"].steps[3].takes == ("onion",) and by_id["0087d4702e"].steps[2].takes == ("egg", "butter")
    # Every tree replays again from its FOON text, from the kitchen and what the cook brings.
    for adaptation in results:
        path = tmp_path / "tree.txt"
        path.write_text(adaptation.text(), encoding="utf-8")
        steps, _ = read_tree(path)
        assert replay(steps, brought_kitchen(kitchen, adaptation.brought), adaptation.goal).ok, adaptation.recipe.path
