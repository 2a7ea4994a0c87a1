"""`foonkb validate`: the independent replay, on small hand-written trees."""

from __future__ import annotations

import itertools
import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from foonkb.foon.model import FoonObject, UnitOccurrence
from foonkb.plan.replay import Kitchen, replay

KITCHEN = [
    {"label": "knife"},
    {"label": "potato", "states": ["whole"], "container": "cutting board"},
    {"label": "bowl", "ingredients": ["onion"]},
    {"label": "onion", "states": ["chopped"], "container": "bowl"},
]
CUT = """//
O\tpotato
S\twhole
S\tin\t[cutting board]
O\tknife
M\tslice
O\tpotato
S\tsliced
S\tin\t[cutting board]
O\tknife
//
"""
FRY = """O\tpotato
S\tsliced
S\tin\t[cutting board]
M\tfry
O\tpotato
S\tfried
//
"""


@pytest.fixture
def kitchen_file(tmp_path):
    path = tmp_path / "kitchen.json"
    path.write_text(json.dumps(KITCHEN))
    (tmp_path / "utensils.txt").write_text("bowl\n")
    return path


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_a_tree_in_order_replays_and_reaches_the_goal(run, tmp_path, kitchen_file):
    tree = write(tmp_path, "t.txt", CUT + FRY)
    result = run("validate", tree, "--kitchen", kitchen_file, "--goal", '{"label": "potato", "states": ["fried"]}')
    assert result.exit_code == 0, result.output
    assert "all 2 steps run" in result.output and "goal reached" in result.output


def test_the_first_step_that_cannot_run_is_named_with_its_line(run, tmp_path, kitchen_file):
    tree = write(tmp_path, "t.txt", "//\n" + FRY + CUT.removeprefix("//\n"))
    result = run("validate", tree, "--kitchen", kitchen_file)
    assert result.exit_code == 1
    assert f"{tree}:2: step 1 of 2 (fry) cannot run" in result.output
    assert "potato (sliced) in [cutting board]" in result.output
    assert "another order of the same steps would run them all" in result.output


def test_steps_that_feed_each_other_cannot_run_in_any_order(tmp_path):
    a = FoonObject("dough", ("raw",))
    b = FoonObject("dough", ("kneaded",))
    steps = [UnitOccurrence((a,), "knead", (b,), "t", 1), UnitOccurrence((b,), "unknead", (a,), "t", 5)]
    result = replay(steps, Kitchen([], []), b)
    assert result.failure is not None and result.failure.step == 1
    assert not result.any_order and result.goal_reached is False and not result.ok


def test_a_bare_tool_is_never_made(tmp_path):
    board = FoonObject("board", ("clean",))
    knife = FoonObject("knife")
    steps = [UnitOccurrence((board,), "wipe", (knife,), "t", 1), UnitOccurrence((knife,), "cut", (board,), "t", 4)]
    result = replay(steps, Kitchen([board], []), None)
    assert result.failure is not None and result.failure.step == 2 and result.failure.lacking == (knife,)


def test_the_utensil_rule_lets_the_ingredient_stand_for_its_bowl(tmp_path):
    onion_in_bowl = FoonObject("onion", ("chopped",), (), "bowl")
    bowl = FoonObject("bowl", (), ("onion",))
    pan = FoonObject("pan", (), ("onion",))
    step = UnitOccurrence((bowl, onion_in_bowl), "pour", (FoonObject("onion", ("chopped",), (), "pan"),), "t", 1)
    assert replay([step], Kitchen([onion_in_bowl], ["bowl"]), None).ok
    assert not replay([step], Kitchen([onion_in_bowl], []), None).ok  # bowl is no utensil: required
    other = UnitOccurrence((pan, onion_in_bowl), "pour", (), "t", 1)
    assert not replay([other], Kitchen([onion_in_bowl], ["bowl", "pan"]), None).ok  # the onion is not in the pan


def test_a_goal_not_made_is_reported(run, tmp_path, kitchen_file):
    tree = write(tmp_path, "t.txt", CUT)
    result = run("validate", tree, "--kitchen", kitchen_file, "--goal", '{"label": "potato", "states": ["fried"]}')
    assert result.exit_code == 1
    assert "goal NOT reached: potato (fried)" in result.output


