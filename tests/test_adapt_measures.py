"""The cook's measures of adapted trees (foonkb.adapt.measures, rules/cook.dl): each counts a
known defect of a hand-made tree exactly, and nothing in a tree a cook would serve."""

from __future__ import annotations

import pytest
from conftest import FOON, need_shared
from foonkb.loader.recipes import Ingredient, Recipe, read_recipe, recipe_paths

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.measures import cook_terms, measure_trees, report_lines, summarise
from foonkb.adapt.model import (
    ADDED,
    IN_TREE,
    SUBSTITUTE,
    Adaptation,
    AdaptedStep,
    Mapping,
)
from foonkb.foon.model import FoonObject as O
from foonkb.plan.planner import Planner
from foonkb.plan.replay import Replay, kitchen_from_database

NOT_FOOD = frozenset({"pot", "bowl", "stove", "knife", "pan", "plate", "spoon"})


def tree(kind: str, listed: list[tuple[str, str | None, O | None, str]], steps: list[tuple[str, list[O], list[O]]], goal: O) -> Adaptation:
    """An adaptation of a recipe of type ``kind`` listing ``listed`` (label, state, the object
    standing for it, how), with ``steps`` (motion, inputs, outputs) making ``goal``."""
    ingredients = tuple(Ingredient(label, state, n) for n, (label, state, _, _) in enumerate(listed, 1))
    mappings = tuple(
        Mapping(i, how, obj, "exact" if how != SUBSTITUTE else "kind", None, True, reason="both kinds of x" if how == SUBSTITUTE else "")
        for i, (_, _, obj, how) in zip(ingredients, listed)
    )
    adapted = tuple(AdaptedStep(1, m, tuple(i), tuple(o), "unchanged") for m, i, o in steps)
    return Adaptation(
        Recipe(kind, kind, ingredients, "r.json"), "fewest-units", None, len(adapted), adapted, goal, mappings, (),
        Replay(len(adapted), None, True, goal, True),
    )


CARROT = O("carrot", ("chopped",))
SOUP = O("soup", ("mixed",), ("carrot", "water"), "pot")


def good_soup() -> Adaptation:
    """Carrot chopped, simmered in water in a pot on the stove: nothing wrong."""
    return tree("soup", [("carrot", "chopped", CARROT, IN_TREE), ("water", None, O("water"), IN_TREE)], [
        ("chop", [O("carrot", ("whole",)), O("knife")], [CARROT]),
        ("pour", [O("water"), O("pot", (), (), "stove")], [O("pot", (), ("water",), "stove"), O("water", (), (), "pot")]),
        ("stir", [CARROT, O("water", (), (), "pot")], [O("soup", (), ("carrot", "water"), "pot")]),
        ("simmer", [O("soup", (), ("carrot", "water"), "pot")], [SOUP]),
    ], SOUP)


def test_a_dish_a_cook_serves_has_no_defect():
    (m,) = measure_trees([good_soup()], NOT_FOOD)
    assert (m.raw_entries, m.no_heat, m.whole, m.uncracked, m.unlisted, m.not_reaching, m.non_vessel) == ((), False, (), (), (), (), ())
    assert not m.raw_served and m.replays and m.substitutes == ()


def test_a_soup_with_no_heat_is_raw_food_served():
    cold = O("soup", ("mixed",), ("carrot", "water"), "bowl")
    soup = tree("soup", [("carrot", "chopped", CARROT, IN_TREE), ("water", None, O("water"), IN_TREE)], [
        ("chop", [O("carrot", ("whole",)), O("knife")], [CARROT]),
        ("stir", [CARROT, O("water"), O("bowl")], [cold]),
    ], cold)
    salad = tree("salad", [("carrot", "chopped", CARROT, IN_TREE)], [
        ("chop", [O("carrot", ("whole",)), O("knife")], [CARROT]),
    ], CARROT)
    soup_measures, salad_measures = measure_trees([soup, salad], NOT_FOOD)
    assert soup_measures.no_heat and soup_measures.raw_served and soup_measures.raw_entries == ()
    assert not salad_measures.no_heat and not salad_measures.raw_served  # a salad needs no heat


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_must_cook_food_after_the_last_heat_is_served_raw():
    """Raw chicken stirred in after the simmer; cooked rice after it is no defect."""
    chicken = O("chicken", ("raw",))
    rice = O("rice", ("cooked",))
    served = O("soup", ("mixed",), ("carrot", "water", "chicken", "rice"), "pot")
    a = tree("soup", [("carrot", "chopped", CARROT, IN_TREE), ("water", None, O("water"), IN_TREE),
                      ("chicken", None, chicken, IN_TREE), ("rice", None, rice, IN_TREE)],
             [
        ("chop", [O("carrot", ("whole",)), O("knife")], [CARROT]),
        ("stir", [CARROT, O("water", (), (), "pot")], [O("soup", (), ("carrot", "water"), "pot")]),
        ("simmer", [O("soup", (), ("carrot", "water"), "pot")], [SOUP]),
        ("stir", [SOUP, chicken, rice], [served]),
    ], served)
    (m,) = measure_trees([a], NOT_FOOD)
    assert m.raw_entries == ((3, "chicken"),) and not m.no_heat and m.raw_served


