"""Every table, view and column foonkb writes carries a comment that says what a row (or the
column) is: no two tables share one, and no comment is a script's how-to-run header."""

from __future__ import annotations

import duckdb
import pytest

from foonkb.cli import main


@pytest.fixture(scope="module")
def commented(sample_derived_db, tmp_path_factory):
    """The derived sample with a `datalog --db` run stored too (so datalog_outputs exists)."""
    import shutil

    from click.testing import CliRunner
    from conftest import REPO

    db = tmp_path_factory.mktemp("comments") / "sample.duckdb"
    shutil.copy(sample_derived_db, db)
    result = CliRunner().invoke(main, ["datalog", str(REPO / "rules" / "questions" / "unused_kitchen.dl"), "--db", str(db)])
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(db), read_only=True)
    yield con
    con.close()


def _tables(con) -> list[tuple[str, str | None]]:
    from foonkb.runtime.resources import query_text

    return con.execute(query_text("catalog/table_comments.sql")).fetchall()


def test_every_table_view_and_column_has_a_comment(commented):
    from foonkb.runtime.resources import query_text

    tables = _tables(commented)
    foonkbs = [(t, c) for t, c in tables if t != "unused_kitchen"]  # yours: "made by foonkb datalog --db from ..."
    assert {"choice", "required_input", "derivation", "datalog_outputs", "blocked", "goals"} <= {t for t, _ in foonkbs}
    assert [t for t, c in tables if not c] == []
    assert [v for v, c in commented.execute(query_text("catalog/view_comments.sql")).fetchall() if not c] == []
    columns = commented.execute(query_text("catalog/column_comments.sql")).fetchall()
    assert [(t, c) for t, c, _, note in columns if not note] == []  # yours too: unused_kitchen's


def test_every_column_of_every_derived_table_has_a_comment(commented):
    from foonkb.runtime.resources import query_text

    derived = {r for (r,) in commented.execute(query_text("catalog/derived_tables.sql")).fetchall()}
    assert derived == {
        "bare_tool", "blocked", "choice", "depth", "feasible", "missing", "produces", "reachable",
        "required", "required_input", "stood_for", "unit_depth",
        "cook_term", "food_role", "motion_class", "place_class",  # the cook's classes (issue 44)
    }
    columns = [row for row in commented.execute(query_text("catalog/column_comments.sql")).fetchall() if row[0] in derived]
    assert len(columns) == 32  # 23, and the cook classes: cook_term 3, motion_class 2, food_role 2, place_class 2
    assert [(t, c) for t, c, _, note in columns if not note] == []


def test_no_two_tables_share_a_comment_and_none_is_a_script_header(commented):
    tables = _tables(commented)
    texts = [c for _, c in tables]
    assert len(set(texts)) == len(texts), [t for t, c in tables if texts.count(c) > 1]
    for table, text in tables:
        for header in ("run the six", "million rows", "foonkb sql --db", "duckdb foon.duckdb", "This script",
                       "chain_depth", "Closing backwards"):  # how a script runs or a rule computes: not what a row is
            assert header not in text, (table, text)
    comments = dict(tables)
    assert comments["required_input"].startswith("One row per input a unit requires")
    assert comments["choice"].startswith("One row per greedy strategy and object")


def test_the_goal_id_columns_say_which_id_they_hold(commented):
    """`blocked.goal_object_id` holds the goal's object: the comment names the join, which gives
    the sample's 3 blocked objects of lemonade, where the tempting one on goals.goal_id gives none."""
    notes = {
        (t, c): note
        for t, c, note in commented.execute(
            "select table_name, column_name, comment from duckdb_columns() where column_name in ('goal_id', 'goal_object_id', 'object_id')"
        ).fetchall()
    }
    for table in ("blocked", "missing"):
        assert notes[(table, "goal_object_id")].startswith("the goal's object: goals.object_id, not goals.goal_id")
    assert notes[("goals", "goal_id")].endswith("(not an object id)")
    assert "blocked.goal_object_id" in notes[("goals", "object_id")]
    right = "select count(*) from goals g join blocked b on g.object_id = b.goal_object_id"
    assert commented.execute(right).fetchall() == [(3,)]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_columns_of_your_tables_are_commented_too(run, sample_derived_db, tmp_path):
    """A table your program stored (datalog --db, derive --rules): its `// column NAME:` lines
    name its columns, else each says where it is declared."""
    import shutil

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    program = tmp_path / "mine.dl"
    program.write_text(
        ".decl goal(object_id:number)\n.input goal\n"
        "// mine(object_id, tag): the goals, tagged.\n// column object_id: a goal's object (-> objects)\n"
        '.decl mine(object_id:number, tag:symbol)\nmine(o, "g") :- goal(o).\n.output mine\n'
    )
    assert run("datalog", program, "--db", db).exit_code == 0
    rules = tmp_path / "derived_mine.dl"
    rules.write_text(program.read_text().replace("mine", "derived_mine"))
    assert run("derive", "--db", db, "--rules", rules).exit_code == 0
    con = duckdb.connect(str(db), read_only=True)
    try:
        notes = con.execute(
            "select table_name, column_name, comment from duckdb_columns() "
            "where table_name in ('mine', 'derived_mine') order by table_name, column_index"
        ).fetchall()
    finally:
        con.close()
    assert notes == [
        ("derived_mine", "object_id", "a goal's object (-> objects)"),
        ("derived_mine", "tag", f"attribute 2 of derived_mine (symbol), as {rules} declares it"),
        ("mine", "object_id", "a goal's object (-> objects)"),
        ("mine", "tag", f"attribute 2 of mine (symbol), as {program} declares it"),
    ]
