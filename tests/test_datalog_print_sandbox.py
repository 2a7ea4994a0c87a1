"""`datalog --db --print` is read-only as `sql` is (issue 45): a view of the user's that calls
read_text reached any file, since the query sandbox was not applied. The first test failed before
the fix (it printed the file's text)."""

from __future__ import annotations

import shutil

import duckdb
import pytest
from conftest import ENGINES

PROGRAM = ".decl secret(x:symbol)\n.input secret\n.decl out(x:symbol)\nout(x) :- secret(x).\n.output out\n"


@pytest.fixture
def kb(sample_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    (tmp_path / "secret.txt").write_text("top secret")
    con = duckdb.connect(str(db))
    con.execute(f"create view secret as select content as x from read_text('{tmp_path / 'secret.txt'}')")
    con.close()
    (tmp_path / "secret.dl").write_text(PROGRAM)
    return db


@pytest.mark.parametrize("engine", ENGINES)
def test_print_reaches_no_file_through_a_users_view(run, kb, tmp_path, engine):
    program = tmp_path / "secret.dl"
    result = run("datalog", program, "--db", kb, "--print", "--engine", engine)
    assert result.exit_code == 1 and "top secret" not in result.output
    assert result.output == (
        f"foonkb: {program}: Permission Error: Cannot access file \"{tmp_path / 'secret.txt'}\" - file system "
        "operations are disabled by configuration; with --print, datalog reads no file (a view of yours calling "
        "read_text or read_csv, say): store the outputs without --print to allow it\n"
    )


@pytest.mark.parametrize("engine", ENGINES)
def test_print_still_prints_and_takes_a_memory_limit(run, kb, tmp_path, engine):
    program = tmp_path / "motions.dl"
    program.write_text(
        ".decl unit(unit_id:number, motion:symbol, n_inputs:number)\n.input unit\n"
        ".decl m(x:symbol)\nm(x) :- unit(_, x, _), x = \"boil\".\n.output m\n"
    )
    result = run("datalog", program, "--db", kb, "--print", "-f", "csv", "--memory-limit", "1GB", "--engine", engine)
    assert result.exit_code == 0, result.output
    assert result.output == "x\nboil\n"


def test_storing_the_outputs_still_reads_the_view_as_sql_write_would(run, kb, tmp_path):
    result = run("datalog", tmp_path / "secret.dl", "--db", kb)
    assert result.exit_code == 0, result.output
    assert run("sql", "select x from out", "--db", kb, "-f", "csv").output == "x\ntop secret\n"


def test_sql_still_locks_its_configuration(run, kb):
    result = run("sql", "set enable_external_access = true", "--db", kb)
    assert result.exit_code == 1 and "the configuration has been locked" in result.output


def test_the_sandbox_of_print_lets_foonkb_write_and_read_its_own_folder_only(tmp_path):
    """What the Soufflé engine does under --print (fact files out by COPY, outputs back by
    read_csv, in a folder under the allowed one), checked without the binary."""
    import tempfile

    from foonkb.query import sandbox

    con = duckdb.connect()
    allowed = tmp_path / "private"
    allowed.mkdir()
    sandbox(con, allowed=str(allowed), lock=False)
    with tempfile.TemporaryDirectory(prefix="foonkb-souffle-", dir=allowed) as work:
        con.execute(f"copy (select 2 as x) to '{work}/f.facts'")
        assert con.execute(f"select * from read_csv('{work}/f.facts')").fetchall() == [(2,)]
    with pytest.raises(duckdb.PermissionException):
        con.execute(f"copy (select 1) to '{tmp_path / 'outside.csv'}'")
    with pytest.raises(duckdb.Error, match="Cannot enable external access"):
        con.execute("set enable_external_access = true")
    con.execute("set threads = 1")  # not locked: the evaluation sets threads and memory