def test_a_whole_tomato_where_chopped_is_listed():
    tomato = O("tomato", ("whole",))
    salad = O("salad", (), ("tomato", "carrot"), "bowl")
    a = tree("salad", [("tomato", "chopped", tomato, IN_TREE), ("carrot", "chopped", CARROT, IN_TREE)], [
        ("chop", [O("carrot", ("whole",)), O("knife")], [CARROT]),
        ("toss", [tomato, CARROT, O("bowl")], [salad]),
    ], salad)
    (m,) = measure_trees([a], NOT_FOOD)
    assert m.whole == ((1, "tomato"),)  # the carrot is chopped first


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_an_uncracked_egg_into_a_mixture():
    whole, cracked = O("egg", ("whole",)), O("egg", ("cracked",), (), "bowl")
    batter = O("batter", ("mixed",), ("egg", "flour"), "bowl")
    bad = tree("cake", [("egg", None, whole, IN_TREE), ("flour", None, O("flour"), IN_TREE)], [
        ("mix", [whole, O("flour"), O("bowl")], [batter]),
        ("bake", [batter], [O("cake", ("baked",), ("egg", "flour"), "pan")]),
    ], O("cake", ("baked",), ("egg", "flour"), "pan"))
    good = tree("cake", [("egg", None, whole, IN_TREE), ("flour", None, O("flour"), IN_TREE)], [
        ("crack", [whole, O("bowl")], [cracked]),
        ("mix", [cracked, O("flour")], [batter]),
        ("bake", [batter], [O("cake", ("baked",), ("egg", "flour"), "pan")]),
    ], O("cake", ("baked",), ("egg", "flour"), "pan"))
    bad_measures, good_measures = measure_trees([bad, good], NOT_FOOD)
    assert bad_measures.uncracked == ((0, "egg"),) and good_measures.uncracked == ()
    assert bad_measures.raw_entries == good_measures.raw_entries == ()  # baked after


def test_a_lost_ingredient_and_unlisted_food():
    """The banana goes onto a spoon of instant coffee and never reaches the drink; the instant
    coffee is the reference's, not the recipe's; water is the pantry's."""
    drink = O("coffee", ("mixed",), ("instant coffee", "milk", "water"), "glass")
    a = tree("drinks", [("banana", None, O("banana", ("whole",)), ADDED), ("milk", None, O("milk"), IN_TREE),
                        ("vanilla", None, O("vanilla extract"), SUBSTITUTE)], [
        ("scoop", [O("instant coffee", ("powder",), (), "jar"), O("banana", ("whole",)), O("spoon")],
         [O("spoon", (), ("instant coffee", "banana")), O("instant coffee", ("powder",), (), "spoon")]),
        ("stir", [O("instant coffee", ("powder",), (), "spoon"), O("milk"), O("water"), O("vanilla extract")], [drink]),
    ], drink)
    (m,) = measure_trees([a], NOT_FOOD)
    assert m.not_reaching == ("banana", "vanilla extract")
    assert m.unlisted == ("instant coffee",)
    assert m.substitutes == (("vanilla", "vanilla extract", "both kinds of x"),)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_nested_mixtures_and_a_food_changed_reach_the_dish():
    """Oil in a dressing in the salad, and the egg cracked into "egg white and yolk", reach it."""
    dressing = O("dressing", ("mixed",), ("oil", "vinegar"), "bowl")
    salad = O("salad", (), ("dressing", "egg white and yolk", "lettuce"), "plate")
    a = tree("salad", [("oil", None, O("oil"), IN_TREE), ("vinegar", None, O("vinegar"), IN_TREE),
                       ("egg", None, O("egg", ("uncracked",)), IN_TREE), ("lettuce", None, O("lettuce"), IN_TREE)], [
        ("whisk", [O("oil"), O("vinegar"), O("bowl")], [dressing]),
        ("crack", [O("egg", ("uncracked",)), O("bowl")], [O("bowl", (), ("egg white and yolk",)), O("egg white and yolk", (), (), "bowl")]),
        ("toss", [dressing, O("egg white and yolk", (), (), "bowl"), O("lettuce"), O("plate")], [salad]),
    ], salad)
    (m,) = measure_trees([a], NOT_FOOD)
    assert m.not_reaching == () and m.unlisted == () and m.uncracked == ()
    # "egg white and yolk" is the egg seen in its bowl: no unlisted food, no raw-food defect (a salad)
    assert m.raw_entries == ((1, "egg"),)  # an uncooked egg in a salad with no heat is served raw


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_food_into_the_stove():
    onion = O("onion", ("chopped",))
    on_stove = O("onion", ("chopped",), (), "stove")
    fried = O("onion", ("fried",), (), "pan")
    a = tree("soup", [("onion", "chopped", onion, IN_TREE)], [
        ("pour", [onion, O("stove")], [on_stove]),
        ("fry", [on_stove, O("pan", (), (), "stove")], [fried, O("pan", (), ("onion",), "stove")]),
    ], fried)
    (m,) = measure_trees([a], NOT_FOOD)
    assert m.non_vessel == ((0, "onion", "stove"),)  # the pan on the stove is no defect


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_summary_counts_trees_and_the_classes_are_data():
    trees = measure_trees([good_soup(), good_soup()], NOT_FOOD)
    summary = summarise(trees)
    assert (summary.trees, summary.raw_served, summary.replaying) == (2, 0, 2)
    lines = report_lines(trees)
    assert lines[0].startswith("raw food served: 0 of 2 (0.0%)") and lines[-1] == "replaying: 2 of 2 (100.0%) (target 100%)"
    terms = cook_terms()
    assert ("place", "stove", "non-vessel") in terms and ("dish type", "soup", "must be cooked") in terms
    assert {c for k, _, c in terms if k == "motion"} == {
        "heating", "mixing", "cutting", "transfer", "cracking", "peeling", "pouring", "placing", "frying"}


