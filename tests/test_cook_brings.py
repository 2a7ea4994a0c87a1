"""What the cook brings: only raw listed ingredients, as the recipe lists them (issue 43).

The same rule in `check` (rules/check.dl's `brought`) and `consolidate`
(foonkb.llm.check.CookBrings): a single food the recipe lists, in no container, in no processed
state (one some unit of the knowledge base makes from another state) that the recipe does not
name for it and the kitchen does not hold it in. Everything else a step must make.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from foonkb.loader.recipes import read_recipe
from tiny_kb import foon_object as _object
from tiny_kb import loaded_kb

from foonkb.foon.model import FoonObject
from foonkb.llm.check import CookBrings
from foonkb.plan.replay import kitchen_from_database

# slice a whole tomato; put the slices in a bowl; mix them with salt; chop an onion.
FOON_TEXT = """//
O\ttomato
S\twhole
O\tknife
M\tslice
O\ttomato
S\tsliced
O\tknife
//
O\tbowl
O\ttomato
S\tsliced
M\tpick-and-place
O\tbowl
S\tcontains\t{tomato}
O\ttomato
S\tsliced
S\tin\t[bowl]
//
O\ttomato
S\tsliced
S\tin\t[bowl]
O\tsalt
S\tgranulated
M\tmix
O\tsalad
S\tcontains\t{tomato,salt}
S\tin\t[bowl]
//
O\tonion
S\twhole
O\tknife
M\tchop
O\tonion
S\tchopped
O\tknife
//
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "knife"}, {"label": "bowl"},
           {"label": "salt", "states": ["granulated"]}, {"label": "onion", "states": ["chopped"], "container": "bowl"}]




SLICE = {"input_nodes": [_object("tomato", ["whole"]), _object("knife")], "motion_node": "slice",
         "output_nodes": [_object("tomato", ["sliced"]), _object("knife")]}
PLACE = {"input_nodes": [_object("bowl", ["empty"]), _object("tomatoes", ["sliced"])], "motion_node": "pick-and-place",
         "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomatoes", ["sliced"], [], "bowl")]}
MIX = {"input_nodes": [_object("tomato", ["sliced"], [], "bowl"), _object("salt", ["granulated"])], "motion_node": "mix",
       "output_nodes": [_object("salad", [], ["tomato", "salt"], "bowl")]}


@pytest.fixture(scope="module")
def kb(tmp_path_factory):  # type: ignore[no-untyped-def]
    with loaded_kb(tmp_path_factory.mktemp("brings"), FOON_TEXT, KITCHEN, utensils=('knife', 'bowl')) as knowledge:
        yield knowledge


def _write(tmp_path: Path, name: str, data: object) -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def _recipe(tmp_path: Path, *listed: tuple[str, str | None]) -> Path:
    return _write(tmp_path, "recipe.json", {"id": "r", "type": "salad", "ingredients": [{"object": o, "state": s} for o, s in listed]})


def _used_unmade(kb, tmp_path: Path, obj: dict, *listed: tuple[str, str | None]) -> list[str]:  # type: ignore[no-untyped-def, type-arg]
    tree = _write(tmp_path, "tree.json", [{"input_nodes": [obj, _object("knife")], "motion_node": "slice",
                                           "output_nodes": [_object(obj["label"], ["sliced"]), _object("knife")]}])
    found = kb.check(tree, recipe=_recipe(tmp_path, *listed)).defects
    return [d.text().replace(f"{tmp_path}/", "") for d in found if d.rule == "used-unmade"]


def test_check_the_cook_brings_a_listed_food_raw(kb, tmp_path) -> None:
    assert _used_unmade(kb, tmp_path, _object("tomato", ["whole"]), ("tomato", None)) == []  # whole: no unit makes it
    assert _used_unmade(kb, tmp_path, _object("tomato"), ("tomato", None)) == []


