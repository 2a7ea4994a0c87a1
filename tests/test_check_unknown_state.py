"""A state the knowledge base never has (issue 43): `check`'s `unknown-state`, and `consolidate`
reading it as a known state where it spells or ends with one.

`smallpieces` is no state of any object of the universal FOON's units or kitchen, so it is neither
raw (the cook could bring a food in it) nor processed: a food taken as given in it is unknown, reported
at the step that takes it in, and the cook does not bring it. `consolidate` reads `roughlysliced` as
`sliced` (the known state it ends with) and `ripe` as no state, each a merge with its reason.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from tiny_kb import foon_object as _object
from tiny_kb import loaded_kb

# slice a whole tomato; put the slices in a bowl.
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
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "knife"}, {"label": "bowl"}]




def _place(state: str) -> dict:  # type: ignore[type-arg]
    return {"input_nodes": [_object("bowl"), _object("tomato", [state])], "motion_node": "pick-and-place",
            "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", [state], [], "bowl")]}


@pytest.fixture(scope="module")
def kb(tmp_path_factory):  # type: ignore[no-untyped-def]
    with loaded_kb(tmp_path_factory.mktemp("unknown-state"), FOON_TEXT, KITCHEN, utensils=('knife', 'bowl')) as knowledge:
        yield knowledge


def _files(tmp_path: Path, tree: object) -> tuple[Path, Path]:
    (tmp_path / "tree.json").write_text(json.dumps(tree, indent=1), encoding="utf-8")
    (tmp_path / "recipe.json").write_text(json.dumps({"id": "r", "type": "salad", "ingredients": [{"object": "tomato", "state": "whole"}]}))
    return tmp_path / "tree.json", tmp_path / "recipe.json"


@pytest.mark.slow  # two checks on a fresh knowledge base
def test_a_state_no_object_of_the_knowledge_base_is_in_is_unknown_not_raw(kb, tmp_path) -> None:
    tree, recipe = _files(tmp_path, [_place("whole")])
    assert kb.check(tree, recipe).ok  # whole is a state the knowledge base has: the cook brings the tomato
    tree, recipe = _files(tmp_path, [_place("smallpieces")])
    lines = [line.replace(str(tmp_path) + "/", "") for line in kb.check(tree, recipe).lines()]
    assert lines == [
        ("tree.json:2: step 1 (pick-and-place): tomato (smallpieces): used, but no earlier step makes it and the kitchen "
         "does not hold it; the recipe lists tomato, and the cook brings it only as listed (no processed state the "
         "recipe does not name, in no container) [used-unmade]"),
        ("tree.json:2: step 1 (pick-and-place): tomato (smallpieces): in state 'smallpieces', which no object of the "
         "knowledge base is in and the recipe does not list for tomato [unknown-state]"),
        "tree.json: 1 step(s), 2 defect(s)",
    ]
    assert kb.sql("select rule, detail from check_defects where rule = 'unknown-state'").fetchall() == [
        ("unknown-state", "smallpieces")]


@pytest.mark.slow  # a consolidation
def test_consolidate_reads_an_unknown_state_as_the_known_one_it_ends_with_else_as_none(kb, tmp_path) -> None:
    slice_ = {"input_nodes": [_object("tomato", ["whole", "ripe"]), _object("knife")], "motion_node": "slice",
              "output_nodes": [_object("tomato", ["roughlysliced"]), _object("knife")]}
    tree, recipe = _files(tmp_path, [slice_, _place("roughlysliced")])
    result = kb.consolidate(recipe, tree)
    assert result.passes
    assert [m.describe() for m in result.merges if m.label.startswith("(")] == [
        "(ripe) -> (no state): a state no object of the knowledge base is in and the recipe does not list, read as no state",
        ("(roughlysliced) -> (sliced): a state the knowledge base does not have, read as the known state it spells "
         "or ends with"),
    ]
    assert [[o.describe() for o in s.outputs] for s in result.steps] == [
        ["tomato (sliced)", "knife"], ["bowl containing {tomato}", "tomato (sliced) in [bowl]"]]
