"""`foonkb sql`: without --write a sandbox, --write scripts all or nothing, parameters, scripts from
standard input, parse errors at their line, JSON output that stays JSON.

From the hostile rounds of issues 11 and 22 and issue 25: each test failed on the code before its fix.
"""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import duckdb
import pytest


def folder_digest(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` (but the hypothesis cache) with the hash of its bytes."""
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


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


# ---- 1. sql without --write is a sandbox --------------------------------------------------------

@pytest.mark.parametrize("query", ESCAPES)
def test_sql_without_write_changes_nothing_anywhere(run, kb_folder, query, monkeypatch):
    monkeypatch.chdir(kb_folder)
    before = folder_digest(kb_folder)
    result = run("sql", query, "--db", "kb.duckdb")
    assert result.exit_code == 1
    assert result.output.startswith("foonkb: query: ") and result.output.count("\n") == 1
    assert folder_digest(kb_folder) == before


def test_reading_a_parquet_file_needs_write_and_says_so(run, kb_folder, tmp_path):
    duckdb.sql(f"copy (select 1 as a) to '{tmp_path / 'x.parquet'}'")
    refused = run("sql", f"select * from read_parquet('{tmp_path / 'x.parquet'}')", "--db", kb_folder / "kb.duckdb")
    assert refused.exit_code == 1 and refused.output.endswith("give --write to allow it\n")
    allowed = run("sql", f"select * from read_parquet('{tmp_path / 'x.parquet'}')", "--db", kb_folder / "kb.duckdb", "--write", "-f", "csv")
    assert allowed.exit_code == 0 and allowed.stdout == "a\n1\n"


def test_a_write_script_that_fails_half_way_leaves_nothing(run, kb_folder, tmp_path):
    script = tmp_path / "half.sql"
    script.write_text("create table my_notes (note varchar);\ninsert into my_notes values ('kept?');\nselect * from no_such_table;\n")
    result = run("sql", "--file", script, "--db", kb_folder / "kb.duckdb", "--write")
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


# ---- 1. the sandbox -------------------------------------------------------------------------------

def test_read_only_sql_cannot_reach_files_through_the_databases_temp_folder(run, sample_db, tmp_path):
    db = tmp_path / "u.duckdb"
    shutil.copy(sample_db, db)
    secret = tmp_path / "secret"
    secret.mkdir()
    (secret / "passwd").write_text("root:x:0:0\n")
    (tmp_path / "u.duckdb.tmp").symlink_to(secret)  # DB.tmp, DuckDB's default temp folder, a link anywhere
    read = run("sql", f"select content from read_text('{tmp_path}/u.duckdb.tmp/passwd')", "--db", db)
    assert read.exit_code == 1 and "root:x" not in read.output and "Permission Error" in read.output
    write = run("sql", f"copy (select 1) to '{tmp_path}/u.duckdb.tmp/x.csv'", "--db", db)
    assert write.exit_code == 1 and sorted(p.name for p in secret.iterdir()) == ["passwd"]


def test_a_parameter_nested_too_deeply_is_one_line(run, sample_db):
    result = run("sql", "select $v", "--db", sample_db, "--param", "v=" + "[" * 50_000 + "]" * 50_000)
    assert result.exit_code == 1 and result.output == "foonkb: --param v: the value is nested too deeply\n"


# ---- 2. --write scripts are all or nothing ----------------------------------------------------------

@pytest.mark.parametrize("word", ["commit", "rollback", "abort", "begin transaction"])
def test_a_write_script_with_a_transaction_statement_is_refused_before_it_runs(run, sample_derived_db, tmp_path, word):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    before = db.read_bytes()
    script = f"delete from unit_inputs where unit_id = 0; {word}; select * from nope"
    result = run("sql", script, "--db", db, "--write")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert "BEGIN, COMMIT, ROLLBACK and ABORT are refused with --write" in result.output
    assert db.read_bytes() == before
    assert run("plan", "tea", "--db", db).exit_code == 0  # still derived from the tables it has


# ---- 7. outputs -----------------------------------------------------------------------------------------

@pytest.mark.parametrize("query", ["select ?", "select $1"])
def test_a_positional_parameter_says_how_to_name_it(run, sample_db, query):
    result = run("sql", query, "--db", sample_db)
    assert result.exit_code == 1
    assert result.output == (
        "foonkb: query: positional parameters (? or $1) cannot be given on the command line; "
        "name them ($goal) and give --param goal=VALUE\n"
    )


# ---- 5. big programs --------------------------------------------------------------------------------

def test_sql_parse_errors_name_the_line_of_the_script(run, sample_db, tmp_path):
    (tmp_path / "bad.sql").write_text("select 1;\n\nselect frm where;\n")
    result = run("sql", "--file", tmp_path / "bad.sql", "--db", sample_db)
    assert result.exit_code == 1 and result.output.startswith(f"foonkb: {tmp_path / 'bad.sql'}:3: Parser Error: ")


def test_sql_reads_a_script_from_standard_input(sample_db):
    from click.testing import CliRunner

    from foonkb.cli import main

    runner = CliRunner()
    result = runner.invoke(main, ["sql", "--file", "-", "--db", str(sample_db), "--format", "csv"],
                           input="select count(*) as n\nfrom units;\n")
    con = duckdb.connect(str(sample_db), read_only=True)
    (count,) = con.execute("select count(*) from units").fetchone()
    con.close()
    assert result.exit_code == 0 and result.output == f"n\n{count}\n"
    twice = runner.invoke(main, ["sql", "--file", "-", "--file", "-", "--db", str(sample_db)], input="select 1")
    assert twice.exit_code == 2 and "can be read once" in twice.output


def test_sql_minus_f_is_format_as_everywhere_and_a_query_file_there_names_file(run, sample_db, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("sql", "select 1 as one", "--db", sample_db, "-f", "json")
    assert result.exit_code == 0 and json.loads(result.stdout) == [{"one": 1}]
    (tmp_path / "q.sql").write_text("select 2 as two")
    for given in ("q.sql", "queries/analytics/motion_frequency.sql", "-"):
        refused = run("sql", "--db", sample_db, "-f", given)
        assert refused.exit_code == 2
        assert f"'{given}' is a query file: -f is --format, as in every foonkb command; give the file with --file {given}" in refused.output
    assert json.loads(run("sql", "--file", "q.sql", "--db", sample_db, "-f", "json").stdout) == [{"two": 2}]