def test_check_not_in_a_processed_state_the_recipe_does_not_name(kb, tmp_path) -> None:
    assert _used_unmade(kb, tmp_path, _object("tomato", ["sliced"]), ("tomato", None)) == [
        ("tree.json:1: step 1 (slice): tomato (sliced): used, but no earlier step makes it and the kitchen does not hold it; "
        "the recipe lists tomato, and the cook brings it only as listed (no processed state the recipe does not name, "
        "in no container) [used-unmade]"),
    ]
    # the recipe names the state: the cook brings it so
    assert _used_unmade(kb, tmp_path, _object("tomato", ["sliced"]), ("tomato", "sliced")) == []
    # a processed state the kitchen holds the food in (onion (chopped) in [bowl]) is a form the cook has
    assert _used_unmade(kb, tmp_path, _object("onion", ["chopped"]), ("onion", None)) == []


def test_check_not_already_in_a_vessel(kb, tmp_path) -> None:
    (line,) = _used_unmade(kb, tmp_path, _object("tomato", ["whole"], [], "bowl"), ("tomato", None))
    assert line.startswith("tree.json:1: step 1 (slice): tomato (whole) in [bowl]: used, but no earlier step makes it")
    assert kb.sql("select count(*) from check_kitchen_forms where label = 'onion' and state = 'chopped'").fetchall() == [(1,)]


def test_the_rule_in_python_is_the_rules(kb, tmp_path) -> None:
    recipe = read_recipe(_recipe(tmp_path, ("tomato", None), ("onion", None), ("salt", "granulated")), purpose="check")
    kb.check(_write(tmp_path, "t.json", [SLICE]), recipe=recipe.path)  # makes the transition model
    cook = CookBrings.of(kb.con, recipe, kitchen_from_database(kb.con))
    assert cook.processed == frozenset({"sliced", "chopped"})
    assert [cook.brings(o) for o in (
        FoonObject("tomato", ("whole",)), FoonObject("tomato", ("sliced",)), FoonObject("tomato", ("whole",), (), "bowl"),
        FoonObject("onion", ("chopped",)), FoonObject("salt", ("granulated",)), FoonObject("basil"),
        FoonObject("tomato", (), ("salt",)),
    )] == [True, False, False, True, True, False, False]


def test_consolidate_makes_the_processed_food_with_a_candidates_step(kb, tmp_path) -> None:
    recipe = _recipe(tmp_path, ("tomato", None), ("salt", None))
    first, second = _write(tmp_path, "c1.json", [PLACE, MIX]), _write(tmp_path, "c2.json", [SLICE])
    result = kb.consolidate(recipe, first, second)
    assert result.passes
    # the cook does not bring tomato (sliced): candidate 2's slice makes it
    assert [(s.motion, s.source) for s in result.steps] == [
        ("slice", "candidate 2"), ("pick-and-place", "candidate 1"), ("mix", "candidate 1"),
    ]
    assert result.brought == ()  # the kitchen holds tomato (whole)
    assert "tomato (whole)" in [o.describe() for o in result.given]


def test_consolidate_without_a_step_takes_the_raw_food_and_says_so(kb, tmp_path) -> None:
    recipe = _recipe(tmp_path, ("tomato", None), ("salt", None))
    result = kb.consolidate(recipe, _write(tmp_path, "c1.json", [PLACE, MIX]))
    assert result.passes
    assert [o.describe() for o in result.brought] == ["tomato"]
    # the place would turn the raw tomato into sliced: dropped; the mix takes the raw tomato
    assert [r.text() for r in result.repairs] == [
        ("drops step 1 of candidate 1 (pick-and-place): the knowledge base has never seen tomato turned from (no state) "
        "into sliced; what it makes of tomato is taken as the cook brings it"),
        ("step 1: takes tomato for tomato (sliced) in [bowl]: no step makes the latter, and the cook brings a listed food "
        "only raw, as the recipe lists it, in no container"),
    ]
