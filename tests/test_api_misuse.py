"""The API under misuse: connect refuses what is no database, a goal in every form, errors after
close or on a dropped table are FoonkbErrors, threads take turns.

From the hostile round of issue 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import pytest

# ---- 10. the API ------------------------------------------------------------------------------------

@pytest.mark.parametrize("database", [None, 5, "", 2.5])
def test_connect_refuses_what_is_no_database_and_creates_nothing(tmp_path, monkeypatch, database):
    import foonkb

    monkeypatch.chdir(tmp_path)
    with pytest.raises(foonkb.FoonkbError, match="connect: give a file path, ':memory:' or a DuckDB connection"):
        foonkb.connect(database)
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def kb(sample_derived_db, tmp_path):
    import shutil

    import foonkb

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    with foonkb.connect(str(db)) as knowledge_base:
        yield knowledge_base


def test_a_goal_is_a_label_a_json_object_as_text_or_dict_or_an_object_id(kb):
    import foonkb

    by_label = kb.plan("tea")
    goal = by_label.tree.goal
    as_dict = {"label": goal.obj.label, "states": list(goal.obj.states), "ingredients": list(goal.obj.ingredients),
               "container": goal.obj.container}
    for other in (as_dict, goal.object_id, goal):
        assert kb.plan(other).tree.goal == goal
    with pytest.raises(foonkb.FoonkbError, match="goal: no object has the id 1000000"):
        kb.plan(1_000_000)
    with pytest.raises(foonkb.FoonkbError, match="a goal is a label, a JSON object"):
        kb.plan(2.5)
    # One goal given to plan_many is one goal, not the letters of its label.
    (answer,) = kb.plan_many("tea")
    assert answer.tree.goal == goal


def test_api_errors_are_foonkb_errors_after_close_a_dropped_table_or_on_an_empty_file(kb, tmp_path):
    import foonkb

    with foonkb.connect(str(tmp_path / "empty.duckdb")) as empty:
        with pytest.raises(foonkb.FoonkbError, match="no FOON is loaded here"):
            empty.derive()
    kb.sql("drop table units")
    with pytest.raises(foonkb.FoonkbError, match="units does not exist"):
        kb.plan("tea")
    kb.close()
    for call in (lambda: kb.plan("tea"), lambda: kb.sql("select 1"), kb.goals, kb.derive):
        with pytest.raises(foonkb.FoonkbError, match="this knowledge base is closed"):
            call()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_threads_planning_on_one_knowledge_base_take_turns(kb):
    import threading

    expected = kb.plan("salad", strategy="fewest-units").summary()
    errors, summaries = [], []

    def plan() -> None:
        try:
            summaries.append(kb.plan("salad", strategy="fewest-units").summary())
            kb.plan("tea")
        except Exception as error:  # what the test is about: any error at all
            errors.append(error)

    threads = [threading.Thread(target=plan) for _ in range(8)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert errors == [] and summaries == [expected] * 8


def test_a_table_dropped_by_hand_is_one_line_on_the_command_line(run, sample_derived_db, tmp_path):
    import shutil

    import duckdb

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    con = duckdb.connect(str(db))
    con.execute("drop table unit_outputs")
    con.close()
    result = run("plan", "tea", "--db", db)
    assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
    assert result.output.startswith("foonkb: ") and "unit_outputs" in result.output
