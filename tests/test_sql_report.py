"""`foonkb sql`, the analytics query scripts, `foonkb report` and drawing task trees."""

from __future__ import annotations

import csv
import io
import json

import duckdb
import pytest
from conftest import REPO

from foonkb.render.graphviz import dot_program

ANALYTICS = sorted((REPO / "queries" / "analytics").glob("*.sql"))


def sql(run, db, *args):
    result = run("sql", "--db", db, *args)
    assert result.exit_code == 0, result.output
    return result.stdout


def test_sql_prints_a_table_csv_and_json(run, sample_db):
    query = "select motion, count(*) as n from units group by motion order by n desc, motion"
    table = sql(run, sample_db, query)
    assert table.splitlines()[0].split() == ["|", "motion", "|", "n", "|"]
    rows = list(csv.reader(io.StringIO(sql(run, sample_db, query, "--format", "csv"))))
    records = json.loads(sql(run, sample_db, query, "--format", "json"))
    assert rows[0] == ["motion", "n"] and len(rows) - 1 == len(records)
    assert sum(r["n"] for r in records) == 20  # the sample's units
    assert f"({len(records)} rows)" in table


def test_parameters_are_bound_not_pasted(run, sample_db):
    tricky = "x' or '1'='1"
    out = json.loads(sql(run, sample_db, "select count(*) as n from goals where label = $label", "--param", f"label={tricky}", "--format", "json"))
    assert out == [{"n": 0}]
    out = json.loads(sql(run, sample_db, "select $n + 1 as m, $xs as xs", "-p", "n=41", "-p", "xs=[1, 2]", "--format", "json"))
    assert out == [{"m": 42, "xs": [1, 2]}]


def test_the_planner_queries_run_from_the_cli(run, sample_derived_db):
    goal = json.loads(sql(run, sample_derived_db, "select object_id from goals where label = 'tea'", "--format", "json"))
    out = sql(
        run, sample_derived_db, "--file", "queries/plan/tree.sql",
        "-p", f"goals=[{goal[0]['object_id']}]", "-p", "strategy=h1", "-p", "search_order=false", "--format", "json",
    )
    assert len(json.loads(out)) == 3


def test_scripts_run_in_order_on_one_connection(run, sample_derived_db):
    """A script's temporary view is there for the next script and the query."""
    out = sql(run, sample_derived_db, "--file", "queries/plan/candidates/h2.sql", "select count(*) as n from candidates_h2",
              "--format", "json")
    assert json.loads(out)[0]["n"] > 0


def test_sql_errors_are_one_line(run, sample_db, tmp_path):
    def error(*args):
        result = run("sql", "--db", sample_db, *args)
        assert result.exit_code == 1, result.output
        assert len(result.output.strip().splitlines()) == 1
        return result.output

    assert "Parser Error" in error("selec 1")
    assert "give --param for $goal" in error("select $goal")
    assert "no statement uses --param extra" in error("select 1", "-p", "extra=1")
    assert "read-only" in error("create table t (x int)").lower()
    assert "no such query file" in error("--file", str(tmp_path / "nothing.sql"))
    assert run("sql", "--db", sample_db).exit_code == 2


@pytest.mark.parametrize("path", ANALYTICS, ids=lambda p: p.name)
def test_every_analytics_script_says_what_it_answers_and_runs(run, sample_derived_db, path):
    header = path.read_text().splitlines()[0]
    assert header.startswith("-- ") and ":" in header
    records = json.loads(sql(run, sample_derived_db, "--file", path, "--format", "json"))
    if path.name == "label_lint.sql":  # the sample's names are clean: no typo found is the answer
        assert records == []           # (tests/test_label_lint.py checks its 11 rows on the universal FOON)
    else:
        assert records, path.name


