"""Issue 44, round 1 of a cook's reading: the dish's named ingredient is never swapped for a
sibling or a vaguer kind, and what no knife cuts is a listing error, not a cut ingredient arriving
whole (rules/cook.dl: rejected_substitute, no_knife, listed_uncut)."""

from __future__ import annotations

import pytest
from test_adapt_measures import NOT_FOOD, tree
from test_adapt_substitutes_cuts import cut_kb  # noqa: F401  (a fixture: the hand-made cutting units)

from foonkb.adapt.measures import measure_trees, report_lines, summarise
from foonkb.adapt.model import IN_TREE
from foonkb.foon.model import FoonObject as O


def _salad(listed_state: str, label: str, standing: O) -> object:
    """A salad listing `label` in `listed_state`, stood for by `standing`, tossed with a tomato."""
    tomato = O("tomato", ("chopped",))
    salad = O("salad", ("mixed",), (standing.label, "tomato"), "bowl")
    return tree("salad", [(label, listed_state, standing, IN_TREE), ("tomato", "chopped", tomato, IN_TREE)], [
        ("toss", [standing, tomato, O("bowl")], [salad]),
    ], salad)


@pytest.mark.slow  # the embedded engine over three trees: over 0.7 s
def test_food_no_knife_cuts_is_a_listing_error_not_a_whole_cut():
    water = _salad("chopped", "water", O("water"))  # a liquid by its food role
    oil = _salad("halved", "vegetable oil", O("vegetable oil"))  # oil, by its last word: cook_term `no knife`
    melted = _salad("cubed", "butter", O("butter", ("melted",)))  # butter goes in poured
    whole = _salad("chopped", "cucumber", O("cucumber", ("whole",)))  # a cut to make: still counted
    measures = measure_trees([water, oil, melted, whole], NOT_FOOD)
    assert [m.whole for m in measures] == [(), (), (), ((0, "cucumber"),)]
    assert [m.uncut_listed for m in measures] == [("water",), ("vegetable oil",), ("butter",), ()]
    s = summarise(measures)
    assert (s.whole, s.whole_ingredients, s.uncut_listed, s.uncut_listed_ingredients) == (1, 1, 3, 3)
    (line,) = [x for x in report_lines(measures) if x.startswith("listed cut but")]
    assert line == ("listed cut but no knife cuts them (a liquid, a powder, or poured; left out of the line above): "
                    "3 of 4 (75.0%), 3 ingredients: water 1, vegetable oil 1, butter 1")


def test_the_dishs_named_ingredient_is_no_sibling_and_no_vaguer_kind_is_had():
    from foonkb.adapt.measures import substitute_rejections, title_words

    assert title_words("Spinach and cheese Pancakes") == ["spinach", "and", "cheese", "pancakes", "pancake"]
    candidates = [
        ("omelette", "spinach", "chopped", "salad green", ("chopped",), (), "sibling", "Spinach and cheese omelette"),  # 0
        ("noodle", "spaghetti", "uncooked", "penne", ("uncooked",), (), "sibling", "Spaghetti bolognese"),  # 1
        ("noodle", "spaghetti", "uncooked", "penne", ("uncooked",), (), "sibling", "Beef noodles"),  # 2: not named
        ("drinks", "honey", None, "sweetener", (), (), "broader", "Banana smoothie"),  # 3: a vaguer kind
        ("salad", "red onion", "sliced", "onion", ("sliced",), (), "broader", "Greek salad"),  # 4: a vaguer kind
        ("salad", "oil", None, "olive oil", (), (), "narrower", "Greek salad"),  # 5: a kind of oil, fine
        ("cake", "pancake", None, "crepe", (), (), "sibling", "Pancakes"),  # 6: named, as a plural
        ("omelette", "spinach", "chopped", "kale", ("chopped",), (), "sibling", None),  # 7: no title
        ("omelette", "spinach", "chopped", "kale", ("chopped",), ()),  # 8: no kinship given
        ("salad", "spinach", "chopped", "salad green", ("chopped",), (), "general sibling", "Green salad"),  # 9
    ]
    assert substitute_rejections(candidates) == {
        0: ("the dish's named ingredient, as a sibling kind",),
        1: ("the dish's named ingredient, as a sibling kind",),
        3: ("a vaguer kind (the listed food is a kind of it)",),
        4: ("a vaguer kind (the listed food is a kind of it)",),
        6: ("the dish's named ingredient, as a sibling kind",),
        9: ("a sibling that is a kind of many",),
    }


# ---- on a hand-made knowledge base: penne for spaghetti, except in "Spaghetti bolognese" ---------

def _unit(inputs: list[str], motion: str, outputs: list[str]) -> str:
    return "\n".join([*inputs, f"M\t{motion}", *outputs, "//"])


PASTA_FOON = "//\n" + "\n".join([
    _unit(["O\tpot\nS\tempty", "O\tpenne\nS\tuncooked", "O\tstove\nS\ton"], "boil",
          ["O\tnoodle dish\nS\tboiled\nS\tcontains\t{penne}\nS\tin\t[pot]"]),
    _unit(["O\tpenne\nS\tuncooked"], "pick-and-place", ["O\tpenne\nS\tuncooked\nS\tin\t[pot]"]),
]) + "\n"


