"""The consolidate bench: the lab's merge rule as its baseline, and its totals as docs/llm-trees.md states them."""

from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

import duckdb
import pytest

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "bench"))
from lab_baseline import as_replayable, baseline, merge  # the bench's own module

UTENSILS = {"cutting board", "knife", "bowl"}


def _o(label: str, states=(), container=None, ingredients=()) -> dict:  # type: ignore[no-untyped-def,type-arg]
    return {"label": label, "states": list(states), "ingredients": list(ingredients), "container": container}


def _u(motion: str, inputs: list, outputs: list) -> dict:  # type: ignore[type-arg]
    return {"input_nodes": inputs, "motion_node": motion, "output_nodes": outputs}


WHOLE = _o("tomato", ["whole"])
ON_BOARD = _o("tomato", ["whole"], "cutting board")
CHOPPED = _o("tomato", ["chopped"], "cutting board")
SLICED = _o("tomato", ["sliced"], "cutting board")
PLACE = _u("pick-and-place", [WHOLE, _o("cutting board")], [ON_BOARD])
CUT = _u("cut", [ON_BOARD, _o("knife")], [CHOPPED, _o("knife")])
CHOP = _u("chop", [ON_BOARD, _o("knife")], [CHOPPED, _o("knife")])
SLICE = _u("slice", [ON_BOARD, _o("knife")], [SLICED, _o("knife")])
SLICED_TO_BOWL = _u("pick-and-place", [SLICED, _o("bowl")], [_o("tomato", ["sliced"], "bowl")])
CHOPPED_TO_BOWL = _u("pick-and-place", [CHOPPED, _o("bowl")], [_o("tomato", ["chopped"], "bowl")])
SEQUENCES = [["whole", "chopped"]]  # whole to sliced is not in this transition model


def test_the_lab_keeps_known_changes_once_and_takes_the_first_producer() -> None:
    first = [PLACE, CUT, SLICE]  # its dish, sliced tomato on the board, is dropped: whole to sliced is unknown
    second = [PLACE, CHOP, CHOPPED_TO_BOWL]
    assert merge([first, second], {("whole", "chopped")}, UTENSILS) == [PLACE, CUT, CHOP, CHOPPED_TO_BOWL]
    # the goal falls to the second candidate's dish; the chopped tomato's first producer is the
    # first candidate's `cut`, not the second's own `chop`
    assert baseline([first, second], SEQUENCES, UTENSILS) == [PLACE, CUT, CHOPPED_TO_BOWL]


def test_the_lab_keeps_what_is_left_of_the_first_candidates_dish() -> None:
    from consolidate_llm_trees import independent_replay

    first = [PLACE, SLICE, SLICED_TO_BOWL]  # the slice is dropped, the move to the bowl kept
    second = [PLACE, CHOP, CHOPPED_TO_BOWL]
    tree = baseline([first, second], SEQUENCES, UTENSILS)
    assert tree == [SLICED_TO_BOWL]  # the first candidate's dish is made, by a step whose input nothing makes
    replayable = as_replayable(tree, ["tomato"])
    assert replayable["goal"] == _o("tomato", ["sliced"], "bowl")
    # as check allows, the cook brings a listed single food in whatever form a step takes it in
    assert replayable["brought"] == [SLICED]
    assert as_replayable([PLACE, CHOP], ["tomato"])["brought"] == [WHOLE, ON_BOARD]
    kitchen = {("bowl", frozenset(), (), None)}
    assert independent_replay(replayable, kitchen, UTENSILS) == []
    assert independent_replay(replayable, set(), UTENSILS) == ["step 1: bowl not at hand"]
    assert independent_replay(as_replayable(tree, ["tomato", "basil"]), kitchen, UTENSILS) == ["basil does not reach the dish"]
    assert baseline([[SLICE], "not a tree", [{"input_nodes": []}]], SEQUENCES, UTENSILS) == []


@pytest.mark.slow
def test_the_bench_totals_are_what_docs_llm_trees_states(universal_derived_db) -> None:
    from consolidate_llm_trees import per_recipe

    con = duckdb.connect(str(universal_derived_db), read_only=True)
    try:
        _, rows, missing, _ = per_recipe(con)
    finally:
        con.close()
    assert missing == []
    assert len(rows) == 18
    totals = {
        "readable": sum(r["readable"] for r in rows),
        "candidates passing check": sum(r["candidates passing check"] for r in rows),
        "candidates replaying": sum(r["candidates replaying"] for r in rows),
        "best passes check": sum(r["best passes check"] for r in rows),
        "best replays": sum(r["best replays"] for r in rows),
        "consolidated passes check": sum(r["consolidated passes check"] for r in rows),
        "consolidated bench replay": sum(r["consolidated bench replay"] for r in rows),
        "lab trees": sum(bool(r["lab steps"]) for r in rows),
        "lab steps": sum(r["lab steps"] for r in rows),
        "lab passes check": sum(r["lab passes check"] for r in rows),
        "lab replays": sum(r["lab replays"] for r in rows),
        "lowest share": round(min(r["share from candidates"] for r in rows if r["consolidated passes check"]), 2),
        "candidate units": sum(r["candidate units"] for r in rows),
        "lab units kept": sum(r["lab units kept"] for r in rows),
        "lab defects": sum(r["lab defects"] for r in rows),
        "lab fewest defects": min(r["lab defects"] for r in rows),
        "lab rules": dict(sum((r["lab rules"] for r in rows), Counter())),
    }
    assert totals == TOTALS
    doc = (REPO / "docs" / "llm-trees.md").read_text(encoding="utf-8")
    for line in DOC_LINES:
        assert line in doc


TOTALS: dict[str, object] = {
    "readable": 64, "candidates passing check": 0, "candidates replaying": 0,
    "best passes check": 0, "best replays": 0, "consolidated passes check": 17, "consolidated bench replay": 17,
    "lab trees": 18, "lab steps": 121, "lab passes check": 0, "lab replays": 0, "lowest share": 0.75,
    "candidate units": 633, "lab units kept": 537, "lab defects": 177, "lab fewest defects": 2,
    "lab rules": {"used-unmade": 123, "never-reaches": 23, "unseen-state-change": 10, "unknown-motion": 5, "not-brought": 4,
                  "from-nothing": 3, "unknown-state": 9},
}
DOC_LINES = [
    "| best single candidate | 0 | 0 |",
    "| consolidated tree | 17 | 17 |",
    "| the lab's merge rule | 0 | 0 |",
    "64 readable of 68; none passes `check` and none the bench's replay.",
    "The lab's merge keeps 537 distinct units of the candidates' 633 units",
    "tree for all 18 recipes",
    ("121 steps, with 177 `check` defects (`used-unmade` 123, `never-reaches` 23,\n  `unseen-state-change` 10, "
    "`unknown-motion` 5, `unknown-state` 9, `not-brought` 4, `from-nothing` 3). The fewest a tree of it has is 2."),
    "so 17 of its trees pass where none of the baseline's does",
]
