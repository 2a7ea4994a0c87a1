"""The API's methods given arguments of the wrong kind raise FoonkbError in one line, never a raw
TypeError or DuckDB exception (issue 45, item 13)."""

from __future__ import annotations

import shutil

import pytest

import foonkb


@pytest.fixture
def kb(sample_derived_db, tmp_path):
    shutil.copy(sample_derived_db, tmp_path / "kb.duckdb")
    with foonkb.connect(tmp_path / "kb.duckdb") as knowledge_base:
        yield knowledge_base


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda kb: kb.validate(None), "validate: give a file or folder path (a str or Path), not None"),
        (lambda kb: kb.validate(5), "validate: give a file or folder path (a str or Path), not 5"),
        (lambda kb: kb.load(None), "load: give a file or folder path (a str or Path), not None"),
        (lambda kb: kb.load(5), "load: give a file or folder path (a str or Path), not 5"),
        (lambda kb: kb.load("data", kitchen=5), "load: kitchen: give a file or folder path (a str or Path), not 5"),
        (lambda kb: kb.load(["data"]), "load: give each file or folder as an argument of its own (kb.load(*paths)), not a list of them"),
        (lambda kb: kb.derive(rules=5), "derive: rules: give a .dl file or folder, or a list of them, not 5"),
        (lambda kb: kb.derive(rules=[None]), "derive: rules: give a file or folder path (a str or Path), not None"),
        (lambda kb: kb.datalog(None), "datalog: give a .dl file or the program's text, not None"),
    ],
    ids=["validate-None", "validate-5", "load-None", "load-5", "load-kitchen-5", "load-list", "derive-rules-5", "derive-rules-None", "datalog-None"],
)
def test_a_path_of_the_wrong_kind_is_one_line(kb, call, message):
    with pytest.raises(foonkb.FoonkbError) as raised:
        call(kb)
    assert str(raised.value) == message


def test_validate_refuses_a_goal_that_is_not_text(kb, tmp_path):
    tree = tmp_path / "tea.txt"
    tree.write_text(kb.plan("tea").foon_text())
    with pytest.raises(foonkb.FoonkbError) as raised:
        kb.validate(tree, goal=5)
    assert str(raised.value) == "validate: goal: give the goal's label or a JSON object as text, not 5"
    assert kb.validate(tree, goal="tea").ok  # text still works


@pytest.mark.parametrize("name", [None, 5, "", "  "])
def test_to_relation_refuses_a_name_that_is_not_text(kb, name):
    with pytest.raises(foonkb.FoonkbError) as raised:
        kb.plan("tea").to_relation(name)
    assert str(raised.value) == f"to_relation: give the view's name as text, not {name!r}"


def test_an_answer_of_a_closed_knowledge_base_says_so(kb):
    answer = kb.plan("tea")
    kb.close()
    for method, call in (("to_relation", lambda: answer.to_relation("x")), ("to_arrow", answer.to_arrow)):
        with pytest.raises(foonkb.FoonkbError) as raised:
            call()
        assert str(raised.value) == f"{method}: the connection this answer was planned on is closed (connect again and plan)"
