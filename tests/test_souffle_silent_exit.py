"""A "souffle" that exits 0 without writing the program's outputs is an error, in one line naming
what the user gave (issue 45, item 12).

Soufflé writes every ``.output`` relation's file, an empty relation's too. One that exited 0 and
wrote none (a FOONKB_SOUFFLE that is no Soufflé) was a success with ``-F``/``-D`` (an empty
``out/``), and with ``--db`` an error naming a private temp path
(``/tmp/foonkb-souffle-.../out/n.csv: cannot open fact file``).

The "souffle" here is ``true``: it writes nothing at all, so no Soufflé output is faked; the tests
assert only foonkb's report of a run that wrote nothing.
"""

from __future__ import annotations

import shutil

import duckdb
import pytest

TRUE = shutil.which("true")
pytestmark = pytest.mark.skipif(TRUE is None, reason="no `true` program on PATH")

REACH = """.decl edge(x: number, y: number)
.input edge
.decl path(x: number, y: number)
path(x, y) :- edge(x, y).
path(x, z) :- path(x, y), edge(y, z).
.output path
"""

ON_THE_KB = """.decl unit_input(unit_id: number, position: number, object_id: number)
.input unit_input
.decl used(u: number)
used(u) :- unit_input(u, _, _).
.output used
"""


def said(program: str, files: str) -> str:
    return f"foonkb: {program}: souffle ({TRUE}) exited 0 without writing {files}, which the program's .output asks for; nothing was written\n"


@pytest.fixture(autouse=True)
def not_souffle(monkeypatch):
    monkeypatch.setenv("FOONKB_SOUFFLE", TRUE)


def test_files_mode_is_an_error_and_writes_nothing(run, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "reach.dl").write_text(REACH)
    (tmp_path / "facts").mkdir()
    (tmp_path / "facts" / "edge.facts").write_text("1\t2\n2\t3\n")
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "notes.txt").write_text("mine\n")
    result = run("datalog", "reach.dl", "-F", "facts", "-D", "out", "--engine", "souffle")
    assert (result.exit_code, result.output) == (1, said("reach.dl", "path.csv"))
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["notes.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["facts", "out", "reach.dl"]  # no staging left


def test_db_mode_names_the_program_not_a_temp_path(run, tmp_path, sample_derived_db, monkeypatch):
    monkeypatch.chdir(tmp_path)
    shutil.copy(sample_derived_db, tmp_path / "kb.duckdb")
    (tmp_path / "used.dl").write_text(ON_THE_KB)
    result = run("datalog", "used.dl", "--db", "kb.duckdb", "--engine", "souffle")
    assert (result.exit_code, result.output) == (1, said("used.dl", "used.csv"))
    con = duckdb.connect(str(tmp_path / "kb.duckdb"), read_only=True)
    assert "used" not in {name for (name,) in con.execute("select table_name from information_schema.tables").fetchall()}
    con.close()


def test_derive_says_so_and_keeps_the_derivation(run, tmp_path, sample_derived_db):
    from foonkb.derive.derive import rules_path

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    before = db.read_bytes()
    result = run("derive", "--db", db, "--engine", "souffle")
    files = "bare_tool.csv, blocked.csv, depth.csv, feasible.csv, missing.csv, produces.csv, reachable.csv, required.csv, stood_for.csv, unit_depth.csv"
    assert result.exit_code == 1
    assert result.output.splitlines()[-1] + "\n" == said(str(rules_path()), files)
    assert db.read_bytes() == before


def test_a_program_given_as_text_is_named_as_the_api_names_it(sample_derived_db, tmp_path):
    import foonkb

    shutil.copy(sample_derived_db, tmp_path / "kb.duckdb")
    with foonkb.connect(tmp_path / "kb.duckdb") as kb, pytest.raises(foonkb.FoonkbError) as raised:
        kb.datalog(ON_THE_KB, engine="souffle")
    assert str(raised.value) == said("<program>", "used.csv").removeprefix("foonkb: ").rstrip("\n")