@pytest.fixture(scope="module")
def pasta(tmp_path_factory):
    import json

    from foonkb.loader.recipes import Ingredient, Recipe

    import foonkb
    from foonkb.adapt.adapt import Adapter
    from foonkb.plan.planner import Planner
    from foonkb.plan.replay import kitchen_from_database

    folder = tmp_path_factory.mktemp("titular")
    (folder / "recipe.txt").write_text(PASTA_FOON)
    (folder / "kitchen.json").write_text(json.dumps([
        {"label": label, "states": states, "ingredients": [], "container": None}
        for label, states in (("pot", ["empty"]), ("penne", ["uncooked"]), ("stove", ["on"]))]))
    (folder / "utensils.txt").write_text("pot\nstove\n")
    (folder / "recipe_category.json").write_text(json.dumps({"noodle": [
        {"label": "noodle dish", "states": ["boiled"], "ingredients": ["penne"], "container": "pot"}]}))
    (folder / "default_ingredients.txt").write_text("")
    kb = foonkb.connect(folder / "kb.duckdb")
    kb.load(folder)
    kb.derive()
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="skeleton")
    spaghetti = (Ingredient("spaghetti", "uncooked", 1),)
    recipes = [Recipe("named", "noodle", spaghetti, "a.json", title="Spaghetti bolognese"),
               Recipe("unnamed", "noodle", spaghetti, "b.json", title="Beef noodles")]
    yield {a.recipe.id: a for a in adapter.adapt_many(recipes)}
    kb.close()


@pytest.mark.slow  # a knowledge base loaded and derived, WordNet read
def test_spaghetti_named_in_the_title_is_never_penne(pasta):
    (named,) = pasta["named"].mappings
    (unnamed,) = pasta["unnamed"].mappings
    # In "Beef noodles" the kitchen's penne stands for spaghetti, a sibling kind (both pasta).
    assert (unnamed.how, unnamed.match, unnamed.standing_label, unnamed.reason) == (
        "substitute", "sibling", "penne", "penne for spaghetti: both kinds of pasta")
    # The dish named after spaghetti: the cook brings it as listed, and says why penne is not had.
    assert (named.how, named.match, named.object) == ("added", "brought", O("spaghetti", ("uncooked",)))
    assert named.note == (
        "the cook brings spaghetti (uncooked); a cook rejects penne (uncooked) for spaghetti: the dish's named "
        "ingredient, as a sibling kind (rules/cook.dl); a cook rejects penne (uncooked) in [pot] for spaghetti: "
        "the dish's named ingredient, as a sibling kind (rules/cook.dl)")
    assert pasta["named"].replays and [s.motion for s in pasta["named"].steps] == ["pick-and-place", "boil"]


# ---- a generic knife cut cloned from any solid food, where no food of the kind has one ----------

@pytest.mark.slow  # the embedded engine, twice
def test_a_knife_cut_is_cloned_from_any_solid_food_only_where_no_food_of_the_kind_has_one():
    from foonkb.adapt.measures import clone_sources

    units = [("chopped", 0, "bacon", "chop"), ("chopped", 1, "onion", "chop"), ("chopped", 2, "water", "chop"),
             ("shredded", 3, "cheddar", "shred"), ("sliced", 4, "mushroom", "slice")]
    # No food of the pine nut's kind has a unit: the onion's chop (a knife cut of a solid food) is
    # cloned; never the raw bacon's (eaten only cooked), never the water's (no knife cuts it), never
    # the cheddar's shred (no knife cut); and
    # no knife cuts oil, whatever unit there is.
    assert clone_sources(["pine nut", "vegetable oil"], units, []) == {
        ("pine nut", "chopped"): [(1, "onion", "any solid food", 99)],
        ("pine nut", "sliced"): [(4, "mushroom", "any solid food", 99)],
    }
    # An almond, of the pine nut's kind, has a chop: it alone is cloned for chopped.
    units.append(("chopped", 5, "almond", "chop"))
    kinds = [("pine nut", "edible nut", 1), ("almond", "edible nut", 1)]
    assert clone_sources(["pine nut"], units, kinds) == {
        ("pine nut", "chopped"): [(5, "almond", "edible nut", 2)],
        ("pine nut", "sliced"): [(4, "mushroom", "any solid food", 99)],
    }


@pytest.mark.slow  # loads and derives a knowledge base (tests/test_adapt_substitutes_cuts.py's cut_kb)
def test_a_pine_nut_is_sliced_as_a_mushroom_is_said_so_never_grated_nor_cooked_chicken(cut_kb):  # noqa: F811
    from foonkb.adapt.compose import Composer

    adapter, _ = cut_kb
    composer = Composer.of(adapter, [])
    step, made = composer.clone_cut(O("pine nut", ("whole",)), "sliced")
    assert (step.unit_id, step.motion, made) == (4, "slice", O("pine nut", ("sliced",), (), "cutting board"))
    assert step.changes == ((
        "cuts pine nut (whole) into pine nut (sliced) in [cutting board] before it enters: cloned from unit 4 of the "
        "FOON, pine nut in the place of mushroom (no unit of the FOON cuts pine nut so; no food of its kind in WordNet "
        "has a unit that cuts it so, and a knife cuts pine nut as it cuts mushroom, both solid foods, and slice makes "
        "it sliced)"),)
    assert composer.clone_cut(O("pine nut", ("whole",)), "grated") is None  # a grater's cut is no knife cut
    assert composer.clone_cut(O("chicken", ("fried",)), "sliced") is None  # cooked, by a raw food's unit: never
    assert composer.clone_cut(O("vegetable oil", ("liquid",)), "sliced") is None  # no knife cuts it
