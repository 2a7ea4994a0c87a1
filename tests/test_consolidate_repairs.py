"""`foonkb consolidate`'s smaller repairs (issue 43): a glued label split only where the split
reads as one thing, the merge saying why not otherwise; `shred` and `piece` stemmed as `shredded`
and `pieces` are; a step that changes nothing dropped, and the repair named.

Hand-made candidates over the tiny knowledge base of tests/test_consolidate.py.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import test_consolidate
from test_consolidate import MIX, PLACE, POUR, RECIPE, SLICE, _object

from foonkb.llm.order import stem

tiny, kb = test_consolidate.tiny, test_consolidate.kb  # its fixtures: the tiny knowledge base


def _files(tmp_path: Path, *candidates: object) -> tuple[Path, list[Path]]:
    recipe = tmp_path / "recipe.json"
    recipe.write_text(json.dumps(RECIPE), encoding="utf-8")
    paths = []
    for n, candidate in enumerate(candidates, start=1):
        paths.append(tmp_path / f"c{n}.json")
        paths[-1].write_text(json.dumps(candidate), encoding="utf-8")
    return recipe, paths


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_label_gluing_two_listed_foods_is_not_split_and_the_merge_says_why(kb, tmp_path) -> None:
    # tomatosalt: tomato and salt, both listed; tomatoblob: no run ending with blob names anything
    glued = {**MIX, "output_nodes": [_object("salad", [], ["tomatosalt", "tomatoblob"], "bowl")]}
    recipe, paths = _files(tmp_path, [SLICE, PLACE, glued, POUR])
    result = kb.consolidate(recipe, *paths)
    merges = {m.label: m for m in result.merges}
    assert (merges["tomatosalt"].name, merges["tomatosalt"].reason, merges["tomatosalt"].words) == (
        "tomatosalt", "no split", "tomato salt")
    assert merges["tomatosalt"].describe() == (
        "tomatosalt -> tomatosalt: the words 'tomato salt' glued together, but tomato names another food the recipe "
        "lists, so reading it as the last one would lose that food: left as written")
    assert merges["tomatoblob"].describe() == (
        "tomatoblob -> tomatoblob: the words 'tomato blob' glued together, but no run of them ending with the last is a "
        "name of the recipe or the knowledge base: left as written")
    assert f"# merge {merges['tomatosalt'].describe()}" in result.text()
    assert {"label": "tomatosalt", "name": "tomatosalt", "state": None, "reason": "no split", "words": "tomato salt"} in \
        result.to_json()["merges"]


def test_shred_and_piece_stem_as_shredded_and_pieces_do() -> None:
    assert {stem(w) for w in ("shred", "shreds", "shredded", "shredding")} == {"shred"}
    assert {stem(w) for w in ("piece", "pieces")} == {stem("piece")}
    assert [stem(w) for w in ("sliced", "slices", "slice", "chopped", "chop")] == ["slic", "slic", "slic", "chop", "chop"]


# a pour of the tomatoes in the bowl that gives the same tomatoes in the same bowl
STILL = {"input_nodes": PLACE["output_nodes"], "motion_node": "pour", "output_nodes": PLACE["output_nodes"]}


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_step_that_changes_nothing_is_dropped_and_the_repair_named(kb, tmp_path) -> None:
    recipe, paths = _files(tmp_path, [SLICE, PLACE, STILL, MIX, POUR])
    result = kb.consolidate(recipe, *paths)
    assert result.passes
    assert [s.motion for s in result.steps] == ["slice", "pick-and-place", "mix", "pour"]
    assert "drops step 3 of candidate 1 (pour): it changes nothing: it makes what it takes in" in [
        r.text() for r in result.repairs]
