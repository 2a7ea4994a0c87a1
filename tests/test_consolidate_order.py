"""`foonkb consolidate` orders the tree by the recipe's instructions (issue 43).

A hand-made recipe whose instructions slice the cucumber before the tomato, and a candidate that
slices the tomato first: the consolidated tree follows the instructions where its needs allow
(the dish's step stays last), and every output names each step's instruction line.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from tiny_kb import foon_object as _object
from tiny_kb import loaded_kb

import foonkb
from foonkb.foon.model import FoonObject
from foonkb.llm.order import (
    best_line,
    in_instruction_order,
    read_instructions,
    stem,
    step_words,
    words,
)

FOON_TEXT = """//
O\ttomato
S\twhole
O\tknife
M\tslice
O\ttomato
S\tsliced
O\tknife
//
O\tcucumber
S\twhole
O\tknife
M\tslice
O\tcucumber
S\tsliced
O\tknife
//
O\ttomato
S\tsliced
O\tcucumber
S\tsliced
O\tbowl
M\tmix
O\tsalad
S\tcontains\t{tomato,cucumber}
S\tin\t[bowl]
//
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "cucumber", "states": ["whole"]},
           {"label": "knife"}, {"label": "bowl"}]




def _slice(food: str) -> dict:  # type: ignore[type-arg]
    return {"input_nodes": [_object(food, ["whole"]), _object("knife")], "motion_node": "slice",
            "output_nodes": [_object(food, ["sliced"]), _object("knife")]}


MIX = {"input_nodes": [_object("tomato", ["sliced"]), _object("cucumber", ["sliced"]), _object("bowl")], "motion_node": "mix",
       "output_nodes": [_object("salad", [], ["tomato", "cucumber"], "bowl")]}
CANDIDATE = [_slice("tomato"), _slice("cucumber"), MIX]  # the tomato first
RECIPE = {"id": "r", "type": "salad", "ingredients": [{"object": "tomato", "state": None}, {"object": "cucumber", "state": None}]}
INSTRUCTIONS = "1. Slice the cucumbers thinly.\n2. Slice the tomatoes.\n\n3. Mix them in a bowl into a salad.\n"


@pytest.fixture(scope="module")
def kb(tmp_path_factory):  # type: ignore[no-untyped-def]
    with loaded_kb(tmp_path_factory.mktemp("order"), FOON_TEXT, KITCHEN, utensils=('knife', 'bowl')) as knowledge:
        yield knowledge


def _layout(tmp_path: Path, instructions: str | None) -> tuple[Path, Path]:
    """The llm-trees layout: trees/1/r.json, instructions/r.txt."""
    (tmp_path / "trees" / "1").mkdir(parents=True)
    candidate = tmp_path / "trees" / "1" / "r.json"
    candidate.write_text(json.dumps(CANDIDATE), encoding="utf-8")
    if instructions is not None:
        (tmp_path / "instructions").mkdir()
        (tmp_path / "instructions" / "r.txt").write_text(instructions, encoding="utf-8")
    recipe = tmp_path / "r.json"
    recipe.write_text(json.dumps(RECIPE), encoding="utf-8")
    return recipe, candidate


def test_without_instructions_the_tree_keeps_the_candidates_order(kb, tmp_path) -> None:
    recipe, candidate = _layout(tmp_path, None)
    result = kb.consolidate(recipe, candidate)
    assert result.passes
    assert [s.inputs[0].label for s in result.steps] == ["tomato", "cucumber", "tomato"]
    assert [s.instruction for s in result.steps] == [None, None, None]
    assert result.to_json()["instructions"] is None


def test_the_tree_follows_the_instructions_where_the_search_did_not(kb, tmp_path) -> None:
    recipe, candidate = _layout(tmp_path, INSTRUCTIONS)
    result = kb.consolidate(recipe, candidate)
    assert result.passes and result.replays
    assert [(s.motion, s.inputs[0].label, s.instruction) for s in result.steps] == [
        ("slice", "cucumber", 1), ("slice", "tomato", 2), ("mix", "tomato", 3),
    ]
    assert [s.origin.step for s in result.steps] == [2, 1, 3]
    assert (result.out_of_order_before, result.out_of_order) == (1, 0)
    data = result.to_json()
    assert data["instructions"].endswith("instructions/r.txt")
    assert [(s["step"], s["instruction"], s["instruction_text"]) for s in data["steps"]] == [
        (1, 1, "Slice the cucumbers thinly."), (2, 2, "Slice the tomatoes."), (3, 3, "Mix them in a bowl into a salad."),
    ]
    text = result.text()
    assert "# candidate 1; instruction 1\n" in text and "# candidate 1; instruction 3\n" in text
    assert "# order: the recipe's instructions (" in text


def test_a_step_is_never_put_before_what_it_needs(kb, tmp_path) -> None:
    # the mix carries out line 1 here, yet needs both slices: it stays last
    recipe, candidate = _layout(tmp_path, "1. Mix the salad in a bowl.\n2. Slice the tomato.\n3. Slice the cucumber.\n")
    result = kb.consolidate(recipe, candidate)
    assert result.passes
    assert [(s.motion, s.inputs[0].label, s.instruction) for s in result.steps] == [
        ("slice", "tomato", 2), ("slice", "cucumber", 3), ("mix", "tomato", 1),
    ]
    assert result.out_of_order == 2


def test_words_stems_and_the_lowest_line_first() -> None:
    assert [stem(w) for w in ("sliced", "slices", "slice", "chopped", "chop", "berries", "tomatoes")] == [
        "slic", "slic", "slic", "chop", "chop", "berry", "tomato"]
    assert words("Slice the tomatoes, and add them") == {"slic", "tomato", "add"}
    lines = [words("Slice the cucumber."), words("Slice the tomato."), words("Slice the tomato again.")]
    said = step_words("slice", [FoonObject("tomato", ("whole",))], [FoonObject("tomato", ("sliced",))])
    assert said == {"slic": 2, "tomato": 1}
    assert best_line(said, lines, None) == 2
    assert best_line(said, lines, 3) == 3  # a tie: at or after the previous step's line
    assert best_line({"pour": 2, "milk": 1}, lines, None) is None
    # the motion counts twice: sprinkling almonds is line 2, not the line with the glass and the drink
    said = step_words("sprinkle", [FoonObject("drink", (), (), "glass"), FoonObject("almond")], [FoonObject("drink", (), ("almond",), "glass")])
    assert best_line(said, [words("Pour the drink into a glass."), words("Sprinkle some almonds on top.")], 1) == 2
    # 0 and 1 free; 2 needs 0; 3 (the dish) last: 1 has the lowest line, and 2 takes it from nothing
    assert in_instruction_order([2, 1, None, 3], lambda j, i: (j, i) == (2, 0), 3) == [1, 0, 2, 3]


def test_unreadable_instructions_are_one_line_naming_the_file(tmp_path) -> None:
    bad = tmp_path / "r.txt"
    bad.write_bytes(b"\xff\xfe1. x")
    with pytest.raises(foonkb.FoonkbError, match=r"r\.txt: cannot read the instructions"):
        read_instructions(bad)
