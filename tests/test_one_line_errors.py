"""Errors are one line naming the right file and line: nested JSON, devices, foreign files, special
files and link loops, huge bad lines, Datalog runtime errors.

From the hostile rounds of issues 11 and 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import os
import shutil

import duckdb
import pytest
from conftest import DATA, kitchen_folder

# ---- 8. tracebacks left ------------------------------------------------------------------------------

def test_json_nested_too_deeply_is_one_line(run, tmp_path, sample_derived_db):
    deep = "[" * 5000 + "]" * 5000
    folder = kitchen_folder(tmp_path)
    (folder / "kitchen.json").write_text(deep)
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1
    assert result.output == f"foonkb: {folder / 'kitchen.json'}: JSON nested too deeply (FOON objects are at most a few levels deep)\n"
    goal = '{"label": ' * 5000 + '"x"' + "}" * 5000
    planned = run("plan", goal, "--db", sample_derived_db)
    assert planned.exit_code == 1 and planned.output.count("\n") == 1 and "nested too deeply" in planned.output


def test_loading_a_device_is_one_line(run, tmp_path):
    result = run("load", "/dev/zero", "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1
    assert result.output == "foonkb: /dev/zero: not a regular file (a device or a pipe); give a file\n"


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(
    "setup, problem",
    [
        ("drop table units; create view units as select 1 as unit_id", "'units' is a view, not foonkb's table"),
        ("drop table units; create table units (x integer)", "'units' has columns x INTEGER, not foonkb's"),
    ],
)
def test_a_foreign_file_is_one_line_for_every_command(run, sample_derived_db, tmp_path, setup, problem):
    db = tmp_path / "foreign.duckdb"
    shutil.copy(sample_derived_db, db)
    con = duckdb.connect(str(db))
    for statement in setup.split(";"):
        con.execute(statement)
    con.close()
    for command in (["plan", "tea"], ["derive"], ["stats"], ["sql", "select 1"], ["facts", "--out", str(tmp_path / "f")]):
        result = run(*command, "--db", db)
        assert result.exit_code == 1 and result.output.count("\n") == 1, (command, result.output)
        assert problem in result.output, (command, result.output)


# ---- 9. errors that point to the wrong line -----------------------------------------------------------

@pytest.mark.parametrize("separator", ["\u2028", "\u0085", "\x0c", "\u2029"])
def test_line_numbers_count_newlines_only(run, tmp_path, separator):
    # Trailing, the separator is white space a name loses; the error after it names its own line.
    foon = f"//\nO\twater\nS\tcold{separator}\nM\tboil\nO\twater\nS\thot\n//\nX\tbad tag\n"
    folder = kitchen_folder(tmp_path, foon=foon)
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.output == f"foonkb: {folder / 'FOON.txt'}:8: unknown line tag 'X' (expected O, S, M, // or #)\n"
    # Inside a name it is refused, on its own line.
    (folder / "FOON.txt").write_text(foon.replace(f"cold{separator}", f"co{separator}ld"))
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.output.startswith(f"foonkb: {folder / 'FOON.txt'}:3: state "), result.output
    assert f"holds U+{ord(separator):04X}" in result.output


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_huge_bad_line_is_not_echoed_whole(run, tmp_path):
    foon = "//\nO\twater\nS\tcold\nM\tboil\nO\twater\nS\thot\n//\n" + "Q" * 10_000_000 + "\n"
    folder = kitchen_folder(tmp_path, foon=foon)
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and len(result.output) < 300
    assert result.output.startswith(f"foonkb: {folder / 'FOON.txt'}:8: unknown line tag 'QQQQ")


# ---- 11. messages -------------------------------------------------------------------------------------

def test_a_datalog_runtime_error_names_the_rule_line_without_duckdbs_sql_advice(run, tmp_path):
    (tmp_path / "div.dl").write_text(".decl a(x:number)\na(1).\n.decl b(x:number)\nb(x / 0) :- a(x).\n.output b\n")
    result = run("datalog", tmp_path / "div.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'div.dl'}:4: evaluating {{b}} failed in DuckDB: ")
    assert "Division by zero" in result.output and "TRY(" not in result.output


# ---- 7. outputs -----------------------------------------------------------------------------------------

def test_special_files_and_link_loops_are_one_line_for_every_command(run, sample_db, tmp_path):
    (tmp_path / "loop1").symlink_to(tmp_path / "loop2")
    (tmp_path / "loop2").symlink_to(tmp_path / "loop1")
    os.mkfifo(tmp_path / "fifo")
    for query_file, words in (("/dev/zero", "not a regular file"), (tmp_path / "fifo", "not a regular file"),
                              (tmp_path / "loop1", "Too many levels of symbolic links")):
        result = run("sql", "--file", query_file, "--db", sample_db)
        assert result.exit_code == 1 and result.output.count("\n") == 1 and words in result.output, result.output
    for command in (["load", tmp_path / "loop1", "--db", tmp_path / "kb.duckdb"],
                    ["datalog", tmp_path / "loop1", "-F", tmp_path, "-D", tmp_path / "out"]):
        result = run(*command)
        assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
        assert "a loop of symbolic links" in result.output or "Too many levels of symbolic links" in result.output
    assert not (tmp_path / "kb.duckdb").exists() and not (tmp_path / "out").exists()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_json_names_what_it_found_in_json_words(run, tmp_path):
    folder = tmp_path / "kb"
    folder.mkdir()
    (folder / "tea.txt").write_text((DATA / "recipes" / "tea.txt").read_text())
    (folder / "kitchen.json").write_text('[\n [{"label": "water"}]\n]\n')
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.output == f"foonkb: {folder / 'kitchen.json'}:2: expected an object with a label, found a list\n"
    (folder / "kitchen.json").write_text('[{"label": "wat\\udc80er", "states": []}]\n')
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and result.output.startswith(f"foonkb: {folder / 'kitchen.json'}:1: label ")
    assert "a lone surrogate" in result.output and not (tmp_path / "kb.duckdb").exists()