# ---- the 960 Recipe1M recipes on the universal FOON 2022: the figures docs/benchmarks.md and
# docs/adapt.md state (bench/adapt_quality.py prints them) ----------------------------------------------

TYPES = ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")


@pytest.mark.slow
def test_the_cook_measures_of_the_960_recipes(tmp_path):
    need_shared()
    recipes = [read_recipe(p) for p in recipe_paths(FOON / "recipe1m" / t for t in TYPES)]
    with foonkb.connect(tmp_path / "u22.duckdb") as kb:
        kb.load(FOON / "universal-2022")
        kb.derive()
        adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design="edit")
        measures = measure_trees(adapter.adapt_many(recipes), adapter.not_food, senses=adapter.senses, kinship=adapter.kinship)
    s = summarise(measures)
    assert (s.trees, s.replaying) == (960, 960)
    # Before issue 44's fixes (docs/benchmarks.md): 314 raw; 365 whole (483 ingredients); 105
    # uncracked; 649 unlisted (1,082 foods); 128 not reaching (289); 135 on the stove (753 steps).
    # An egg in its shell cracked before it enters (issue 44, item 1): 105 uncracked before, the 12
    # left are the reference's own (raman, egg noodle); raw served 314 (300 after the heat) before;
    # a listed cut food added whole is cut before it enters: 364 whole (483) before that.
    # 309 and 295 before a cooked form stopped standing for a listed uncooked one (the kitchen's
    # cooked pasta for uncooked spaghetti: now the uncooked form goes in, after the tree's heat).
    assert (s.raw_served, s.raw_entries, s.no_heat) == (310, 298, 157)
    # Substitutes by sense and role (item 3): 124 trees held 140 rejected substitutes (almond ->
    # peanut 18, seasoning -> cinnamon 20, cocoa -> chocolate 20); refused, 0. Whole 345 (454),
    # unlisted 586 (977), substitutes 629 (1,058) before; 1,008 uses before an object and a state
    # were read as one label in either order (sprout, bean: bean sprout, never brussel sprout).
    # 334 (440) and 618 (993) before chocolate chip stopped standing for a salad's chip, relish for
    # a cake's flavoring, and a juice for its own food listed cut (issue 44). 333 (437) before food
    # no knife cuts (water chopped, oil halved, melted butter listed cubed) stopped counting as a cut
    # ingredient arriving whole: a listing error, rules/cook.dl's listed_uncut; 325 (422) before no
    # vaguer kind and no sibling of many kinds stood in (the cook brings those, cut as listed).
    assert (s.whole, s.whole_ingredients) == (311, 404)
    assert s.uncracked == 12
    # 586 (967) and 617 (996) before a vaguer kind (honey -> sweetener), a sibling of many kinds
    # (spinach -> salad green) and a sibling for the dish's named food were refused (issue 44).
    assert (s.unlisted, s.unlisted_foods) == (591, 969)
    assert (s.not_reaching, s.not_reaching_ingredients) == (13, 13)
    assert (s.non_vessel, s.non_vessel_steps) == (0, 0)
    assert (s.substituting, s.substitute_uses) == (506, 718)
    assert (s.rejected, s.rejected_uses) == (0, 0)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_tree_written_by_hand_is_measured_as_it_is():
    """A lab recipe's true tree (foonkb.adapt.quality.held_out gives steps as UnitOccurrence): a batter
    of raw flour and egg, never baked, takes must-cook food in with no heating step."""
    from foonkb.adapt.measures import as_adaptation
    from foonkb.foon.model import UnitOccurrence

    batter = O("batter", ("mixed",), ("egg", "flour"), "bowl")
    steps = [UnitOccurrence((O("egg", ("cracked",), (), "bowl"), O("flour", ("powder",))), "mix", (batter,), "t.txt", 1)]
    recipe = Recipe("batter", "cake", (Ingredient("egg", "cracked", 1), Ingredient("flour", "powder", 2)), "t.txt")
    (m,) = measure_trees([as_adaptation(recipe, steps, batter)], NOT_FOOD)
    assert m.raw_entries == ((0, "egg"), (0, "flour")) and m.no_heat  # a cake must be baked
    assert m.not_reaching == () and m.unlisted == () and m.uncracked == ()
