"""The schema inside the file: every table foonkb writes carries a COMMENT, and docs/schema.md is
generated from them."""

from __future__ import annotations

import shutil

import duckdb
import pytest
from conftest import REPO


def altered_copy(db, tmp_path, *statements: str):  # type: ignore[no-untyped-def]
    """A copy of ``db`` with ``statements`` run on it, as an older foonkb would have left it."""
    copy = tmp_path / "old.duckdb"
    shutil.copy(db, copy)
    con = duckdb.connect(str(copy))
    try:
        for statement in statements:
            con.execute(statement)
    finally:
        con.close()
    return copy


def comments(db) -> dict[str, str | None]:
    con = duckdb.connect(str(db), read_only=True)
    try:
        return dict(con.execute("select table_name, comment from duckdb_tables() where schema_name = 'main'").fetchall())
    finally:
        con.close()


def test_every_table_load_and_derive_write_has_a_comment(sample_derived_db):
    from foonkb.loader.store import BASE_TABLES

    from foonkb.plan.planner import CHOICE_TABLES

    found = comments(sample_derived_db)
    expected = set(BASE_TABLES) | {"reachable", "feasible", "depth", "blocked", "missing", "derivation", *CHOICE_TABLES}
    assert expected <= set(found)
    assert [t for t, text in found.items() if not text] == []
    assert found["units"] == (
        "One row per distinct functional unit (motion, set of inputs, set of outputs), numbered in order of first appearance."
    )
    assert found["reachable"].startswith("reachable(object_id): the kitchen has it") and found["reachable"].endswith("(foonkb derive)")
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    try:
        column = dict(con.execute(
            "select column_name, comment from duckdb_columns() where table_name = 'objects'"
        ).fetchall())
    finally:
        con.close()
    assert column["container"] == "null when the object is in no container" and column["object_id"] == "key"


def test_one_name_and_one_type_per_id_across_every_table(sample_derived_db):
    """Issue 25: every id column is an INTEGER named for what it holds, so derived and base tables
    join with `using (object_id)`; no table has a bare object/unit/goal column."""
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    try:
        columns = con.execute(
            "select table_name, column_name, data_type from duckdb_columns() where schema_name = 'main' and not internal"
        ).fetchall()
        ids = {(t, c): kind for t, c, kind in columns if c.endswith("_id")}
        assert {kind for kind in ids.values()} == {"INTEGER"}, ids
        # ingredient_mapping's object is a label (the recipe's word), as the mapping file says
        assert [(t, c) for t, c, kind in columns if c in ("object", "unit", "goal", "input_id") and kind != "VARCHAR"] == []
        assert ("blocked", "goal_object_id") in ids and ("required_input", "input_object_id") in ids
        for table in ("reachable", "depth", "bare_tool", "blocked", "missing"):
            assert (table, "object_id") in ids
        for table in ("feasible", "unit_depth", "produces", "required", "stood_for"):
            assert (table, "unit_id") in ids
        # The join the issue found silently empty: the sample's lemonade is blocked on a juicer.
        joined = con.execute(
            "select g.label, o.label from missing m join goals g on g.object_id = m.goal_object_id "
            "join objects o on o.object_id = m.object_id"
        ).fetchall()
        assert joined == [("lemonade", "juicer")]
        assert con.execute("select count(*) from reachable join objects using (object_id)").fetchone() == (
            con.execute("select count(*) from reachable").fetchone()
        )
    finally:
        con.close()


