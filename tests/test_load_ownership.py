"""Loads own only foonkb's tables, append equals one load of everything, files open in DuckDB 1.x."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import duckdb
import pytest
from conftest import DATA, FOON, need_shared
from foonkb.loader import BASE_TABLES

from foonkb.runtime.database import STORAGE_VERSION


def tables_of(db: Path) -> dict[str, list[tuple]]:
    con = duckdb.connect(str(db), read_only=True)
    try:
        return {t: con.execute(f'select * from "{t}" order by all').fetchall() for t in BASE_TABLES}
    finally:
        con.close()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_reload_keeps_user_tables_and_views(run, tmp_path):
    db = tmp_path / "kb.duckdb"
    assert run("load", DATA, "--db", db).exit_code == 0
    con = duckdb.connect(str(db))
    con.execute("create table my_notes as select 'remember the juicer' as note")
    con.execute("create view my_motions as select motion, count(*) n from units group by motion")
    con.close()
    assert run("derive", "--db", db).exit_code == 0
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select note from my_notes").fetchall() == [("remember the juicer",)]
    assert con.execute("select sum(n) from my_motions").fetchall() == [(20,)]  # the sample's 20 units
    tables = {name for (name,) in con.execute("select table_name from information_schema.tables").fetchall()}
    con.close()
    # What derive stored went with the old knowledge base: plan asks for derive again.
    assert "depth" not in tables and "derivation" not in tables and "choice" not in tables
    planned = run("plan", "tea", "--db", db)
    assert planned.exit_code == 1 and "run 'foonkb derive" in planned.output


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_user_view_named_like_a_foonkb_table_is_one_line_and_changes_nothing(run, tmp_path):
    db = tmp_path / "kb.duckdb"
    assert run("load", DATA, "--db", db).exit_code == 0
    con = duckdb.connect(str(db))
    con.execute("create schema keep")
    con.execute("create table keep.units as from units")
    con.execute("drop table goals")
    con.execute("create view goals as select * from keep.units")
    con.close()
    before = db.read_bytes()
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 1
    assert result.output == (
        "foonkb: the database has a view named 'goals', which foonkb keeps as a table; "
        "rename it, or load into another file\n"
    )
    assert db.read_bytes() == before


def split_sample(tmp_path: Path) -> tuple[Path, Path]:
    """The bundled corpus in two folders: side files and two recipes, then three recipes with a
    kitchen of their own (which one load of both folders would not take: the first one's wins)."""
    first, second = tmp_path / "a", tmp_path / "b"
    shutil.copytree(DATA, first)
    second.mkdir()
    recipes = sorted((first / "recipes").iterdir())
    for recipe in recipes[2:]:
        shutil.move(str(recipe), second / recipe.name)
    (second / "kitchen.json").write_text('[{"label": "juicer", "states": [], "ingredients": [], "container": null}]\n')
    return first, second


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_append_equals_one_load_of_all_files(run, tmp_path):
    first, second = split_sample(tmp_path)
    together, appended = tmp_path / "together.duckdb", tmp_path / "appended.duckdb"
    assert run("load", first, second, "--db", together).exit_code == 0
    assert run("load", first, "--db", appended).exit_code == 0
    result = run("load", second, "--db", appended, "--append")
    assert result.exit_code == 0, result.output
    assert "from 5 file(s) (3 added)" in result.output
    assert tables_of(appended) == tables_of(together)
    assert len(tables_of(together)["units"]) == 20


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_append_of_the_lab_files_with_skipped_blocks_equals_one_load(run, tmp_path):
    need_shared()
    files = sorted((FOON / "foon-111").iterdir())
    first, second = tmp_path / "first", tmp_path / "second"
    first.mkdir()
    second.mkdir()
    for index, path in enumerate(files):
        (first if index < 60 else second).joinpath(path.name).symlink_to(path)
    together, appended = tmp_path / "together.duckdb", tmp_path / "appended.duckdb"
    assert run("load", first, second, "--db", together, "--skip-bad-blocks").exit_code == 0
    assert run("load", first, "--db", appended, "--skip-bad-blocks").exit_code == 0
    assert run("load", second, "--db", appended, "--append", "--skip-bad-blocks").exit_code == 0
    tables = tables_of(together)
    assert tables_of(appended) == tables
    kinds = [row[2] for row in tables["load_warnings"]]
    assert len(tables["sources"]) == 111
    assert (kinds.count("skipped block"), kinds.count("note")) == (1, 5)


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_appending_every_form_in_turn_equals_one_load(run, tmp_path):
    """Text subgraphs (two skipped blocks), then JSON subgraphs (no in-motion flags), then the
    lab form (flags, times, urls): the stored sources are staged again by SQL at each append."""
    need_shared()
    folders = [FOON / "subgraphs" / "txt", FOON / "subgraphs" / "json", FOON / "foon-111"]
    together, appended = tmp_path / "together.duckdb", tmp_path / "appended.duckdb"
    assert run("load", *folders, "--db", together, "--skip-bad-blocks").exit_code == 0
    assert run("load", folders[0], "--db", appended, "--skip-bad-blocks").exit_code == 0
    for folder in folders[1:]:
        result = run("load", folder, "--db", appended, "--append", "--skip-bad-blocks")
        assert result.exit_code == 0, result.output
    tables = tables_of(together)
    assert tables_of(appended) == tables
    assert {form for (_, _, form, _, _) in tables["sources"]} == {"text", "json"}
    assert any(row[4] is not None for row in tables["unit_written"])  # the lab form's flags came through
    assert sum(1 for row in tables["load_warnings"] if row[2] == "skipped block") == 3


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_append_after_derive_asks_for_derive_again(run, tmp_path):
    first, second = split_sample(tmp_path)
    db = tmp_path / "kb.duckdb"
    assert run("load", first, "--db", db).exit_code == 0
    assert run("derive", "--db", db).exit_code == 0
    assert run("load", second, "--db", db, "--append").exit_code == 0
    planned = run("plan", "tea", "--db", db)
    assert planned.exit_code == 1 and "not derived for planning" in planned.output
    assert run("derive", "--db", db).exit_code == 0
    assert run("plan", "tea", "--db", db).exit_code == 0


def test_append_to_nothing_is_one_line(run, tmp_path):
    result = run("load", DATA, "--db", tmp_path / "absent.duckdb", "--append")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert "no such database" in result.output
    assert not (tmp_path / "absent.duckdb").exists()


def duckdb_cli() -> Path:
    """The real DuckDB CLI of the PyPI package duckdb-cli (a dependency of foonkb), beside this Python."""
    path = Path(sys.executable).parent / "duckdb"
    assert path.is_file(), "foonkb installs duckdb-cli: pip install -e ."
    return path


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_duckdb_1x_cli_reads_a_derived_knowledge_base(run, tmp_path):
    db = tmp_path / "kb.duckdb"
    assert run("load", DATA, "--db", db).exit_code == 0
    assert run("derive", "--db", db).exit_code == 0
    version = subprocess.run([duckdb_cli(), "--version"], capture_output=True, text=True, check=True).stdout
    assert version.startswith("v1."), version
    out = subprocess.run(
        [duckdb_cli(), "-readonly", "-csv", str(db), "-c",
         "select g.label, d.rounds from goals g join depth d using (object_id) order by g.label"],
        capture_output=True, text=True,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines()[0] == "label,rounds"
    assert "tea,3" in out.stdout.splitlines()
    con = duckdb.connect(str(db), read_only=True)
    from foonkb.runtime.database import storage_version

    assert storage_version(con) == STORAGE_VERSION + "+"
    con.close()


def test_a_file_made_by_plain_duckdb_2_is_what_the_1x_cli_refuses(tmp_path):
    """The reason for the storage version: without it, DuckDB 2 writes a file 1.x cannot read."""
    plain = tmp_path / "plain.duckdb"
    con = duckdb.connect(str(plain))
    con.execute("create table t as select 1 as x")
    con.close()
    out = subprocess.run([duckdb_cli(), "-readonly", str(plain), "-c", "select * from t"], capture_output=True, text=True)
    assert out.returncode != 0


# A 0-byte file (what a load killed as it made the file leaves) is made anew instead, when no
# process holds it (issue 45: tests/test_stale_leftovers.py).
@pytest.mark.parametrize("bad", ["not a database", "\0"])
def test_loading_into_a_file_that_is_not_duckdb_is_one_line(run, tmp_path, bad):
    db = tmp_path / "kb.duckdb"
    db.write_text(bad)
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert db.read_text() == bad


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_commands_in_one_process_close_what_they_open(run, tmp_path):
    """A notebook or a test runs commands in one process: a connection left open by plan would
    make the next derive fail to open the file."""
    first, second = split_sample(tmp_path)
    db = tmp_path / "kb.duckdb"
    assert run("load", first, "--db", db).exit_code == 0
    assert run("derive", "--db", db).exit_code == 0
    assert run("plan", "tea", "--db", db).exit_code == 1  # tea is in the second folder
    assert run("stats", "--db", db).exit_code == 0
    assert run("load", second, "--db", db, "--append").exit_code == 0
    assert run("derive", "--db", db).exit_code == 0
    assert run("plan", "tea", "--db", db).exit_code == 0
