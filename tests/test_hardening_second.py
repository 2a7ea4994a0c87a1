"""The second hostile round (issue 22): each test failed on the code before its fix.

Items not here are still open; the closing note of the session says which.
"""

from __future__ import annotations

import pytest
from conftest import ENGINES, signal_and_wait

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
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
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
    _, err, _ = signal_and_wait(process, signal.SIGTERM, 30)
    assert (process.returncode, err) == (143, "foonkb: stopped (SIGTERM); nothing was committed\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["forever.dl"]  # no .out.*.partial, no .tmp


# ---- 3. a user's tables ----------------------------------------------------------------------------


@pytest.mark.parametrize("table,columns", [("sources", "url varchar, note varchar"), ("goals", "quarter integer, target varchar")])
def test_load_refuses_to_drop_a_users_table_that_shares_a_name_with_one_of_foonkbs(run, tmp_path, table, columns):
    import duckdb
    from conftest import DATA

    db = tmp_path / "mine.duckdb"
    con = duckdb.connect(str(db))
    con.execute(f"create table {table} ({columns})")
    con.execute(f"insert into {table} values (1, 'mine')" if table == "goals" else f"insert into {table} values ('u', 'mine')")
    con.close()
    before = db.read_bytes()
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
    assert f"a table named {table!r} that is not foonkb's" in result.output
    assert db.read_bytes() == before
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute(f"select count(*) from {table}").fetchall() == [(1,)]
    con.close()


def test_a_knowledge_base_loaded_again_is_still_replaced(run, tmp_path):
    from conftest import DATA

    db = tmp_path / "kb.duckdb"
    assert run("load", DATA, "--db", db).exit_code == 0
    assert run("load", DATA / "recipes" / "tea.txt", "--db", db).exit_code == 0  # foonkb's own tables: replaced


# ---- 8. round trips ---------------------------------------------------------------------------------


@pytest.mark.parametrize("written", ["mix**", "mix * *"])
def test_a_motion_that_ends_with_a_star_after_its_star_is_refused_at_file_and_line(run, tmp_path, written):
    import json

    (tmp_path / "FOON.txt").write_text(f"//\nO\twater\nS\tcold\nM\t{written}\nO\twater\nS\thot\n//\n")
    result = run("load", tmp_path / "FOON.txt", "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'FOON.txt'}:4: motion ") and "ends with '*'" in result.output
    assert not (tmp_path / "kb.duckdb").exists()
    node = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    (tmp_path / "unit.json").write_text(json.dumps([{"input_nodes": [node], "motion_node": written, "output_nodes": [node]}]))
    result = run("load", tmp_path / "unit.json", "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and "ends with '*'" in result.output and not (tmp_path / "kb.duckdb").exists()


# ---- 9. degenerate answers ----------------------------------------------------------------------------


def test_what_plan_writes_for_a_goal_in_the_kitchen_replays(run, sample_derived_db, tmp_path):
    import json

    sugar = '{"label": "sugar", "states": ["granulated"], "container": "bowl"}'
    for form in ("foon", "json"):
        out = tmp_path / f"sugar.{form}"
        result = run("plan", sugar, "--db", sample_derived_db, "-f", form, "-o", out)
        assert result.exit_code == 0 and "already in the kitchen" in result.output
        goal = [] if form == "json" else ["--goal", sugar]  # the JSON names its goal
        checked = run("validate", out, "--db", sample_derived_db, *goal)
        assert checked.exit_code == 0, checked.output
        assert checked.output.splitlines()[-2:] == ["goal reached: sugar (granulated) in [bowl]", "replays"]
    # Without a goal the kitchen has, an empty tree still replays nothing.
    tea = json.dumps({"label": "tea", "states": ["brewed"], "container": "mug"})
    result = run("validate", tmp_path / "sugar.foon", "--db", sample_derived_db, "--goal", tea)
    assert result.exit_code == 1 and "holds no functional unit, and the kitchen has no tea (brewed) in [mug]" in result.output


@pytest.mark.slow
def test_an_unreachable_object_that_is_no_goal_is_explained(universal_con):
    from foonkb.plan import Planner

    planner = Planner(universal_con)
    # blocked_objects.sql, taken for any object, is the rules' blocked relation for every goal.
    for goal in planner.goals():
        stored = [o for (o,) in universal_con.execute("select object_id from blocked where goal_object_id = ? order by 1", [goal.object_id]).fetchall()]
        assert planner.blocked_ids(goal) == stored, goal.label
    from foonkb.answer import answer_many
    from foonkb.validate import kitchen_from_database

    pudding_mix = next(
        planner.goal_by_id(o)
        for (o,) in universal_con.execute(
            "select o.object_id from objects o anti join reachable r using (object_id) "
            "where o.label = 'pudding mix' order by 1"
        ).fetchall()
    )
    assert pudding_mix.object_id not in {g.object_id for g in planner.goals()}
    (answer,) = answer_many(planner, [pudding_mix], "idfs", kitchen_from_database(universal_con))
    assert answer.status == "cannot be made" and len(answer.tree.blocked) == 2
    assert answer.explanation[-2] == "Fewest kitchen additions that make it reachable (1 object); add this:"


# ---- 4. memory limits ---------------------------------------------------------------------------------


@pytest.mark.parametrize("value", ["-5GB", "lots", "5 parsecs", ""])
def test_a_memory_limit_that_is_no_size_is_refused_in_one_line(run, sample_derived_db, value):
    result = run("derive", "--db", sample_derived_db, "--memory-limit", value)
    assert result.exit_code == 1 and result.output.endswith(f"foonkb: memory limit {value!r}: give a size such as 3GB or 500MB\n")


@pytest.mark.slow
def test_running_out_of_a_memory_limit_is_one_line_naming_the_rule_not_the_cleanup(run, universal_derived_db, tmp_path):
    import shutil

    db = tmp_path / "kb.duckdb"
    shutil.copy(universal_derived_db, db)
    before = db.read_bytes()
    result = run("derive", "--db", db, "--memory-limit", "20MB", "--engine", "duckdb")
    assert result.exit_code == 1
    error = result.output.splitlines()[-1]
    assert result.output.count("\n") == 2  # "deriving ...", then the error
    assert "reachability.dl:" in error and "Out of Memory Error" in error and "raise --memory-limit" in error
    assert "transaction is aborted" not in error and "SET memory_limit" not in error
    assert db.read_bytes() == before


# ---- 11. messages -------------------------------------------------------------------------------------


def test_a_datalog_runtime_error_names_the_rule_line_without_duckdbs_sql_advice(run, tmp_path):
    (tmp_path / "div.dl").write_text(".decl a(x:number)\na(1).\n.decl b(x:number)\nb(x / 0) :- a(x).\n.output b\n")
    result = run("datalog", tmp_path / "div.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'div.dl'}:4: evaluating {{b}} failed in DuckDB: ")
    assert "Division by zero" in result.output and "TRY(" not in result.output


# ---- 7. outputs -----------------------------------------------------------------------------------------


def test_a_single_file_output_gets_the_mode_an_ordinary_write_gives(run, sample_derived_db, tmp_path):
    import os
    import stat

    previous = os.umask(0o022)
    try:
        new = tmp_path / "new.txt"
        assert run("plan", "tea", "--db", sample_derived_db, "-o", new).exit_code == 0
        assert stat.S_IMODE(new.stat().st_mode) == 0o644
        kept = tmp_path / "kept.txt"
        kept.write_text("old\n")
        kept.chmod(0o640)
        assert run("plan", "tea", "--db", sample_derived_db, "-o", kept).exit_code == 0
        assert stat.S_IMODE(kept.stat().st_mode) == 0o640 and kept.read_text().startswith("//")
    finally:
        os.umask(previous)


def test_a_read_only_destination_is_refused_and_a_link_is_written_through(run, sample_derived_db, tmp_path):
    locked = tmp_path / "locked.txt"
    locked.write_text("mine\n")
    locked.chmod(0o444)
    result = run("plan", "tea", "--db", sample_derived_db, "-o", locked)
    assert result.exit_code == 1 and "the file is read-only; it was left as it is" in result.output
    assert locked.read_text() == "mine\n"
    target = tmp_path / "real.txt"
    target.write_text("old\n")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    assert run("plan", "tea", "--db", sample_derived_db, "-o", link).exit_code == 0
    assert link.is_symlink() and target.read_text().startswith("//")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.txt", "locked.txt", "real.txt"]


def test_plan_all_and_adapt_folders_never_overwrite_one_file_with_another(run, tmp_path):
    import json

    from foonkb.outputs import unique_stems

    assert unique_stems(["x", "x", "x-2"]) == ["x", "x-3", "x-2"]
    # Goals "ice cream" (twice: object ids added) and one labelled ice_cream-2, and a label of
    # 400 bytes: every tree gets its own file, and none is refused for its name's length.
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    labels = ["ice cream", "ice cream", "ice_cream-2", "é" * 200]
    folder = tmp_path / "kb"
    folder.mkdir()
    units = "".join(f"//\nO\twater\nS\tcold\nM\tfreeze\nO\t{label}\nS\tstate{n}\n" for n, label in enumerate(labels)) + "//\n"
    (folder / "FOON.txt").write_text(units)
    (folder / "kitchen.json").write_text(json.dumps([water]))
    goals = [{"label": label, "states": [f"state{n}"], "ingredients": [], "container": None} for n, label in enumerate(labels)]
    (folder / "goal_nodes.json").write_text(json.dumps(goals))
    db = tmp_path / "kb.duckdb"
    assert run("load", folder, "--db", db).exit_code == 0 and run("derive", "--db", db).exit_code == 0
    result = run("plan", "--all", "--db", db, "-s", "idfs", "-o", tmp_path / "plans")
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in (tmp_path / "plans").iterdir())
    assert len(files) == 4 and result.output.endswith(f"wrote 4 file(s) to {tmp_path / 'plans'}/\n")
    assert all(len(f.encode()) < 255 for f in files)


@pytest.mark.slow
def test_stats_counts_skipped_blocks_and_notes_apart(run, universal_db, tmp_path):
    from conftest import FOON

    lines = dict(line.rsplit(None, 1) for line in run("stats", "--db", universal_db).output.splitlines())
    assert (lines["blocks skipped"], lines["load notes"]) == ("0", "142")
    db = tmp_path / "f111.duckdb"
    assert run("load", FOON / "foon-111", "--db", db, "--skip-bad-blocks").exit_code == 0
    lines = dict(line.rsplit(None, 1) for line in run("stats", "--db", db).output.splitlines())
    assert (lines["blocks skipped"], lines["load notes"]) == ("1", "5")


def test_a_motion_rated_twice_with_two_rates_is_an_error_at_the_second_line(run, tmp_path):
    from conftest import DATA

    motions = tmp_path / "motion.txt"
    motions.write_text("mix\t0.5\nstir\t0.3\nmix\t0.5\nMix \t0.9\n")
    result = run("load", DATA, "--db", tmp_path / "kb.duckdb", "--motions", motions)
    assert result.exit_code == 1
    assert result.output == f"foonkb: {motions}:4: motion 'mix' is rated 0.9 here and 0.5 at line 1\n"
    assert not (tmp_path / "kb.duckdb").exists()


@pytest.mark.parametrize("query", ["select ?", "select $1"])
def test_a_positional_parameter_says_how_to_name_it(run, sample_db, query):
    result = run("sql", query, "--db", sample_db)
    assert result.exit_code == 1
    assert result.output == (
        "foonkb: query: positional parameters (? or $1) cannot be given on the command line; "
        "name them ($goal) and give --param goal=VALUE\n"
    )


def test_special_files_and_link_loops_are_one_line_for_every_command(run, sample_db, tmp_path):
    import os

    (tmp_path / "loop1").symlink_to(tmp_path / "loop2")
    (tmp_path / "loop2").symlink_to(tmp_path / "loop1")
    os.mkfifo(tmp_path / "fifo")
    for query_file, words in (("/dev/zero", "not a regular file"), (tmp_path / "fifo", "not a regular file"),
                              (tmp_path / "loop1", "Too many levels of symbolic links")):
        result = run("sql", "--file", query_file, "--db", sample_db)
        assert result.exit_code == 1 and result.output.count("\n") == 1 and words in result.output, result.output
    for command in (["load", tmp_path / "loop1", "--db", tmp_path / "kb.duckdb"],
                    ["datalog", tmp_path / "loop1", "-F", tmp_path, "-D", tmp_path / "out"]):
        result = run(*command)
        assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
        assert "a loop of symbolic links" in result.output or "Too many levels of symbolic links" in result.output
    assert not (tmp_path / "kb.duckdb").exists() and not (tmp_path / "out").exists()


def test_a_destination_on_a_read_only_file_system_is_named_as_given(run, sample_derived_db, tmp_path):
    """Not its hidden staging sibling. A read-only tmpfs: root may write into any folder else."""
    from conftest import mounted_tmpfs

    with mounted_tmpfs(tmp_path / "locked", "ro,size=64k") as locked:
        result = run("plan", "tea", "--db", sample_derived_db, "-o", locked / "tea.txt")
        assert result.exit_code == 1
        assert result.output.splitlines()[-1] == f"foonkb: {locked / 'tea.txt'}: Read-only file system"
        result = run("plan", "--all", "--db", sample_derived_db, "-s", "idfs", "-o", locked / "plans")
        assert result.exit_code == 1 and result.output.splitlines()[-1] == f"foonkb: {locked / 'plans'}: Read-only file system"


def test_json_names_what_it_found_in_json_words(run, tmp_path):
    from conftest import DATA

    folder = tmp_path / "kb"
    folder.mkdir()
    (folder / "tea.txt").write_text((DATA / "recipes" / "tea.txt").read_text())
    (folder / "kitchen.json").write_text('[\n [{"label": "water"}]\n]\n')
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.output == f"foonkb: {folder / 'kitchen.json'}:2: expected an object with a label, found a list\n"
    (folder / "kitchen.json").write_text('[{"label": "wat\\udc80er", "states": []}]\n')
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and result.output.startswith(f"foonkb: {folder / 'kitchen.json'}:1: label ")
    assert "a lone surrogate" in result.output and not (tmp_path / "kb.duckdb").exists()


# ---- 4. what Ctrl-C says after a commit -------------------------------------------------------------


def test_ctrl_c_right_after_a_loads_commit_says_the_changes_are_saved(run, tmp_path, monkeypatch):
    import duckdb
    from conftest import DATA

    from foonkb import database

    real = database.commit

    def then_ctrl_c(con):
        real(con)
        raise KeyboardInterrupt  # as if Ctrl-C came the moment the commit returned

    monkeypatch.setattr(database, "commit", then_ctrl_c)
    monkeypatch.setattr(database, "_commits", 0)
    db = tmp_path / "kb.duckdb"
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 0, result.output
    assert result.output.endswith("foonkb: interrupted (Ctrl-C) after the commit, which completed: the changes are saved\n")
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select count(*) from units").fetchall() == [(20,)]  # what it says is on disk
    con.close()


def test_ctrl_c_while_the_database_closes_after_a_commit_is_no_aborted(run, sample_db, tmp_path, monkeypatch):
    import os
    import shutil
    import signal

    from foonkb import database

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    real = database.close_holding_interrupts

    def ctrl_c_during_close(con):
        signal.signal(signal.SIGINT, signal.default_int_handler)
        original = con.close

        class Closing:
            def close(self):
                os.kill(os.getpid(), signal.SIGINT)  # arrives while the file is being closed
                original()

        return real(Closing())

    monkeypatch.setattr(database, "close_holding_interrupts", ctrl_c_during_close)
    monkeypatch.setattr(database, "_commits", 0)
    result = run("derive", "--db", db)
    assert "Aborted!" not in result.output
    assert result.exit_code == 0 and result.output.endswith(
        "foonkb: interrupted (Ctrl-C) after the commit, which completed: the changes are saved\n"
    ), result.output


# ---- 5. big programs --------------------------------------------------------------------------------


@pytest.mark.slow  # 2,000 relations evaluated
def test_a_program_of_two_thousand_relations_evaluates(tmp_path):
    """A sum of 2,000 counts was one expression, past DuckDB's depth limit: a ParserException."""
    from foonkb.datalog import run

    lines = [".decl r0(x:number)", "r0(1)."]
    for i in range(1, 2000):
        lines += [f".decl r{i}(x:number)", f"r{i}(x) :- r{i - 1}(x)."]
    (tmp_path / "chain.dl").write_text("\n".join(lines + [".output r1999"]) + "\n")
    assert run(tmp_path / "chain.dl", tmp_path, tmp_path / "out", engine="duckdb") == "duckdb"
    assert (tmp_path / "out" / "r1999.csv").read_text() == "1\n"


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_recursive_rule_too_wide_for_semi_naive_evaluation_is_refused_at_its_line(run, tmp_path):
    """200 atoms of its own relation: 200 joins of 200 atoms a round, memory past 24 GB, no time limit."""
    body = ", ".join(["a(1)"] * 200)
    (tmp_path / "wide.dl").write_text(f".decl a(x:number)\na(1).\na(1) :- {body}.\n.output a\n")
    result = run("datalog", tmp_path / "wide.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'wide.dl'}:3: a rule with 200 atoms of its own recursive relations")
    # As wide as the engine takes, it evaluates (and the same width of other relations is no recursion).
    body = ", ".join(["a(1)"] * 64)
    (tmp_path / "wide.dl").write_text(f".decl a(x:number)\na(1).\na(1) :- {body}.\n.output a\n")
    assert run("datalog", tmp_path / "wide.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb").exit_code == 0


def test_sql_parse_errors_name_the_line_of_the_script(run, sample_db, tmp_path):
    (tmp_path / "bad.sql").write_text("select 1;\n\nselect frm where;\n")
    result = run("sql", "--file", tmp_path / "bad.sql", "--db", sample_db)
    assert result.exit_code == 1 and result.output.startswith(f"foonkb: {tmp_path / 'bad.sql'}:3: Parser Error: ")


def test_a_symbol_its_csv_cannot_carry_is_refused_not_split(run, tmp_path):
    (tmp_path / "tab.dl").write_text('.decl s(x:symbol)\ns("a\\tb").\n.output s\n')
    result = run("datalog", tmp_path / "tab.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'tab.dl'}:3: s holds the symbol 'a\\tb'")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    "line, message",
    [
        ("O\tonion\tchopped", "O line has 'chopped' after its label"),
        ("O12\tonion\t1\t8\t9", "O line has '9' after its label"),
        ("S\tin\t[bowl]\thot", "S line has 3 fields after its tag, the third 'hot'"),
    ],
)
def test_extra_fields_on_object_and_state_lines_are_refused_at_file_and_line(run, tmp_path, line, message):
    # Whichever parser reads the file (the SQL one takes plain ASCII, Python the rest), a field
    # neither reads is refused, not dropped; the lab's `O<id> label flag number` still loads.
    for suffix in ("", " caf\u00e9"):  # plain ASCII and not
        (tmp_path / "FOON.txt").write_text(f"//\nO\tknife{suffix}\n{line}\nM\tcut\nO\tonion\nS\tchopped\n//\n")
        result = run("load", tmp_path / "FOON.txt", "--db", tmp_path / "kb.duckdb")
        assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
        assert result.output.startswith(f"foonkb: {tmp_path / 'FOON.txt'}:3: {message}")
        assert not (tmp_path / "kb.duckdb").exists()
    (tmp_path / "lab.txt").write_text("//\nO189\tfudge\t1\t8\nS2\tin\t[pan]\t\nM1\tcut\t0:01\t0:02\nO189\tfudge\t0\t8\nS3\tsliced\n//\n")
    assert run("load", tmp_path / "lab.txt", "--db", tmp_path / "kb.duckdb").exit_code == 0
