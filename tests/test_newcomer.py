"""Issue 25's small things a newcomer trips on: a database in use, `plan -o FOLDER`, the report's
install hint, and a lint for labels that look like typos."""

from __future__ import annotations

import json
import subprocess
import sys
import time

import duckdb
import pytest


def test_a_database_in_use_says_so_and_by_which_process(run, sample_db, tmp_path):
    import shutil

    db = tmp_path / "held.duckdb"
    shutil.copy(sample_db, db)
    holder = subprocess.Popen(
        [sys.executable, "-c", f"import duckdb, sys, time; c = duckdb.connect({str(db)!r}); print('held', flush=True); time.sleep(60)"],
        stdout=subprocess.PIPE, text=True,
    )
    try:
        assert holder.stdout is not None and holder.stdout.readline() == "held\n"
        result = run("stats", "--db", db)
        assert result.exit_code == 1 and result.output.count("\n") == 1
        assert result.output.startswith(f"foonkb: {db}: in use by another process (")
        assert f"PID {holder.pid}), which holds it for writing: close the database there" in result.output
    finally:
        holder.kill()
        holder.wait()


def test_plan_to_a_folder_is_refused_before_planning(run, sample_derived_db, tmp_path):
    started = time.perf_counter()
    result = run("plan", "scrambled eggs", "--db", sample_derived_db, "-o", tmp_path)
    assert result.exit_code == 2 and f"-o {tmp_path} is a folder: give a file name" in result.output
    assert "scrambled eggs [" not in result.output  # nothing was planned first
    assert list(tmp_path.iterdir()) == []
    assert time.perf_counter() - started < 60


def test_the_report_hint_names_an_install_that_works_from_a_clone(run):
    result = run("report", "--help")
    assert ".venv/bin/pip install -e '.[report]'" in " ".join(result.output.split())
    assert "pip install 'foonkb[report]'" not in result.output


def test_label_lint_finds_the_cut_off_glass_and_no_plural(universal_con):
    from foonkb.resources import query_text

    rows = universal_con.execute(query_text("analytics/label_lint.sql")).fetchall()
    assert ("drinking glas", 12, "drinking glass", 15) in rows
    assert ("lemon gras", 7, "lemon grass", 11) in rows
    assert len(rows) == 11
    suspects = {r[0] for r in rows} | {r[2] for r in rows}
    assert not {"egg", "eggs", "batter", "butter"} & suspects


def test_label_lint_on_a_small_table():
    from foonkb.resources import query_text

    con = duckdb.connect()
    con.execute("create table objects (object_id integer, label varchar, container varchar)")
    con.execute("create table object_ingredients (object_id integer, position integer, ingredient varchar)")
    con.execute(
        "insert into objects values (1, 'egg', null), (2, 'eggs', null), (3, 'eggs', null), (4, 'whisk', 'mixing bowl'),"
        " (5, 'whisk', 'mixing bowl'), (6, 'spoon', 'mixing bowls'), (7, 'batter', null), (8, 'butter', null), (9, 'butter', null)"
    )
    con.execute("insert into object_ingredients values (4, 0, 'choocolate'), (5, 0, 'chocolate'), (6, 0, 'chocolate')")
    rows = con.execute(query_text("analytics/label_lint.sql")).fetchall()
    assert rows == [("choocolate", 1, "chocolate", 2)]


def test_sql_reads_a_script_from_standard_input(sample_db):
    from click.testing import CliRunner

    from foonkb.cli import main

    runner = CliRunner()
    result = runner.invoke(main, ["sql", "--file", "-", "--db", str(sample_db), "--format", "csv"],
                           input="select count(*) as n\nfrom units;\n")
    con = duckdb.connect(str(sample_db), read_only=True)
    (count,) = con.execute("select count(*) from units").fetchone()
    con.close()
    assert result.exit_code == 0 and result.output == f"n\n{count}\n"
    twice = runner.invoke(main, ["sql", "--file", "-", "--file", "-", "--db", str(sample_db)], input="select 1")
    assert twice.exit_code == 2 and "can be read once" in twice.output


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_derive_tells_each_stage_and_the_whole_time(run, sample_db, tmp_path):
    import shutil

    from foonkb.database import open_database
    from foonkb.derive import derive_into

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    rules = tmp_path / "mine.dl"
    rules.write_text(".decl goal(o:number)\n.input goal\n.decl mine(o:number)\nmine(o) :- goal(o).\n.output mine\n")
    stages: list[str] = []
    con = open_database(db, read_only=False)
    try:
        derive_into(con, engine="duckdb", rules=[rules], progress=stages.append)
    finally:
        con.close()
    assert stages == [
        "evaluating reachability.dl (duckdb)", "storing the derived tables",
        "the planner's choices for every strategy", f"your rules: {rules}",
    ]
    result = run("derive", "--db", db, "--engine", "duckdb")
    first = result.output.splitlines()[1]  # (no stage lines: the test's stderr is not a terminal)
    assert result.exit_code == 0 and first.startswith("engine: duckdb; evaluated in ") and first.endswith(" s in all")


def test_sql_minus_f_is_format_as_everywhere_and_a_query_file_there_names_file(run, sample_db, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("sql", "select 1 as one", "--db", sample_db, "-f", "json")
    assert result.exit_code == 0 and json.loads(result.stdout) == [{"one": 1}]
    (tmp_path / "q.sql").write_text("select 2 as two")
    for given in ("q.sql", "queries/analytics/motion_frequency.sql", "-"):
        refused = run("sql", "--db", sample_db, "-f", given)
        assert refused.exit_code == 2
        assert f"'{given}' is a query file: -f is --format, as in every foonkb command; give the file with --file {given}" in refused.output
    assert json.loads(run("sql", "--file", "q.sql", "--db", sample_db, "-f", "json").stdout) == [{"two": 2}]