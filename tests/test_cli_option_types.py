"""The CLI's numbers, ranges and goals (issue 42, item 2): click parameter types, not hand parsing
in each command; ``--time-limit`` declared once; one goal parser for the CLI and the API."""

from __future__ import annotations

from pathlib import Path

import pytest
from test_api_folders import plans_db  # noqa: F401  (the fixture: data/ loaded and derived)

import foonkb
from foonkb.cli import main
from foonkb.cli.common import Level, Seconds, Similarity

REPO = Path(__file__).resolve().parent.parent
TIMED = ("plan", "adapt", "derive", "datalog")


def option(command: str, name: str):  # type: ignore[no-untyped-def]
    (found,) = [p for p in main.commands[command].params if name in getattr(p, "opts", ())]
    return found


def test_time_limit_is_declared_once_and_typed_in_every_command_that_takes_it():
    sources = "".join(path.read_text(encoding="utf-8") for path in (REPO / "foonkb" / "cli").glob("*.py"))
    assert sources.count('"--time-limit"') == 1
    assert sorted(c for c in main.commands if any("--time-limit" in getattr(p, "opts", ()) for p in main.commands[c].params)) == sorted(TIMED)
    for command in TIMED:
        assert isinstance(option(command, "--time-limit").type, Seconds)
    assert isinstance(option("adapt", "--threshold").type, Similarity)
    assert isinstance(option("plan", "--level").type, Level) and isinstance(option("adapt", "--level").type, Level)


@pytest.mark.parametrize("command", TIMED)
@pytest.mark.parametrize(("value", "message"), [
    ("abc", "--time-limit: 'abc' is not a number of seconds"),
    ("0", "--time-limit: give a positive number of seconds, not 0"),
    ("inf", "--time-limit: give a positive number of seconds, not inf"),
])
def test_a_bad_time_limit_is_refused_as_the_options_are_read(run, tmp_path, command, value, message):
    # Read with the options, before the command opens anything: the knowledge base is not there.
    given = {"plan": ["tea"], "adapt": ["recipe.json"], "derive": [], "datalog": ["p.dl"]}[command]
    done = run(command, *given, "--db", tmp_path / "absent.duckdb", "--time-limit", value)
    assert (done.exit_code, done.stdout, done.stderr) == (1, "", f"foonkb: {message}\n")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(("value", "message"), [
    ("abc", "--threshold: 'abc' is not a number"),
    ("0", "--threshold: give a similarity above 0 and at most 1, not 0"),
    ("1.5", "--threshold: give a similarity above 0 and at most 1, not 1.5"),
])
def test_a_bad_threshold_is_one_line(run, tmp_path, value, message):
    done = run("adapt", "recipe.json", "--db", tmp_path / "absent.duckdb", "--threshold", value)
    assert (done.exit_code, done.stderr) == (1, f"foonkb: {message}\n")


def test_the_types_give_the_commands_numbers():
    assert Seconds().convert("2.5", None, None) == 2.5 and Seconds().convert(60.0, None, None) == 60.0
    assert Similarity().convert("0.85", None, None) == 0.85
    assert [Level().convert(v, None, None) for v in ("1", "2", "3", 2)] == [1, 2, 3, 2]


def test_a_level_out_of_range_is_clicks_usage_error(run, tmp_path):
    done = run("plan", "tea", "--db", tmp_path / "absent.duckdb", "--level", "4")
    assert done.exit_code == 2 and "Invalid value for '--level': '4' is not one of '1', '2', '3'." in done.stderr


@pytest.mark.slow  # loads and derives data/ (over 0.7 s with the first test)
def test_the_cli_and_the_api_read_a_goal_alike(run, plans_db):  # noqa: F811 (the fixture imported)
    kb_path = plans_db
    with foonkb.connect(kb_path, read_only=True) as kb:
        tea = kb.plan("tea")
        number = tea.tree.goal.object_id
        # An object id as digits is an object id in both faces (the API read "841" as a label before).
        assert kb.plan(str(number)).tree.goal == kb.plan(number).tree.goal == tea.tree.goal
        with pytest.raises(foonkb.FoonkbError, match="^goal: no object has the id 999999$"):
            kb.plan("999999")
    by_label = run("plan", "tea", "--db", kb_path)
    by_id = run("plan", str(number), "--db", kb_path)
    assert by_label.exit_code == by_id.exit_code == 0 and by_label.stdout == by_id.stdout == tea.foon_text()


@pytest.mark.slow  # shares the derived data/ fixture
@pytest.mark.parametrize("command", ["plan", "view", "pddl", "export"])
def test_an_object_id_past_pythons_digit_limit_is_one_line(run, plans_db, tmp_path, command):  # noqa: F811
    # It was a ValueError's traceback (int() refuses over 4300 digits) in every command taking GOAL.
    digits = "9" * 5000
    given = ["--goal", digits] if command == "export" else [digits]
    done = run(command, *given, "--db", plans_db, "-o", tmp_path / "out")
    assert (done.exit_code, done.stderr) == (1, "foonkb: goal: no object has an id of over 4300 digits (5000 given)\n")
    assert list(tmp_path.iterdir()) == []
    with foonkb.connect(plans_db, read_only=True) as kb, pytest.raises(foonkb.FoonkbError, match="^goal: no object has an id of over 4300 digits"):
        kb.plan(digits)
