"""The leave-one-out measures of issue 21 (foonkb.adapt.quality): a lab subgraph read as the recipe it
is (dish, type, raw ingredients), the motion-multiset Jaccard and the ingredient recall, on small
hand-made cases whose answers are counted by hand."""

from __future__ import annotations

import json

from foonkb.adapt.quality import held_out, ingredient_recall, motion_jaccard
from foonkb.foon.model import FoonObject


def node(label, states=(), ingredients=(), container=None):
    return {"label": label, "states": list(states), "ingredients": list(ingredients), "container": container}


SUBGRAPH = [
    {"input_nodes": [node("bowl", ["empty"]), node("egg", ["whole"])], "motion_node": "crack",
     "output_nodes": [node("bowl", [], ["egg"]), node("egg", ["cracked"], [], "bowl")]},
    {"input_nodes": [node("egg", ["cracked"], [], "bowl"), node("salt", ["granulated"], [], "shaker"), node("whisk")],
     "motion_node": "mix", "output_nodes": [node("omelette mixture", ["mixed"], ["egg", "salt"], "bowl"), node("whisk")]},
    {"input_nodes": [node("omelette mixture", ["mixed"], ["egg", "salt"], "bowl"), node("pan", ["hot"])],
     "motion_node": "cook", "output_nodes": [node("omelette", ["cooked"], ["egg", "salt"], "pan"), node("bowl", ["empty"])]},
]


def test_a_subgraph_is_read_as_the_recipe_it_is(tmp_path):
    path = tmp_path / "0001-omelette.json"
    path.write_text(json.dumps(SUBGRAPH))
    categories = [(["omelette", "omelet", "egg"], ["frittata"]), (["cake"], ["omelette"])]
    held = held_out(path, {"bowl", "whisk", "pan", "shaker"}, categories)
    assert held is not None
    # The dish: made, never taken in, no utensil, with the most ingredients (the empty bowl is a utensil).
    assert held.dish == FoonObject("omelette", ("cooked",), ("egg", "salt"), "pan")
    assert held.recipe.type == "cake"  # the first category listing the dish's label, before names
    assert [(i.object, i.state) for i in held.recipe.ingredients] == [("egg", "whole"), ("salt", "granulated")]
    assert len(held.steps) == 3 and held.recipe.id == "0001-omelette"
    by_name = held_out(path, {"bowl", "whisk", "pan", "shaker"}, [(["omelette", "omelet"], ["frittata"])])
    assert by_name is not None and by_name.recipe.type == "omelette"
    assert held_out(path, {"bowl", "whisk", "pan", "shaker"}, [(["cake"], ["muffin"])]) is None


def test_motion_jaccard_counts_repeats():
    # {pour: 2, mix: 1} against {pour: 1, mix: 1, cook: 1}: shared 2, combined 4.
    assert motion_jaccard(["pour", "pour", "mix"], ["pour", "mix", "cook"]) == 0.5
    assert motion_jaccard([], []) == 1.0 and motion_jaccard(["mix"], []) == 0.0


def test_ingredient_recall_reads_labels_and_what_objects_hold():
    objects = [FoonObject("bowl", (), ("egg",)), FoonObject("salt", ("granulated",), (), "shaker")]
    assert ingredient_recall(["egg", "salt", "pepper"], objects, {"bowl", "shaker"}) == 2 / 3
    assert ingredient_recall(["bowl"], objects, {"bowl", "shaker"}) == 0.0  # a utensil is no food
