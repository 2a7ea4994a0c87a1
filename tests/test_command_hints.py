"""Every command a command prints as a hint runs: the report's (which leaves the per-file
questions out on a one-file FOON), derive's, the notes', the refusals' (once their placeholder is
filled), the PDDL install; and `load` counts what `count(*)` counts.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil

import duckdb
import pytest
from click.testing import CliRunner
from conftest import DATA, FOON, REPO, need_shared

import foonkb
from foonkb.cli import main


def _run_hint(command: str, cwd) -> None:
    """Run a ``foonkb ...`` command as a user would paste it (in the folder the hint was printed in)."""
    words = shlex.split(command)
    assert words[0] == "foonkb", command
    before = os.getcwd()
    os.chdir(cwd)
    try:
        result = CliRunner().invoke(main, words[1:])
    finally:
        os.chdir(before)
    assert result.exit_code == 0, (command, result.output)


# ---- hints that are commands ---------------------------------------------------------------

@pytest.mark.slow
def test_every_command_the_report_prints_runs(run, sample_derived_db, tmp_path):
    db = tmp_path / "sample.duckdb"
    shutil.copy(sample_derived_db, db)
    assert run("report", "--db", db, "-o", tmp_path / "report").exit_code == 0
    text = (tmp_path / "report" / "report.md").read_text()
    commands = re.findall(r"`(foonkb [^`]+)`", text)
    hints = [c for c in commands if " --" in c]  # the rest name a command in passing: `foonkb derive`
    assert sorted(set(commands) - set(hints)) == ["foonkb derive", "foonkb report", "foonkb validate"]
    assert len(hints) == 10  # one per analytics section: the five-file sample keeps all ten
    assert f"foonkb sql --db {db} --file queries/analytics/units_per_recipe.sql" in hints
    assert " -f queries" not in text
    for hint in hints:
        _run_hint(hint, tmp_path)


@pytest.mark.slow
def test_the_report_of_a_one_file_foon_leaves_out_the_per_file_questions(run, tmp_path):
    db = tmp_path / "one.duckdb"
    assert run("load", DATA / "recipes" / "scrambled_eggs.txt", "--db", db).exit_code == 0
    assert run("report", "--db", db, "-o", tmp_path / "report").exit_code == 0
    text = (tmp_path / "report" / "report.md").read_text()
    for title in ("Units per recipe", "Most shared intermediate objects", "Recipes per dish"):
        assert f"## {title}" not in text
    assert (
        "Units per recipe, Most shared intermediate objects and Recipes per dish are left out: they count each "
        "source file as a recipe, and this knowledge base was read from one file (a merged FOON, such as the "
        "universal FOON), so they would tell nothing (one row about that file, or none)."
    ) in text
    hints = [c for c in re.findall(r"`(foonkb [^`]+)`", text) if " --" in c]
    assert f"foonkb derive --db {db}" in hints  # the reachability sections wait for derive
    for hint in hints:
        _run_hint(hint, tmp_path)
    assert run("report", "--db", db, "-o", tmp_path / "again").exit_code == 0  # derived by the hint
    assert "## Goals the kitchen can reach" in (tmp_path / "again" / "report.md").read_text()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_derive_hint_of_plan_runs_and_then_plan_does(run, tmp_path):
    db = tmp_path / "kb.duckdb"
    assert run("load", DATA, "--db", db).exit_code == 0
    refused = run("plan", "tea", "--db", db)
    assert refused.exit_code == 1
    (hint,) = re.findall(r"run '(foonkb [^']+)'", refused.output)
    _run_hint(hint, tmp_path)
    assert run("plan", "tea", "--db", db).exit_code == 0


@pytest.mark.slow
def test_the_notes_hint_of_load_runs_and_finds_the_notes_it_counts(run, tmp_path):
    need_shared()
    db = tmp_path / "u.duckdb"
    result = run("load", FOON / "universal", "--db", db)
    assert result.exit_code == 0
    (count, query) = re.search(r"foonkb: note: (\d+) unit\(s\).*?: (select .*)$", result.stderr, re.MULTILINE).groups()
    rows = run("sql", query, "--db", db, "-f", "json")
    assert rows.exit_code == 0 and len(json.loads(rows.stdout)) == int(count) == 142
    # What load counts is count(*) of objects, and it says which of them no unit mentions.
    assert "loaded 2376 units, 4306 objects (4305 in the units, 1 only in the kitchen, goals or dishes) from 1 file(s)" in result.stdout
    con = duckdb.connect(str(db), read_only=True)
    try:
        assert con.execute("select count(*), count(*) filter (where in_foon) from objects").fetchall() == [(4306, 4305)]
    finally:
        con.close()
    stats = json.loads(run("stats", "--db", db, "-f", "json").stdout)
    assert (stats[0]["objects"], stats[0]["objects_in_units"]) == (4306, 4305)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_load_counts_the_objects_count_star_gives(run, tmp_path):
    db = tmp_path / "kb.duckdb"
    result = run("load", DATA, "--db", db)
    assert "loaded 20 units, 51 objects (50 in the units, 1 only in the kitchen, goals or dishes) from 5 file(s)" in result.stdout
    con = duckdb.connect(str(db), read_only=True)
    try:
        assert con.execute("select count(*) from objects").fetchall() == [(51,)]
    finally:
        con.close()
    with foonkb.connect(tmp_path / "api.duckdb") as kb:
        loaded = kb.load(DATA)
    assert (loaded.objects, loaded.objects_in_units) == (51, 50)


def test_the_install_hint_of_plan_s_pddl_is_docs_plannings_install():
    from foonkb.plan.pddl import INSTALL_HINT

    page = (REPO / "docs" / "planning.md").read_text()
    assert "pip install -e\n'.[planning]'" in page or "pip install -e '.[planning]'" in page
    assert ".venv/bin/pip install -e '.[planning]'" in INSTALL_HINT and "foonkb[planning]" not in INSTALL_HINT


# ---- explanations and the examples of docs/api.md and docs/planning.md ----------------------

@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_hints_of_two_refusals_run_once_their_placeholder_is_filled(run, sample_derived_db, tmp_path):
    """`sql -f FILE` names the --file to give; a missing database names the load that creates it."""
    refused = run("sql", "--db", sample_derived_db, "-f", "queries/analytics/motion_frequency.sql")
    assert refused.exit_code == 2
    (given,) = re.findall(r"give the file with (--file \S+)", refused.output)
    assert run("sql", "--db", sample_derived_db, *shlex.split(given)).exit_code == 0
    missing = tmp_path / "new.duckdb"
    refused = run("plan", "tea", "--db", missing)
    (hint,) = re.findall(r"create it with '(foonkb load FOON_FILES --db [^']+)'", refused.output)
    _run_hint(hint.replace("FOON_FILES", str(DATA)), tmp_path)
    assert missing.exists()
