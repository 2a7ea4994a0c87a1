"""Under bad input, faults and misuse: nothing is lost, nothing is faked, every error is one line.

Grouped by the classes of issue 11; each test fails on the code before its fix.
"""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import duckdb
import pytest
from conftest import DATA


def folder_digest(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` (but the hypothesis cache) with the hash of its bytes."""
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.fixture
def kb_folder(tmp_path, sample_derived_db) -> Path:
    """A folder holding a derived knowledge base and another database beside it."""
    shutil.copy(sample_derived_db, tmp_path / "kb.duckdb")
    con = duckdb.connect(str(tmp_path / "other.duckdb"))
    con.execute("create table precious as select 42 as answer")
    con.close()
    return tmp_path


# ---- 1. sql without --write is a sandbox --------------------------------------------------------

ESCAPES = [
    "attach 'other.duckdb' as other (read_write)",
    "copy (select 1) to 'other.duckdb'",
    "copy units to 'units.csv'",
    "export database 'exported'",
    "install json",
    "load 'other.duckdb'",
    "select * from read_csv('other.duckdb')",
    "set enable_external_access = true",
]


@pytest.mark.parametrize("query", ESCAPES)
def test_sql_without_write_changes_nothing_anywhere(run, kb_folder, query, monkeypatch):
    monkeypatch.chdir(kb_folder)
    before = folder_digest(kb_folder)
    result = run("sql", query, "--db", "kb.duckdb")
    assert result.exit_code == 1
    assert result.output.startswith("foonkb: query: ") and result.output.count("\n") == 1
    assert folder_digest(kb_folder) == before


def test_a_write_script_that_fails_half_way_leaves_nothing(run, kb_folder, tmp_path):
    script = tmp_path / "half.sql"
    script.write_text("create table my_notes (note varchar);\ninsert into my_notes values ('kept?');\nselect * from no_such_table;\n")
    result = run("sql", "-f", script, "--db", kb_folder / "kb.duckdb", "--write")
    assert result.exit_code == 1 and "no_such_table" in result.output
    con = duckdb.connect(str(kb_folder / "kb.duckdb"), read_only=True)
    tables = {name for (name,) in con.execute("select table_name from information_schema.tables").fetchall()}
    con.close()
    assert "my_notes" not in tables


def test_a_write_script_that_succeeds_is_kept(run, kb_folder):
    result = run("sql", "create table my_notes as select 'kept' as note", "--db", kb_folder / "kb.duckdb", "--write")
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(kb_folder / "kb.duckdb"), read_only=True)
    assert con.execute("select note from my_notes").fetchall() == [("kept",)]
    con.close()


# ---- 8. tracebacks left: JSON output of UUIDs and NaN --------------------------------------------


def test_sql_json_holds_uuids_and_non_finite_numbers_as_valid_json(run, sample_db):
    result = run(
        "sql",
        "select '00000000-0000-0000-0000-000000000001'::uuid as id, 'nan'::double as nan, 'inf'::double as inf, 1.5 as x",
        "--db", sample_db, "--format", "json",
    )
    assert result.exit_code == 0, result.output
    assert json.loads(result.output) == [
        {"id": "00000000-0000-0000-0000-000000000001", "nan": None, "inf": None, "x": 1.5}
    ]
    assert "NaN" not in result.output and "Infinity" not in result.output
