"""`sql --write` marks the derivation stale whatever database its script made current (issue 45, 2):
a `USE` or `SET search_path` to another database no longer hides the change from the check."""

from __future__ import annotations

import shutil

import duckdb
import pytest

JUICER = "insert into kb.kitchen_items select 100, object_id, true, 99, 'x' from kb.objects where label = 'juicer'"


@pytest.fixture
def kb(sample_derived_db, tmp_path):
    """A derived copy of the sample named kb.duckdb (its catalog is "kb"), and a second knowledge
    base beside it, derived too, to USE."""
    shutil.copy(sample_derived_db, tmp_path / "kb.duckdb")
    shutil.copy(sample_derived_db, tmp_path / "other.duckdb")
    return tmp_path / "kb.duckdb"


def stale(db) -> bool:
    con = duckdb.connect(str(db), read_only=True)
    try:
        return con.execute("select bool_or(stale) from derivation").fetchall()[0][0]
    finally:
        con.close()


@pytest.mark.slow  # a derive and two plans: over 0.7 s
@pytest.mark.parametrize("move", ["use o", "set search_path = 'o.main'", "set schema = 'o.main'"])
def test_a_kitchen_change_then_a_move_to_another_knowledge_base_is_stale(run, kb, move):
    other = kb.parent / "other.duckdb"
    result = run("sql", f"attach '{other}' as o (read_only); {JUICER}; {move}; select 1 as one", "--db", kb, "--write")
    assert result.exit_code == 0, result.output
    assert stale(kb) and not stale(other)
    planned = run("plan", "lemonade", "--db", kb)
    assert planned.exit_code == 1
    assert planned.output == (
        f"foonkb: {kb}: the derived tables are stale (the base tables changed after 'foonkb derive', or it "
        f"did not record what it ran on); run 'foonkb derive --db {kb}' again\n"
    )
    assert run("derive", "--db", kb).exit_code == 0
    assert run("plan", "lemonade", "--db", kb).exit_code == 0  # the juicer is in the kitchen now


def test_a_move_to_a_fresh_database_commits_and_is_not_stale(run, kb):
    fresh = kb.parent / "fresh.duckdb"
    result = run("sql", f"attach '{fresh}' as n; use n; create table notes(x int); insert into notes values (7); select 1 as one", "--db", kb, "--write")
    assert result.exit_code == 0, result.output
    assert result.output == "| one |\n| --: |\n|   1 |\n(1 row)\n"
    assert not stale(kb)
    con = duckdb.connect(str(fresh), read_only=True)
    try:
        assert con.execute("select x from notes").fetchall() == [(7,)]
    finally:
        con.close()


def test_a_script_that_detaches_the_knowledge_base_commits_nothing(run, kb):
    fresh = kb.parent / "fresh.duckdb"
    result = run("sql", f"attach '{fresh}' as n; {JUICER}; use n; detach kb; select 1", "--db", kb, "--write")
    assert result.exit_code == 1
    assert result.output == "foonkb: the script detached the knowledge base (kb); nothing was committed\n"
    assert not stale(kb)
    assert run("plan", "lemonade", "--db", kb).exit_code == 1  # the kitchen as it was: no juicer
