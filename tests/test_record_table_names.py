"""A user's table named like foonkb's record tables, `derivation` and `datalog_outputs` (issue
45): refused in one line by every command that reads or writes them, not DuckDB's binder errors
from inside foonkb's queries. Each test failed before the fix."""

from __future__ import annotations

import shutil

import duckdb
import pytest

WHAT = {"derivation": "its record of what derive stored", "datalog_outputs": "its record of what datalog --db stored"}


def message(name: str, columns: str = "note VARCHAR", kind: str = "table") -> str:
    return (
        f"the {kind} {name!r} (columns {columns}) is not foonkb's, which keeps {WHAT[name]} under that name: "
        f"rename yours (alter {kind} {name} rename to my_{name})"
    )


@pytest.fixture
def kb(sample_derived_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    return db


@pytest.mark.parametrize("name", ["derivation", "datalog_outputs"])
def test_sql_write_refuses_a_script_that_makes_one_and_keeps_nothing_of_it(run, sample_db, tmp_path, name):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    result = run("sql", f"create table mine(x int); create table {name}(note varchar)", "--write", "--db", db)
    assert result.exit_code == 1
    assert result.output == f"foonkb: sql --write: {message(name)}; nothing of the script is kept\n"
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select count(*) from duckdb_tables() where table_name in ('mine', $name)", {"name": name}).fetchall() == [(0,)]
    con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_every_command_refuses_one_made_by_another_client_in_one_line(run, kb, tmp_path):
    con = duckdb.connect(str(kb))
    con.execute("drop table derivation")
    con.execute("create table derivation(note varchar)")
    con.close()
    program = tmp_path / "a.dl"
    program.write_text(".decl a(x:number)\na(1).\n.output a\n")
    from conftest import DATA

    for command, where in ((["derive"], "derive: "), (["plan", "tea"], f"{kb}: "), (["datalog", program], ""), (["load", DATA], "")):
        result = run(*command, "--db", kb)
        assert result.exit_code == 1, (command, result.output)
        assert result.output.splitlines()[-1] == f"foonkb: {where}{message('derivation')}", command
    # The way out the message gives works, in a script that changes nothing else of foonkb's.
    assert run("sql", "alter table derivation rename to my_derivation", "--write", "--db", kb).exit_code == 0
    assert run("derive", "--db", kb).exit_code == 0
    assert run("plan", "tea", "--db", kb).exit_code == 0


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_view_named_datalog_outputs_is_refused_by_datalog_and_load(run, kb, tmp_path):
    from conftest import DATA

    con = duckdb.connect(str(kb))
    con.execute("create view datalog_outputs as select 1 as relation")
    con.close()
    program = tmp_path / "a.dl"
    program.write_text(".decl a(x:number)\na(1).\n.output a\n")
    expected = f"foonkb: {message('datalog_outputs', 'relation INTEGER', 'view')}"
    for command in (["datalog", program], ["load", DATA]):
        result = run(*command, "--db", kb)
        assert result.exit_code == 1 and result.output.splitlines()[-1] == expected, result.output


def test_the_api_refuses_it_as_a_foonkb_error(kb):
    import foonkb
    from foonkb.runtime.errors import FoonkbError

    with foonkb.connect(kb) as notebook:
        notebook.con.execute("drop table derivation")
        notebook.con.execute("create table derivation(note varchar)")
        with pytest.raises(FoonkbError) as raised:
            notebook.plan("tea")
        assert str(raised.value) == f"{kb}: {message('derivation')}"