def test_analytics_figures_agree_with_the_base_tables(run, sample_derived_db):
    def records(name):
        return json.loads(sql(run, sample_derived_db, "--file", f"queries/analytics/{name}.sql", "--format", "json"))

    con = duckdb.connect(str(sample_derived_db), read_only=True)
    count = lambda q: con.execute(q).fetchall()[0][0]
    assert sum(r["units"] for r in records("motion_frequency")) == count("select count(*) from units")
    assert sum(r["blocks"] for r in records("units_per_recipe")) == count("select count(*) from unit_sources")
    assert sum(r["objects"] for r in records("depth_histogram")) == count("select count(*) from reachable")
    reach = {r["label"]: r["reachable"] for r in records("goal_reachability")}
    assert reach == {"sweet potato": True, "tea": True, "scrambled eggs": True, "salad": True, "lemonade": False}
    dishes = {r["dish"]: r["recipes"] for r in records("recipes_per_dish")}
    assert sum(dishes.values()) == count("select count(*) from sources")
    unlocks = records("kitchen_unlocks")
    assert max(r["objects_needing_it"] for r in unlocks) <= count("select count(*) from reachable")
    con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_shared_intermediates_on_the_lab_recipes(run, tmp_path):
    from conftest import FOON, need_shared

    need_shared()
    db = tmp_path / "f111.duckdb"
    assert run("load", FOON / "foon-111", "--db", db, "--skip-bad-blocks").exit_code == 0
    shared = json.loads(sql(run, db, "--file", "queries/analytics/shared_intermediates.sql", "--format", "json"))
    assert shared and all(r["used_by_other_recipes"] >= 1 for r in shared)
    assert [r["used_by_other_recipes"] for r in shared] == sorted((r["used_by_other_recipes"] for r in shared), reverse=True)
    dishes = {r["dish"]: r["recipes"] for r in json.loads(sql(run, db, "--file", "queries/analytics/recipes_per_dish.sql", "--format", "json"))}
    assert dishes["garlic bread"] >= 3 and dishes["salad"] >= 5


PNG = b"\x89PNG\r\n\x1a\n"


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_report_writes_markdown_and_plots(run, sample_derived_db, tmp_path):
    result = run("report", "--db", sample_derived_db, "-o", tmp_path / "report")
    assert result.exit_code == 0, result.output
    report = (tmp_path / "report" / "report.md").read_text()
    for title in ("Motion frequency", "Recipes per dish", "Depth of reachable objects", "Task tree sizes",
                  "Greedy against optimal task trees", "Plans with a human helper"):
        assert f"## {title}" in report
    for picture in ("motion_frequency.png", "depth_histogram.png", "tree_sizes.png", "greedy_vs_optimal.png",
                    "human_helper.png"):
        assert f"]({picture})" in report
        assert (tmp_path / "report" / picture).read_bytes().startswith(PNG)
    assert "| lemonade" in report and "cannot be made" in report


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_report_before_derive_says_what_it_left_out(run, sample_db, tmp_path):
    result = run("report", "--db", sample_db, "-o", tmp_path / "r")
    assert result.exit_code == 0, result.output
    report = (tmp_path / "r" / "report.md").read_text()
    assert "run `foonkb derive" in report and "## Task tree sizes" not in report


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_dot_renders_to_svg_and_png_or_says_how_to_install(run, sample_derived_db, tmp_path, monkeypatch):
    if dot_program() is None:
        pytest.skip("Graphviz's dot is not installed here (apt-get install graphviz)")
    svg = run("plan", "tea", "--db", sample_derived_db, "-f", "svg").stdout
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg
    assert run("plan", "tea", "--db", sample_derived_db, "-f", "png", "-o", tmp_path / "t.png").exit_code == 0
    assert (tmp_path / "t.png").read_bytes().startswith(PNG)


def test_without_graphviz_the_error_says_how_to_install_it(run, sample_derived_db, tmp_path, monkeypatch):
    monkeypatch.delenv("FOONKB_DOT", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    result = run("plan", "tea", "--db", sample_derived_db, "-f", "svg", "-o", tmp_path / "t.svg")
    assert result.exit_code == 1
    assert "apt-get install graphviz" in result.output
    assert not (tmp_path / "t.svg").exists()


def test_the_examples_in_sql_help_run(run, sample_derived_db):
    """Each example line of `foonkb sql --help` runs as written (on the sample's database)."""
    import shlex

    examples = [line.strip() for line in run("sql", "--help").output.splitlines() if line.strip().startswith("foonkb sql ")]
    assert len(examples) == 3
    for example in examples:
        args = shlex.split(example)[1:]
        args[args.index("--db") + 1] = str(sample_derived_db)
        result = run(*args)
        assert result.exit_code == 0, (example, result.output)
