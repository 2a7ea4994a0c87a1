"""A step that outputs a food nothing brought in (issue 43): `check`'s `from-nothing` rule.

A language model's step may make a food out of nothing: `ginger (shred)` comes out of a pour that
took no ginger in (the consolidated `033ad64d65`). Its name then brings it into the step's
mixtures, so `not-brought` says nothing; `from-nothing` does: a single food output that no input
carries (by its label, its ingredients, what it held earlier) nor becomes, as a unit of the
knowledge base turns an egg into egg white (`rules/transitions.dl`'s `label_becomes`).
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest
from tiny_kb import foon_object as _object
from tiny_kb import loaded_kb

# slice a whole tomato; put the slices in a bowl; crack an egg into egg white and egg yolk.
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
O\tegg
S\twhole
O\tbowl
M\tcrack
O\tegg white
S\tin\t[bowl]
O\tegg yolk
S\tin\t[bowl]
//
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "knife"}, {"label": "bowl"}, {"label": "egg", "states": ["whole"]}]




CLEAN = [
    {
        "input_nodes": [_object("tomato", ["whole"]), _object("knife")],
        "motion_node": "slice",
        "output_nodes": [_object("tomato", ["sliced"]), _object("knife")],
    },
    {
        "input_nodes": [_object("bowl"), _object("tomato", ["sliced"])],
        "motion_node": "pick-and-place",
        "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", ["sliced"], [], "bowl")],
    },
]


@pytest.fixture(scope="module")
def kb(tmp_path_factory):  # type: ignore[no-untyped-def]
    with loaded_kb(tmp_path_factory.mktemp("from-nothing"), FOON_TEXT, KITCHEN, utensils=('knife', 'bowl')) as knowledge:
        yield knowledge


def _lines(kb, tmp_path: Path, tree: object) -> list[str]:  # type: ignore[no-untyped-def]
    path = tmp_path / "tree.json"
    path.write_text(json.dumps(tree, indent=1), encoding="utf-8")
    return [line.replace(str(tmp_path) + "/", "") for line in kb.check(path).lines()]


@pytest.mark.slow  # two checks on a fresh knowledge base
def test_a_food_out_of_a_step_that_took_none_in(kb, tmp_path) -> None:
    assert _lines(kb, tmp_path, CLEAN) == ["tree.json: 2 step(s), no defect"]
    tree = copy.deepcopy(CLEAN)
    tree[1]["output_nodes"] = [_object("bowl", [], ["tomato", "ginger"]), _object("tomato", ["sliced"], [], "bowl"),
                               _object("ginger", ["shred"], [], "bowl")]
    # The ginger's own name brings it into the bowl (no not-brought); the ginger is the defect.
    assert _lines(kb, tmp_path, tree) == [
        ("tree.json:37: step 2 (pick-and-place): ginger (shred) in [bowl]: made, but no input of the step carries "
         "ginger nor anything a unit of the knowledge base turns into it [from-nothing]"),
        "tree.json: 2 step(s), 1 defect(s)",
    ]
    rows = kb.sql("select rule, step, detail from check_defects").fetchall()
    assert rows == [("from-nothing", 2, None)]


@pytest.mark.slow  # two checks
def test_what_a_unit_of_the_knowledge_base_turns_a_food_into_is_no_defect(kb, tmp_path) -> None:
    cracked = [{
        "input_nodes": [_object("egg", ["whole"]), _object("bowl")],
        "motion_node": "crack",
        "output_nodes": [_object("egg white", [], [], "bowl"), _object("egg yolk", [], [], "bowl")],
    }]
    assert _lines(kb, tmp_path, cracked) == ["tree.json: 1 step(s), no defect"]
    assert kb.sql("select * from check_kb_becomes where \"from\" = 'egg' order by all").fetchall() == [
        ("egg", "egg white"), ("egg", "egg yolk")]
    cracked[0]["input_nodes"][0] = _object("tomato", ["whole"])  # no unit turns a tomato into egg white
    assert [line for line in _lines(kb, tmp_path, cracked) if "[from-nothing]" in line] == [
        ("tree.json:2: step 1 (crack): egg white in [bowl]: made, but no input of the step carries egg white "
         "nor anything a unit of the knowledge base turns into it [from-nothing]"),
        ("tree.json:2: step 1 (crack): egg yolk in [bowl]: made, but no input of the step carries egg yolk "
         "nor anything a unit of the knowledge base turns into it [from-nothing]"),
    ]


@pytest.mark.slow  # a consolidation
def test_consolidate_takes_the_food_in_or_drops_it(kb, tmp_path) -> None:
    """The listed ginger the step makes out of nothing is added as an input (the cook brings it);
    the unlisted basil is dropped from the outputs, and from the bowl its name brought it into."""
    tree = copy.deepcopy(CLEAN)
    tree[1]["output_nodes"] = [_object("bowl", [], ["tomato", "ginger", "basil"]), _object("tomato", ["sliced"], [], "bowl"),
                               _object("ginger", ["whole"], [], "bowl"), _object("basil", ["sliced"], [], "bowl")]
    (tmp_path / "tree.json").write_text(json.dumps(tree, indent=1), encoding="utf-8")
    (tmp_path / "recipe.json").write_text(json.dumps({"id": "r", "type": "salad", "ingredients": [
        {"object": "tomato", "state": "whole"}, {"object": "ginger", "state": "whole"}]}), encoding="utf-8")
    result = kb.consolidate(tmp_path / "recipe.json", tmp_path / "tree.json")
    assert result.passes
    assert [r.text() for r in result.repairs if "ginger" in r.what or "basil" in r.what] == [
        "step 2: adds ginger (whole) as an input: the step makes ginger (whole) in [bowl], and no input carries ginger",
        ("step 2: drops the output basil (sliced) in [bowl]: no input of the step carries basil nor anything the "
         "knowledge base turns into it, and the recipe does not list it"),
        "step 2: drops basil from bowl containing {tomato, ginger, basil}: no input of the step brings it and the recipe does not list it",
    ]
    last = result.steps[-1]
    assert [o.describe() for o in last.inputs] == ["bowl", "tomato (sliced)", "ginger (whole)"]
    assert [o.describe() for o in last.outputs] == ["bowl containing {tomato, ginger}", "tomato (sliced) in [bowl]",
                                                    "ginger (whole) in [bowl]"]
