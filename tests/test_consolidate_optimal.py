"""`foonkb consolidate`'s proven choice (issue 43): rules/consolidate_optimal.lp, by clingo.

Hand-made candidates over the tiny knowledge base of tests/test_consolidate.py: two producers of
the same objects, where the greedy tree (the backbone with the fewest repairs) takes the one a
single candidate has, and the solver, maximising candidate agreement, the one two candidates have.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from test_consolidate import FOON_TEXT, KITCHEN, MIX, POUR, RECIPE, SLICE, _object
from tiny_kb import loaded_kb

PLACE = {"input_nodes": [_object("bowl", ["empty"]), _object("tomatoes", ["sliced"])], "motion_node": "pick-and-place",
         "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomatoes", ["sliced"], [], "bowl")]}
# the same objects made otherwise: the knife comes along (another unit of the network)
PLACE_WITH_KNIFE = {"input_nodes": [_object("bowl"), _object("tomato", ["sliced"]), _object("knife")],
                    "motion_node": "pick-and-place",
                    "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", ["sliced"], [], "bowl")]}
# a mix that forgets to take the salt in: the salt is added as an input (a repair)
MIX_WITHOUT_SALT = {"input_nodes": [_object("tomato", ["sliced"], [], "bowl")], "motion_node": "mix",
                    "output_nodes": [_object("salad", [], ["tomato", "salt"], "bowl")]}
# candidate 1 holds together alone; candidates 2 and 3 agree on the other pick-and-place, and each
# needs a repair, so the greedy choice is candidate 1's tree
CANDIDATES = [[SLICE, PLACE, MIX, POUR], [SLICE, PLACE_WITH_KNIFE, MIX_WITHOUT_SALT, POUR],
              [SLICE, PLACE_WITH_KNIFE, MIX_WITHOUT_SALT, POUR]]


@pytest.fixture(scope="module")
def kb(tmp_path_factory):  # type: ignore[no-untyped-def]
    with loaded_kb(tmp_path_factory.mktemp("tiny-optimal"), FOON_TEXT, KITCHEN, utensils=('knife', 'bowl', 'plate'), name="tiny.duckdb") as knowledge:
        yield knowledge


def _files(tmp_path: Path) -> tuple[Path, list[Path]]:
    recipe = tmp_path / "recipe.json"
    recipe.write_text(json.dumps(RECIPE), encoding="utf-8")
    paths = []
    for n, candidate in enumerate(CANDIDATES, start=1):
        paths.append(tmp_path / f"c{n}.json")
        paths[-1].write_text(json.dumps(candidate), encoding="utf-8")
    return recipe, paths


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_proven_choice_of_a_producer_differs_from_the_first_found(kb, tmp_path) -> None:
    recipe, paths = _files(tmp_path)
    result = kb.consolidate(recipe, *paths)
    assert result.passes and result.backbone == 1  # the greedy tree: candidate 1's, no repair
    assert (result.optimal, result.proof) == (True, "proven optimal")
    placing = [s for s in result.steps if s.motion == "pick-and-place"]
    assert [(s.source, [o.describe() for o in s.inputs]) for s in placing] == [
        ("candidates 2, 3", ["bowl", "tomato (sliced)", "knife"])]
    assert [s.source for s in result.steps] == ["candidates 1, 2, 3", "candidates 2, 3", "candidates 2, 3", "candidates 1, 2, 3"]
    said = [r.text() for r in result.repairs]
    assert "leaves out step 2 of the greedy tree (pick-and-place, candidate 1): what it made is made by pick-and-place " \
           "(candidates 2, 3), better under the objective" in said
    assert any(t.startswith("step 2: chooses pick-and-place (candidates 2, 3) to make bowl containing {tomato}, "
                            "tomato (sliced) in [bowl]: a step of the tree built on candidate 2") for t in said)
    data = result.to_json()
    assert data["optimal"] is True and data["proof"] == "proven optimal"
    assert data["objective"].startswith("every needed object made and every listed ingredient in the dish")
    assert "# optimal: yes: proven optimal" in result.text()
    assert result.replays and result.check.ok  # the solver's tree, checked and replayed again


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_no_time_for_the_solver_is_said_and_the_greedy_tree_kept(kb, tmp_path) -> None:
    from foonkb.llm.consolidate import Consolidator

    recipe, paths = _files(tmp_path)
    (result,) = Consolidator(kb.con, time_limit=0.0).consolidate_many([(recipe, paths)])
    assert result.passes and result.optimal is False and "not proven" in result.proof
    assert result.to_json()["optimal"] is False
    assert "# optimal: no: " in result.text()


# the slices put in the bowl a second time, by another motion: the same objects as PLACE makes
POUR_IN = {**PLACE, "motion_node": "pour"}


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_solver_swaps_producers_but_drops_no_step_of_the_greedy_tree(kb, tmp_path) -> None:
    # candidate 1's pour makes nothing its pick-and-place has not made; a lower cost would drop it,
    # but a greedy step is left out only for a step the greedy tree lacks
    recipe, paths = _files(tmp_path)
    paths[0].write_text(json.dumps([SLICE, PLACE, POUR_IN, MIX, POUR]), encoding="utf-8")
    paths = paths[:1]
    result = kb.consolidate(recipe, *paths)
    assert result.passes and (result.optimal, result.proof) == (True, "proven optimal")
    assert [s.motion for s in result.steps] == ["slice", "pick-and-place", "pour", "mix", "pour"]
    assert not [r for r in result.repairs if r.what.startswith(("leaves out", "chooses "))]


@pytest.mark.slow  # a process of its own
def test_without_clingo_the_greedy_tree_is_kept_and_said_so(tmp_path) -> None:
    import subprocess
    import sys

    recipe, paths = _files(tmp_path)
    script = f"""
import json, sys
sys.modules["clingo"] = None  # as if clingo were not installed: importing it fails
sys.path.insert(0, {str(Path(__file__).parent)!r})
from pathlib import Path
import foonkb
from test_consolidate import FOON_TEXT, KITCHEN
from tiny_kb import loaded_kb
folder = Path({str(tmp_path)!r}) / "kb"
folder.mkdir()
(folder / "foon.txt").write_text(FOON_TEXT)
(folder / "kitchen.json").write_text(json.dumps(KITCHEN))
(folder / "utensils.txt").write_text("knife\\nbowl\\nplate\\n")
kb = foonkb.connect(folder / "kb.duckdb")
kb.load(folder)
result = kb.consolidate({str(recipe)!r}, *{[str(p) for p in paths]!r})
print(json.dumps([result.passes, result.backbone, result.optimal, result.proof]))
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    passes, backbone, optimal, proof = json.loads(done.stdout.splitlines()[-1])
    assert (passes, backbone, optimal) == (True, 1, False)
    assert proof == ("the optimal strategies need the clingo solver: pip install clingo (it is a dependency of foonkb): "
                     "the greedy tree is kept, not proven best")
