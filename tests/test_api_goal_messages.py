"""What the Python API says of a goal or a program it cannot find (issue 45). Each test failed
before its fix: kb.datalog("/nonexistent.dl") parsed the path as Datalog, and
kb.plan({"label": "water"}) said no object is water while four objects are labelled water."""

from __future__ import annotations

import pytest

import foonkb
from foonkb.runtime.errors import FoonkbError

WATERS = (
    "object 4: water (cold) in [pitcher]; object 42: water (cold) in [faucet]; object 44: water (cold) in [kettle]; "
    "object 45: water (boiled) in [kettle]"
)


@pytest.fixture
def kb(sample_derived_db):
    with foonkb.connect(sample_derived_db, read_only=True) as opened:
        yield opened


@pytest.mark.parametrize("program", ["/nonexistent.dl", "rules/none.dl", "my/programs/needs_knife"])
def test_a_program_path_that_does_not_exist_is_said_to_be_missing(kb, program):
    with pytest.raises(FoonkbError) as raised:
        kb.datalog(program)
    assert str(raised.value) == f"{program}: no such file"


def test_a_programs_text_is_still_a_program(kb):
    relations = kb.datalog(".decl a(x:number)\n.output a\na(1).")
    assert relations["a"].fetchall() == [(1,)]
    assert kb.datalog("a(1). .decl a(x:number) .output a")["a"].fetchall() == [(1,)]  # one line, no path


def test_a_bare_json_goal_lists_the_objects_of_its_label(kb):
    with pytest.raises(FoonkbError) as raised:
        kb.plan({"label": "water"})
    assert str(raised.value) == (
        "goal: no object in the knowledge base is bare 'water' (no states, ingredients or container); "
        f"4 object(s) are labelled 'water' ({WATERS}): give the goal by its object id, or as a JSON object "
        "with their states, ingredients and container"
    )


def test_a_json_goal_with_states_none_has_lists_them_too_and_the_cli_says_the_same(kb, run, sample_derived_db):
    with pytest.raises(FoonkbError) as raised:
        kb.plan({"label": "water", "states": ["frozen"]})
    assert str(raised.value).startswith(f"goal: no object in the knowledge base is water (frozen); 4 object(s) are labelled 'water' ({WATERS})")
    result = run("plan", '{"label": "water"}', "--db", sample_derived_db)
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith("foonkb: goal: no object in the knowledge base is bare 'water' (no states")


def test_a_json_goal_whose_label_no_object_has_says_so(kb):
    with pytest.raises(FoonkbError) as raised:
        kb.plan({"label": "zzz"})
    assert str(raised.value) == "goal: no object in the knowledge base is bare 'zzz' (no states, ingredients or container), nor has its label"


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_first_five_objects_of_the_label_are_listed_and_the_rest_counted(run, tmp_path):
    import json

    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    folder = tmp_path / "kb"
    folder.mkdir()
    (folder / "FOON.txt").write_text("".join(f"//\nO\twater\nS\tcold\nM\tfreeze\nO\tice\nS\tkind{n}\n" for n in range(6)) + "//\n")
    (folder / "kitchen.json").write_text(json.dumps([water]))
    db = tmp_path / "kb.duckdb"
    assert run("load", folder, "--db", db).exit_code == 0 and run("derive", "--db", db).exit_code == 0
    with foonkb.connect(db, read_only=True) as kb, pytest.raises(FoonkbError) as raised:
        kb.plan({"label": "ice"})
    message = str(raised.value)
    assert message.startswith("goal: no object in the knowledge base is bare 'ice' (no states, ingredients or container); 6 object(s) are labelled 'ice' (object ")
    assert message.count("ice (kind") == 5 and " and 1 more): give the goal by its object id" in message
