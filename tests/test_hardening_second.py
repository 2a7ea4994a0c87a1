"""The second hostile round (issue 22): each test failed on the code before its fix.

Items not here are still open; the closing note of the session says which.
"""

from __future__ import annotations

import pytest
from conftest import ENGINES

FOREVER = "n(0).\nn(x + 1) :- n(x).\n.decl n(x:number)\n.output n\n"


# ---- 5. time limits -------------------------------------------------------------------------------


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("value", ["1e99", "9223372037", "1e400"])
def test_a_time_limit_too_long_for_a_timer_is_refused_in_one_line(run, tmp_path, sample_derived_db, engine, value):
    """A timer cannot wait past threading.TIMEOUT_MAX: its thread died and the limit was gone."""
    (tmp_path / "forever.dl").write_text(FOREVER)
    commands = [
        ["datalog", tmp_path / "forever.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", engine],
        ["derive", "--db", sample_derived_db, "--engine", engine],
        ["plan", "tea", "--db", sample_derived_db, "-s", "fewest-units"],
    ]
    for command in commands:
        result = run(*command, "--time-limit", value)
        assert result.exit_code == 1, (command, result.output)
        assert result.output.count("\n") == 1 and result.output.startswith("foonkb: --time-limit: "), result.output
    assert not (tmp_path / "out").exists()


def test_the_api_refuses_a_time_limit_too_long_for_a_timer(sample_derived_db):
    import foonkb
    from foonkb.datalog import DatalogError, Evaluator, parse_program
    from foonkb.datalog.check import check_program

    with foonkb.connect(str(sample_derived_db), read_only=True) as kb:
        with pytest.raises(foonkb.FoonkbError, match="give at most 9223372036 seconds"):
            kb.plan("tea", strategy="fewest-units", time_limit=1e99)
    with pytest.raises(DatalogError, match="give at most"):
        Evaluator(check_program(parse_program(FOREVER, "forever.dl")), time_limit=1e99)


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


# ---- 1. the sandbox -------------------------------------------------------------------------------


def test_read_only_sql_cannot_reach_files_through_the_databases_temp_folder(run, sample_db, tmp_path):
    import shutil

    db = tmp_path / "u.duckdb"
    shutil.copy(sample_db, db)
    secret = tmp_path / "secret"
    secret.mkdir()
    (secret / "passwd").write_text("root:x:0:0\n")
    (tmp_path / "u.duckdb.tmp").symlink_to(secret)  # DB.tmp, DuckDB's default temp folder, a link anywhere
    read = run("sql", f"select content from read_text('{tmp_path}/u.duckdb.tmp/passwd')", "--db", db)
    assert read.exit_code == 1 and "root:x" not in read.output and "Permission Error" in read.output
    write = run("sql", f"copy (select 1) to '{tmp_path}/u.duckdb.tmp/x.csv'", "--db", db)
    assert write.exit_code == 1 and sorted(p.name for p in secret.iterdir()) == ["passwd"]


def test_a_parameter_nested_too_deeply_is_one_line(run, sample_db):
    result = run("sql", "select $v", "--db", sample_db, "--param", "v=" + "[" * 50_000 + "]" * 50_000)
    assert result.exit_code == 1 and result.output == "foonkb: --param v: the value is nested too deeply\n"


# ---- 2. --write scripts are all or nothing ----------------------------------------------------------


@pytest.mark.parametrize("word", ["commit", "rollback", "abort", "begin transaction"])
def test_a_write_script_with_a_transaction_statement_is_refused_before_it_runs(run, sample_derived_db, tmp_path, word):
    import shutil

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    before = db.read_bytes()
    script = f"delete from unit_inputs where unit_id = 0; {word}; select * from nope"
    result = run("sql", script, "--db", db, "--write")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert "BEGIN, COMMIT, ROLLBACK and ABORT are refused with --write" in result.output
    assert db.read_bytes() == before
    assert run("plan", "tea", "--db", db).exit_code == 0  # still derived from the tables it has


# ---- 6. SIGTERM ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("engine", ENGINES)
def test_sigterm_stops_like_ctrl_c_and_leaves_no_staging_folder_or_spill(tmp_path, engine):
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    foonkb = Path(sys.executable).parent / "foonkb"
    (tmp_path / "forever.dl").write_text(FOREVER)
    process = subprocess.Popen(
        [str(foonkb), "datalog", "forever.dl", "-F", ".", "-D", "out", "--engine", engine],
        cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    time.sleep(2)
    process.send_signal(signal.SIGTERM)
    try:
        _, err = process.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        process.kill()
        process.communicate()
        raise AssertionError("foonkb did not stop within 30 s of SIGTERM") from None
    assert (process.returncode, err) == (143, "foonkb: stopped (SIGTERM); nothing was committed\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["forever.dl"]  # no .out.*.partial, no .tmp
