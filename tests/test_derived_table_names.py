"""derive never drops a table or view of yours that shares a name with one it stores (issue 45, 1)."""

from __future__ import annotations

import shutil

import duckdb
import pytest


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("name", ["reachable", "depth", "missing", "choice", "required_input", "Unit_Depth"])
def test_a_user_table_named_like_a_derived_one_is_refused_and_kept(run, sample_db, tmp_path, name):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    made = run("sql", f"create table {name}(note varchar); insert into {name} values ('mine')", "--db", db, "--write")
    assert made.exit_code == 0, made.output
    result = run("derive", "--db", db)
    assert result.exit_code == 1
    assert result.output.splitlines()[1:] == [
        (f"foonkb: the database has a table named {name!r} that derive did not store (its columns: note VARCHAR), "
         "and derive stores a table of that name: rename yours")
    ]
    con = duckdb.connect(str(db), read_only=True)
    try:
        assert con.execute(f"select note from {name}").fetchall() == [("mine",)]
        assert con.execute("select count(*) from duckdb_tables() where table_name = 'derivation'").fetchall() == [(0,)]
    finally:
        con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_user_view_named_blocked_is_one_line_and_kept(run, sample_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    assert run("sql", "create view blocked as select 1 as x", "--db", db, "--write").exit_code == 0
    result = run("derive", "--db", db)
    assert result.exit_code == 1
    assert result.output.splitlines()[1:] == [
        ("foonkb: the database has a view named 'blocked' that derive did not store, "
         "and derive stores a table of that name: rename yours")
    ]
    con = duckdb.connect(str(db), read_only=True)
    try:
        assert con.execute("select x from blocked").fetchall() == [(1,)]
    finally:
        con.close()


@pytest.mark.slow  # three derives: over 0.7 s
def test_the_api_refuses_too_and_a_derive_still_replaces_its_own_tables(sample_db, tmp_path):
    import foonkb
    from foonkb.runtime.errors import FoonkbError

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    kb = foonkb.connect(db)
    try:
        kb.derive()
        kb.derive()  # what derive stored is its own (listed in derivation): replaced, not refused
        # With the record gone, its tables are still told by the mark in their comments...
        kb.sql("drop table derivation").fetchall()
        kb.derive()
        # ...which a table of yours does not carry.
        kb.sql("drop table derivation; drop table reachable; create table reachable(note varchar)").fetchall()
        with pytest.raises(FoonkbError, match="^the database has a table named 'reachable' that derive did not store"):
            kb.derive()
        assert kb.sql("select count(*) from reachable").fetchall() == [(0,)]
    finally:
        kb.close()


def test_a_view_in_place_of_derives_own_table_is_refused_with_derives_advice(run, sample_derived_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    assert run("sql", "drop table choice; create view choice as select 1 as x", "--db", db, "--write").exit_code == 0
    result = run("derive", "--db", db)
    assert result.exit_code == 1
    # (not a load's "or load into another file")
    assert result.output.splitlines()[1:] == ["foonkb: the database has a view named 'choice', which foonkb keeps as a table; rename it"]
