"""Honest questions: the bundled questions count what their comments say (needs_knife the task
trees `plan` gives), the report leaves out what means nothing on a merged FOON, every command a
command prints as a hint runs, an explanation's first line says what to add, and `load` counts
what `count(*)` counts."""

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

NEEDS_KNIFE = REPO / "rules" / "questions" / "needs_knife.dl"
# Every goal's backward closure (every unit making it, or an input of such a unit, again and
# again), with a knife among its units' inputs: what needs_knife counted before.
CLOSURE_KNIFE = """
with recursive goal_unit(goal_object_id, unit_id) as (
    select g.object_id, o.unit_id from goals g join unit_outputs o on o.object_id = g.object_id
    union
    select gu.goal_object_id, o.unit_id
    from goal_unit gu join unit_inputs i on i.unit_id = gu.unit_id join unit_outputs o on o.object_id = i.object_id
)
select count(distinct gu.goal_object_id) from goal_unit gu
join unit_inputs i on i.unit_id = gu.unit_id join objects k on k.object_id = i.object_id and k.label = 'knife'
"""


def _knife_dishes(run, db) -> list[str]:
    result = run("datalog", NEEDS_KNIFE, "--db", db, "--print", "--format", "json")
    assert result.exit_code == 0, result.output
    return sorted(row["dish"] for row in json.loads(result.stdout)["needs_knife"])


def _planned_with_a_knife(db) -> tuple[list[str], int]:
    """The goals whose idfs tree, planned here, has a step taking a knife; and how many have a tree."""
    with foonkb.connect(db, read_only=True) as kb:
        answers = kb.plan_many([row[1] for row in kb.goals().fetchall()], "idfs")
    knife = sorted({a.tree.goal.label for a in answers if any(o.label == "knife" for s in a.steps for o in s.inputs)})
    return knife, sum(1 for a in answers if a.steps)


def test_needs_knife_counts_the_trees_plan_gives_on_the_sample(run, sample_derived_db):
    planned, with_tree = _planned_with_a_knife(sample_derived_db)
    assert _knife_dishes(run, sample_derived_db) == planned
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    try:
        assert con.execute(CLOSURE_KNIFE).fetchall() == [(3,)]  # lemonade's closure takes a knife, its tree does not exist
    finally:
        con.close()
    assert (planned, with_tree) == (["salad", "sweet potato"], 4)


@pytest.mark.slow
def test_needs_knife_counts_the_trees_plan_gives_on_the_universal_foon(run, universal_derived_db):
    planned, with_tree = _planned_with_a_knife(universal_derived_db)
    assert _knife_dishes(run, universal_derived_db) == planned
    assert (len(planned), with_tree) == (14, 23)
    assert "whipped cream" not in planned and "fried rice" not in planned  # no tree: the kitchen cannot make them
    con = duckdb.connect(str(universal_derived_db), read_only=True)
    try:
        assert con.execute(CLOSURE_KNIFE).fetchall() == [(25,)]  # what the closure says, the README's other figure
    finally:
        con.close()


def test_the_other_questions_say_they_count_backward_closures():
    for name in ("shared_subtrees", "unused_kitchen"):
        for path in (REPO / "rules" / "questions" / f"{name}.dl", REPO / "queries" / "questions" / f"{name}.sql"):
            header = path.read_text().split(".decl")[0].split("with recursive")[0]
            assert "backward closure" in header and "not the task tree" in header, path


# ---- hints that are commands ---------------------------------------------------------------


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


def test_the_install_hint_of_plan_s_pddl_is_the_readmes_install():
    from foonkb.pddl import INSTALL_HINT

    readme = (REPO / "README.md").read_text()
    assert "pip install -e\n'.[planning]'" in readme or "pip install -e '.[planning]'" in readme
    assert ".venv/bin/pip install -e '.[planning]'" in INSTALL_HINT and "foonkb[planning]" not in INSTALL_HINT


# ---- explanations and the README's examples -------------------------------------------------


def test_an_explanations_first_line_says_what_to_add(sample_derived_db):
    with foonkb.connect(sample_derived_db, read_only=True) as kb:
        first = kb.plan("lemonade").explanation[0]
    assert first == (
        "lemonade (mixed) in [pitcher] cannot be made from this kitchen; add juicer to the kitchen to make it "
        "(or the other smallest addition listed below)."
    )


@pytest.mark.slow
def test_whipped_creams_explanation_names_an_addition(universal_derived_db):
    with foonkb.connect(universal_derived_db, read_only=True) as kb:
        first = kb.plan("whipped cream").explanation[0]
    assert first == (
        "whipped cream (whipped, creamy) in [mixing bowl] cannot be made from this kitchen; add mixing bowl containing "
        "{condensed milk, cream cheese, pudding mix} in [mixer] to the kitchen to make it (or any of the 2 other "
        "smallest additions listed below)."
    )


def test_the_readmes_steps_join_is_ordered(sample_derived_db):
    readme = (REPO / "README.md").read_text()
    (query,) = re.findall(r'kb\.sql\("(select s\.step, u\.motion from steps s join units u using \(unit_id\)[^"]*)"\)', readme)
    with foonkb.connect(sample_derived_db, read_only=True) as kb:
        kb.plan("scrambled eggs").to_relation("steps")
        rows = kb.sql(query).fetchall()
    assert [step for step, _ in rows] == [1, 2, 3]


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


@pytest.mark.slow
def test_the_per_file_questions_tell_nothing_on_the_universal_foon(run, universal_derived_db):
    """Why the report leaves them out of a one-file FOON: one row about the file, or none."""
    rows = {
        name: len(json.loads(run("sql", "--db", universal_derived_db, "--file", f"queries/analytics/{name}.sql", "-f", "json").stdout))
        for name in ("units_per_recipe", "recipes_per_dish", "shared_intermediates")
    }
    assert rows == {"units_per_recipe": 1, "recipes_per_dish": 1, "shared_intermediates": 0}
