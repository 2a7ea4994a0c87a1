"""Serving the dish once (issue 43): `consolidate`'s serve step is added only when no step of the
tree already serves the dish into that vessel.

`38f48cbd66`'s candidate 1 pours the smoothie into a glass, then pours milk into the blender once
more; its dish is in the blender, and the other candidates' dish is in a glass. Consolidate used
to add a last step pouring the blender into a glass a second time; the step that already did it
is now made the last step instead. Here candidate 1's pour once more changes nothing (it takes in
what it makes), so it is dropped as a no-op and the serving step is the last already.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from tiny_kb import foon_object as _object
from tiny_kb import loaded_kb

# slice a whole tomato; put the slices in a bowl; pour them into a glass.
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
O\tbowl
S\tcontains\t{tomato}
O\ttomato
S\tsliced
S\tin\t[bowl]
O\tglass
M\tpour
O\tglass
S\tcontains\t{tomato}
O\ttomato
S\tsliced
S\tin\t[glass]
//
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "knife"}, {"label": "bowl"}, {"label": "glass"}]




SLICE = {"input_nodes": [_object("tomato", ["whole"]), _object("knife")], "motion_node": "slice",
         "output_nodes": [_object("tomato", ["sliced"]), _object("knife")]}
PLACE = {"input_nodes": [_object("bowl"), _object("tomato", ["sliced"])], "motion_node": "pick-and-place",
         "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", ["sliced"], [], "bowl")]}
INTO_GLASS = {"input_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", ["sliced"], [], "bowl"), _object("glass")],
              "motion_node": "pour",
              "output_nodes": [_object("glass", [], ["tomato"]), _object("tomato", ["sliced"], [], "glass")]}
# candidate 1 pours into the glass, then pours the bowl again (its dish stays in the bowl)
AGAIN = {"input_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", ["sliced"], [], "bowl")], "motion_node": "pour",
         "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", ["sliced"], [], "bowl")]}
# candidate 2 puts the slices in the bowl by a motion the knowledge base does not know
CANDIDATES = [[SLICE, PLACE, INTO_GLASS, AGAIN], [SLICE, {**PLACE, "motion_node": "drop"}, INTO_GLASS]]
INSTRUCTIONS = "1. Slice the tomato.\n2. Put the slices in a bowl.\n3. Pour them into a glass.\n"


@pytest.fixture(scope="module")
def kb(tmp_path_factory):  # type: ignore[no-untyped-def]
    with loaded_kb(tmp_path_factory.mktemp("serve"), FOON_TEXT, KITCHEN, utensils=('knife', 'bowl', 'glass')) as knowledge:
        yield knowledge


def _files(tmp_path: Path) -> tuple[Path, list[Path]]:
    (tmp_path / "instructions").mkdir()
    (tmp_path / "instructions" / "r.txt").write_text(INSTRUCTIONS, encoding="utf-8")
    paths = []
    for n, candidate in enumerate(CANDIDATES, start=1):
        (tmp_path / "trees" / str(n)).mkdir(parents=True)
        path = tmp_path / "trees" / str(n) / "r.json"
        path.write_text(json.dumps(candidate, indent=1), encoding="utf-8")
        paths.append(path)
    recipe = tmp_path / "recipe.json"
    recipe.write_text(json.dumps({"id": "r", "type": "drinks", "ingredients": [{"object": "tomato", "state": "whole"}]}))
    return recipe, paths


@pytest.mark.slow  # a consolidation
def test_the_dish_already_poured_into_the_glass_is_not_poured_again(kb, tmp_path) -> None:
    recipe, paths = _files(tmp_path)
    result = kb.consolidate(recipe, *paths)
    assert result.passes
    assert result.backbone == 1
    # candidate 1's last pour changes nothing (it makes what it takes in): it is dropped, and
    # the step that serves the dish into the glass is the last already
    assert [(s.motion, [o.describe() for o in s.outputs]) for s in result.steps] == [
        ("slice", ["tomato (sliced)", "knife"]),
        ("pick-and-place", ["bowl containing {tomato}", "tomato (sliced) in [bowl]"]),
        ("pour", ["glass containing {tomato}", "tomato (sliced) in [glass]"]),
    ]
    assert result.goal.describe() == "glass containing {tomato}"
    assert [r.text() for r in result.repairs] == [
        "drops step 4 of candidate 1 (pour): it changes nothing: it makes what it takes in"]