def test_bad_tree_files_are_one_line_errors(run, tmp_path, kitchen_file):
    tree = write(tmp_path, "t.json", '{"steps": [{"input_nodes": []}]}')
    result = run("validate", tree, "--kitchen", kitchen_file)
    assert result.exit_code == 1
    assert result.output.strip() == f"foonkb: {tree}:1: functional unit lacks motion_node, output_nodes"
    assert run("validate", tree).exit_code == 2  # neither --db nor --kitchen
    label_goal = run("validate", write(tmp_path, "c.txt", CUT), "--kitchen", kitchen_file, "--goal", "potato")
    assert label_goal.exit_code == 1 and "give the goal as a JSON object" in label_goal.output


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_validate_as_json_says_where_and_what_is_lacking(run, sample_derived_db, tmp_path):
    """validate -f json: the same replay as the text, for pipes (a paper tree that does not replay)."""
    tree = tmp_path / "lemonade.txt"
    assert run("plan", "lemonade", "-s", "paper-h2", "--db", sample_derived_db, "-o", tree).exit_code == 0  # paper trees may not replay
    text = run("validate", tree, "--db", sample_derived_db, "--goal", "lemonade")
    result = run("validate", tree, "--db", sample_derived_db, "--goal", "lemonade", "-f", "json")
    assert result.exit_code == text.exit_code == 1
    document = json.loads(result.stdout)
    assert (document["steps"], document["replays"], document["any_order"], document["goal_reached"]) == (2, False, False, False)
    failure = document["failure"]
    assert (failure["step"], failure["motion"]) == (1, "squeeze") and [o["label"] for o in failure["lacking"]] == ["juicer"]
    assert f"{tree}:{failure['line']}: step 1 of 2 (squeeze) cannot run" in text.stdout
    ok = tmp_path / "tea.txt"
    assert run("plan", "tea", "--db", sample_derived_db, "-o", ok).exit_code == 0
    fine = json.loads(run("validate", ok, "--db", sample_derived_db, "--goal", "tea", "-f", "json").stdout)
    assert fine["replays"] is True and fine["failure"] is None and fine["goal"]["label"] == "tea"


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_validate_reads_standard_input(run, sample_derived_db):
    """plan ... | validate - : the tree from a pipe, JSON or FOON text; an error is placed at -:LINE."""
    from click.testing import CliRunner

    from foonkb.cli import main

    runner = CliRunner()
    for output_format in ("json", "foon"):
        tree = run("plan", "tea", "-f", output_format, "--db", sample_derived_db).stdout
        piped = runner.invoke(main, ["validate", "-", "--db", str(sample_derived_db), "--goal", "tea"], input=tree)
        assert piped.exit_code == 0, piped.output
        assert piped.stdout.splitlines()[0] == "-: all 3 steps run in order from the kitchen"
    broken = runner.invoke(main, ["validate", "-", "--db", str(sample_derived_db)], input='{"steps": [{"input_nodes": []}]}')
    assert broken.exit_code == 1 and broken.output.strip() == "foonkb: -:1: functional unit lacks motion_node, output_nodes"


_LABELS = [FoonObject(label, ("s",)) for label in ("a", "b", "c", "d", "e")]
_STEP = st.tuples(st.lists(st.sampled_from(_LABELS), max_size=3), st.lists(st.sampled_from(_LABELS), max_size=2))


@settings(max_examples=300, deadline=None)
@given(st.lists(_STEP, max_size=5), st.sets(st.sampled_from(_LABELS), max_size=3), st.sampled_from(_LABELS))
def test_any_order_and_the_goal_agree_with_trying_every_order(steps, kitchen, goal):
    """A tree that fails in its written order: ``any_order`` is whether some permutation of its steps
    replays, and the goal is reached exactly when it is available after that permutation."""
    occurrences = [UnitOccurrence(tuple(ins), "m", tuple(outs), "t", n) for n, (ins, outs) in enumerate(steps, start=1)]
    result = replay(occurrences, Kitchen(kitchen, []), goal)
    orders = [replay(list(order), Kitchen(kitchen, []), goal) for order in itertools.permutations(occurrences)]
    running = [order for order in orders if order.failure is None]
    assert result.any_order == bool(running)
    assert result.goal_reached == (bool(running) and running[0].goal_reached)