def refused_until_derived_again(run, db, why: str) -> None:  # type: ignore[no-untyped-def]
    """plan refuses ``db`` in one line that says ``why`` and asks for derive, which mends it."""
    planned = run("plan", "tea", "--db", db)
    assert planned.exit_code == 1
    assert planned.output.strip() == f"foonkb: {db}: {why}; run 'foonkb derive --db {db}' again"
    assert run("derive", "--db", db).exit_code == 0
    assert run("plan", "tea", "--db", db).exit_code == 0


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_knowledge_base_an_older_foonkb_derived_asks_for_derive_again(run, sample_derived_db, tmp_path):
    """Derived tables with the old column names (object, unit, goal) are named, not met by a Binder Error."""
    db = altered_copy(
        sample_derived_db, tmp_path,
        "alter table reachable rename column object_id to object",
        "alter table blocked rename column goal_object_id to goal",
    )
    refused_until_derived_again(
        run, db, "an older foonkb derived it (blocked, reachable lack the columns planning reads: "
        "ids are object_id, unit_id, goal_object_id now)"
    )


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_knowledge_base_derived_with_choice_input_asks_for_derive_again_which_drops_it(run, sample_derived_db, tmp_path):
    """Before issue 28's sixth session, derive stored every strategy's chosen edges as
    choice_input(strategy, object_id, position, input_object_id); it now stores required_input once.
    Such a file is named as an older foonkb's, and derive again drops the table no foonkb makes now."""
    db = altered_copy(
        sample_derived_db, tmp_path,
        "create table choice_input as select c.strategy, c.object_id, r.position, r.input_object_id "
        "from choice c join required_input r using (unit_id)",
        "drop table required_input",
        "update derivation set relation = 'choice_input' where relation = 'required_input'",
    )
    refused_until_derived_again(
        run, db, "its derivation lacks required_input, which planning reads (an older foonkb derived it, "
        "or the table was dropped)"
    )
    con = duckdb.connect(str(db), read_only=True)
    try:
        tables = {t for (t,) in con.execute("select table_name from duckdb_tables()").fetchall()}
        listed = {r for (r,) in con.execute("select relation from derivation").fetchall()}
    finally:
        con.close()
    assert "choice_input" not in tables | listed and "required_input" in tables & listed


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_user_outputs_say_what_made_them(run, sample_derived_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    program = tmp_path / "g.dl"
    program.write_text(".decl goal(o:number)\n.input goal\n.decl mine(o:number)\nmine(o) :- goal(o).\n.output mine\n")
    assert run("datalog", program, "--db", db).exit_code == 0
    rules = tmp_path / "r.dl"
    rules.write_text(program.read_text().replace("mine", "derived_mine"))
    assert run("derive", "--db", db, "--rules", rules).exit_code == 0
    found = comments(db)
    assert found["mine"] == f"made by foonkb datalog --db from {program}"
    assert found["derived_mine"] == f"made by foonkb derive --rules from {rules}"
    assert found["datalog_outputs"].startswith("One row per table `foonkb datalog PROGRAM --db KB` stored")


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_docs_schema_md_is_what_the_comments_generate():
    from foonkb.render.schema_doc import generated

    assert (REPO / "docs" / "schema.md").read_text(encoding="utf-8") == generated(), (
        "docs/schema.md is out of date: .venv/bin/python -m foonkb.render.schema_doc > docs/schema.md"
    )


def object_texts_match_describe(db) -> int:
    """object_text against FoonObject.describe() for every object; returns how many."""
    from foonkb.plan.planner import Planner

    con = duckdb.connect(str(db), read_only=True)
    try:
        texts = dict(con.execute("select object_id, text from object_text").fetchall())
        assert len(texts) == con.execute("select count(*) from objects").fetchall()[0][0]
        described = Planner(con, str(db)).objects(texts)
        assert {i: o.describe() for i, o in described.items()} == texts
        return len(texts)
    finally:
        con.close()


def test_object_text_is_how_foonkb_prints_each_object(sample_derived_db):
    assert object_texts_match_describe(sample_derived_db) == 51  # those the FOON lacks included


def test_object_text_on_the_universal_foon(universal_derived_db):
    assert object_texts_match_describe(universal_derived_db) == 4306


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_users_own_object_text_is_never_replaced(run, sample_db, tmp_path):
    from conftest import DATA

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    assert run("load", DATA, "--db", db).exit_code == 0  # foonkb's own view is replaced freely
    assert run("sql", "--write", "drop view object_text; create table object_text(mine integer)", "--db", db).exit_code == 0
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 1
    assert "the database has a table named 'object_text' that is not foonkb's view of readable objects" in result.output
    con = duckdb.connect(str(db), read_only=True)
    try:
        assert con.execute("select count(*) from object_text").fetchall() == [(0,)]
    finally:
        con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_knowledge_base_from_before_object_text_gets_it_when_opened(run, sample_derived_db, tmp_path):
    import hashlib

    db = altered_copy(sample_derived_db, tmp_path, "drop view object_text")  # as a load before the view existed left it
    before = hashlib.sha256(db.read_bytes()).hexdigest()
    result = run("sql", "--file", "queries/analytics/shared_intermediates.sql", "--db", db, "--format", "csv")
    assert result.exit_code == 0 and result.output.startswith("object,used_by_other_recipes")
    assert len(result.output.splitlines()) > 1
    assert hashlib.sha256(db.read_bytes()).hexdigest() == before  # a temporary view: the file is as it was
    assert run("load", REPO / "data", "--db", db).exit_code == 0  # and a load makes the view for good
    con = duckdb.connect(str(db), read_only=True)
    try:
        views = {r[0] for r in con.execute("select view_name from duckdb_views() where schema_name = 'main'").fetchall()}
    finally:
        con.close()
    assert "object_text" in views
