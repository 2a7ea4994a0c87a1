"""A failed `sql --write` leaves nothing of itself on disk either (issue 45): the files its
ATTACH, COPY ... TO and EXPORT DATABASE created are removed, files that were there before are
not. The first test failed before the fix (new.duckdb, out.csv and the export folder stayed)."""

from __future__ import annotations

import shutil

import pytest

SCRIPT = (
    "attach 'new.duckdb' as n; "
    "copy (select 1 as x) to 'out.csv'; copy (select 2 as x) to 'kept.csv'; "
    "copy (select 3 as x) to 'it''s.csv'; export database 'exported'; "
    "create table mine as select 1 as x; select * from no_such_table"
)


@pytest.fixture
def kb(sample_db, tmp_path, monkeypatch):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    monkeypatch.chdir(tmp_path)
    return db


def test_files_a_failed_script_created_are_removed_and_older_ones_kept(run, kb, tmp_path):
    (tmp_path / "kept.csv").write_text("there before\n")
    before = sorted(p.name for p in tmp_path.iterdir())
    result = run("sql", SCRIPT, "--write", "--db", kb)
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith("foonkb: query: Catalog Error: Table with name no_such_table does not exist!")
    assert sorted(p.name for p in tmp_path.iterdir()) == before
    assert (tmp_path / "kept.csv").exists()  # there before the script: left alone
    assert run("sql", "select count(*) from duckdb_tables() where table_name = 'mine'", "--db", kb, "-f", "csv").output == "count_star()\n0\n"


def test_files_of_a_script_that_succeeds_stay(run, kb, tmp_path):
    result = run("sql", SCRIPT.rsplit(";", 1)[0], "--write", "--db", kb)
    assert result.exit_code == 0, result.output
    for name in ("new.duckdb", "out.csv", "it's.csv", "kept.csv", "exported"):
        assert (tmp_path / name).exists(), name


def test_an_absolute_path_and_an_attach_if_not_exists_are_removed_too(run, kb, tmp_path):
    target = tmp_path / "elsewhere"
    target.mkdir()
    script = (
        f"attach if not exists '{target / 'a.duckdb'}' as a; create table a.t(x int); "
        f"copy (select 1) to '{target / 'b.parquet'}' (format parquet); select 1/0::int as fails, error('stop')"
    )
    result = run("sql", script, "--write", "--db", kb)
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert list(target.iterdir()) == []
