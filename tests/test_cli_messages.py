"""What the commands tell: a database in use and by which process, the report's install hint that
works from a clone, derive's stages and the whole time (issue 25).
"""

from __future__ import annotations

import subprocess
import sys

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


def test_the_report_hint_names_an_install_that_works_from_a_clone(run):
    result = run("report", "--help")
    assert ".venv/bin/pip install -e '.[report]'" in " ".join(result.output.split())
    assert "pip install 'foonkb[report]'" not in result.output


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_derive_tells_each_stage_and_the_whole_time(run, sample_db, tmp_path):
    import shutil

    from foonkb.derive.derive import derive_into
    from foonkb.runtime.database import open_database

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
        "the planner's choices for every strategy", "the cook's classes (rules/cook_term.facts)", f"your rules: {rules}",
    ]
    result = run("derive", "--db", db, "--engine", "duckdb")
    first = result.output.splitlines()[1]  # (no stage lines: the test's stderr is not a terminal)
    assert result.exit_code == 0 and first.startswith("engine: duckdb; evaluated in ") and first.endswith(" s in all")
