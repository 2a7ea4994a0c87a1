"""`foonkb consolidate` on the candidates' labels and steps (issue 43): a glued label split into
known words and read as the name its last words spell, each merge with its reason; a step
repeating an earlier one collapsed; a drink served into the glass a candidate pours it into and
the instructions name, saying so when the kitchen holds no glass."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from tiny_kb import foon_object as _object

import foonkb
from foonkb.llm.merging import SHORT_WORDS, _split_words

FOON_TEXT = """//
O\ttomato
S\twhole
O\tknife
M\tslice
O\ttomato
S\tsliced
O\tknife
//
O\ttomato
S\tsliced
O\tblender
M\tblend
O\tsauce
S\tcontains\t{tomato}
S\tin\t[blender]
//
O\tsauce
S\tcontains\t{tomato}
S\tin\t[blender]
O\tglass
M\tpour
O\tsauce
S\tcontains\t{tomato}
S\tin\t[glass]
//
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "knife"}, {"label": "blender"}]




SLICE = {"input_nodes": [_object("tomatoes", ["whole"]), _object("knife")], "motion_node": "slice",
         "output_nodes": [_object("tomatoes", ["sliced"]), _object("knife")]}
BLEND = {"input_nodes": [_object("tomato", ["sliced"]), _object("blender")], "motion_node": "blend",
         "output_nodes": [_object("tomatosauce", [], ["tomato"], "blender")]}
# candidate 2 pours into a glass a sauce nothing makes: its own tree is empty, its dish is in a glass
POUR = {"input_nodes": [_object("sauce", ["spicy"], ["tomato"], "blender")], "motion_node": "pour",
        "output_nodes": [_object("sauce", [], ["tomato"], "glass")]}
RECIPE = {"id": "r", "type": "drinks", "ingredients": [{"object": "tomato", "state": None}]}
INSTRUCTIONS = "1. Slice the tomatoes.\n2. Blend them in the blender into a sauce.\n3. Pour the sauce into a glass.\n"


def _kb(folder: Path, kitchen: list[dict]) -> foonkb.KnowledgeBase:  # type: ignore[type-arg]
    (folder / "foon.txt").write_text(FOON_TEXT, encoding="utf-8")
    (folder / "kitchen.json").write_text(json.dumps(kitchen), encoding="utf-8")
    (folder / "utensils.txt").write_text("knife\nblender\nglass\n", encoding="utf-8")
    knowledge = foonkb.connect(folder / "kb.duckdb")
    knowledge.load(folder)
    return knowledge


@pytest.fixture(scope="module")
def kb(tmp_path_factory):  # type: ignore[no-untyped-def]
    knowledge = _kb(tmp_path_factory.mktemp("labels"), KITCHEN)
    yield knowledge
    knowledge.close()


def _layout(tmp_path: Path, *candidates: list) -> tuple[Path, list[Path]]:  # type: ignore[type-arg]
    """The llm-trees layout: trees/K/r.json, instructions/r.txt."""
    paths = []
    for k, candidate in enumerate(candidates, start=1):
        (tmp_path / "trees" / str(k)).mkdir(parents=True)
        paths.append(tmp_path / "trees" / str(k) / "r.json")
        paths[-1].write_text(json.dumps(candidate), encoding="utf-8")
    (tmp_path / "instructions").mkdir()
    (tmp_path / "instructions" / "r.txt").write_text(INSTRUCTIONS, encoding="utf-8")
    recipe = tmp_path / "r.json"
    recipe.write_text(json.dumps(RECIPE), encoding="utf-8")
    return recipe, paths


def test_a_glued_label_is_split_into_known_words() -> None:
    known = {"butter", "mix", "sauce", "mixing", "bowl", "cherry", "tomato", "tomatoes", *SHORT_WORDS}
    assert _split_words("butterthemixtosauce", known) == ["butter", "the", "mix", "to", "sauce"]
    assert _split_words("mixingbowl", known) == ["mixing", "bowl"]
    assert _split_words("cherrytomatoes", known) == ["cherry", "tomatoes"]
    assert _split_words("spinnach", known) == []  # no split: left as written


def test_a_glued_label_reads_as_the_name_its_last_words_spell(kb, tmp_path) -> None:
    recipe, (first,) = _layout(tmp_path, [SLICE, BLEND])
    result = kb.consolidate(recipe, first)
    assert result.passes
    merges = {m.label: m for m in result.merges}
    assert merges["tomatosauce"].describe() == "tomatosauce -> sauce: the words 'tomato sauce' glued together, whose last word(s) name sauce"
    assert merges["tomatoes"].reason == "spelling"
    assert {"label": "tomatosauce", "name": "sauce", "state": None, "reason": "split", "words": "tomato sauce"} in result.to_json()["merges"]
    assert kb.sql("select name, reason from consolidate_merges where label = 'tomatosauce'").fetchall() == [("sauce", "split")]
    assert "# merge tomatosauce -> sauce: the words 'tomato sauce' glued together, whose last word(s) name sauce" in result.text()


def test_a_step_repeating_an_earlier_one_is_collapsed(kb, tmp_path) -> None:
    recipe, (first,) = _layout(tmp_path, [SLICE, BLEND, BLEND])
    result = kb.consolidate(recipe, first)
    assert result.passes
    assert [s.motion for s in result.steps] == ["slice", "blend"]
    assert "drops step 3 of candidate 1 (blend): it repeats step 2: the same motion making the same objects" in [
        r.text() for r in result.repairs]


def test_the_drink_is_served_into_the_glass_and_a_missing_glass_is_said(kb, tmp_path) -> None:
    recipe, paths = _layout(tmp_path, [SLICE, BLEND], [POUR])
    result = kb.consolidate(recipe, *paths)
    assert result.passes and result.backbone == 1
    assert result.goal.describe() == "sauce containing {tomato} in [glass]"
    last = result.steps[-1]
    assert (last.motion, last.source, last.instruction) == ("pour", "candidate 2", 3)
    assert [o.describe() for o in last.inputs] == ["sauce containing {tomato} in [blender]"]  # no glass to take in
    assert result.repairs[-1].text() == (
        "step 3: serves sauce containing {tomato} in [blender] into glass: sauce containing {tomato} in [glass]: the dish "
        "of candidate(s) 2 is in glass, and instruction 3 says so; the knowledge base's kitchen holds no glass, so the step "
        "takes none in")


def test_a_glass_the_kitchen_holds_is_taken_in(tmp_path) -> None:
    knowledge = _kb(tmp_path, [*KITCHEN, {"label": "glass"}])
    try:
        recipe, paths = _layout(tmp_path / "case", [SLICE, BLEND], [POUR])
        result = knowledge.consolidate(recipe, *paths)
    finally:
        knowledge.close()
    assert result.passes
    assert [o.describe() for o in result.steps[-1].inputs] == ["sauce containing {tomato} in [blender]", "glass"]
    assert result.repairs[-1].why == "the dish of candidate(s) 2 is in glass, and instruction 3 says so"


def test_without_instructions_the_dish_stays_where_the_backbone_has_it(kb, tmp_path) -> None:
    folder = tmp_path / "plain"
    folder.mkdir()
    recipe = folder / "r.json"
    recipe.write_text(json.dumps(RECIPE), encoding="utf-8")
    paths = [folder / "1.json", folder / "2.json"]
    for path, candidate in zip(paths, ([SLICE, BLEND], [POUR])):
        path.write_text(json.dumps(candidate), encoding="utf-8")
    result = kb.consolidate(recipe, *paths)
    assert result.passes and result.goal.describe() == "sauce containing {tomato} in [blender]"
