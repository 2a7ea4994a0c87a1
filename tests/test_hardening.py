"""Under bad input, faults and misuse: nothing is lost, nothing is faked, every error is one line.

Grouped by the classes of issue 11; each test fails on the code before its fix.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import duckdb
import pytest
from conftest import DATA, FOON, need_shared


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


# ---- shared helpers for faults ------------------------------------------------------------------

FOONKB = Path(sys.executable).parent / "foonkb"


@pytest.fixture
def small_disk(tmp_path):
    """A 256 KiB tmpfs: a real full disk. Needs the right to mount (root, as CI runs)."""
    mount = tmp_path / "disk"
    mount.mkdir()
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(mount)], capture_output=True, text=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here ({done.stderr.strip() or 'not permitted'}): needs root")
    yield mount
    subprocess.run(["umount", str(mount)], check=False)


def fill(disk: Path, leave: int) -> None:
    """Fill ``disk`` until only about ``leave`` bytes are free."""
    free = shutil.disk_usage(disk).free
    (disk / "filler").write_bytes(b"\0" * max(0, free - leave))


def interrupt_after(seconds: float, *args: str, cwd: Path | None = None) -> tuple[int, str, float]:
    """Run foonkb, send it SIGINT after ``seconds``; its exit status, stderr and how long it took to stop."""
    process = subprocess.Popen([str(FOONKB), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
    time.sleep(seconds)
    sent = time.perf_counter()
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    return process.returncode, err, time.perf_counter() - sent


FOREVER = "n(0).\nn(x + 1) :- n(x).\n.decl n(x:number)\n.output n\n"


# ---- 2. faults at commit --------------------------------------------------------------------------


def test_a_failing_commit_is_one_line_and_leaves_the_old_knowledge_base(run, sample_db, tmp_path, monkeypatch):
    from foonkb import database

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    before = db.read_bytes()

    def full_disk(con):
        raise duckdb.IOException("Could not write file \"kb.duckdb.wal\": No space left on device")

    monkeypatch.setattr(database, "_execute_commit", full_disk)
    result = run("load", DATA, "--db", db, "--goals", DATA / "kitchen.json")
    assert result.exit_code == 1
    assert result.output == f"foonkb: {db}: Could not write file \"kb.duckdb.wal\": No space left on device\n"
    assert db.read_bytes() == before


def test_ctrl_c_during_the_commit_is_reported_as_committed(run, sample_db, tmp_path, monkeypatch):
    from foonkb import database

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    real = database._execute_commit

    def interrupted_commit(con):
        os.kill(os.getpid(), signal.SIGINT)  # arrives while the commit runs
        real(con)

    monkeypatch.setattr(database, "_execute_commit", interrupted_commit)
    result = run("derive", "--db", db)
    assert result.exit_code == 0
    assert "foonkb: Ctrl-C came during the commit, which completed: the changes are saved" in result.output
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select count(*) from depth").fetchall()[0][0] > 0  # what it says is on disk
    con.close()


def test_loading_onto_a_full_disk_is_one_line_and_keeps_the_old_knowledge_base(run, small_disk):
    need_shared()
    db = small_disk / "kb.duckdb"
    assert run("load", DATA, "--db", db).exit_code == 0  # the sample fits
    before = db.read_bytes()
    result = run("load", FOON / "universal", "--db", db)  # the universal FOON does not
    assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
    assert "No space left on device" in result.output or "disk" in result.output.lower(), result.output
    assert db.read_bytes() == before
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select count(*) from units").fetchall() == [(20,)]
    con.close()


def test_ctrl_c_during_a_long_query_is_one_line(sample_db):
    status, err, took = interrupt_after(2, "sql", "select count(*) from range(1000000000000) a", "--db", str(sample_db))
    assert (status, err) == (130, "foonkb: interrupted (Ctrl-C); nothing was committed\n")
    assert took < 1


# ---- 3. a Datalog program that never ends -----------------------------------------------------------


def test_a_program_that_never_ends_stops_on_ctrl_c_within_a_second(tmp_path):
    (tmp_path / "forever.dl").write_text(FOREVER)
    status, err, took = interrupt_after(2, "datalog", "forever.dl", "-F", ".", "-D", "out", cwd=tmp_path)
    assert (status, err) == (130, "foonkb: interrupted (Ctrl-C); nothing was committed\n")
    assert took < 1
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("one_query", [True, False])
def test_a_program_that_never_ends_stops_at_its_time_limit(tmp_path, one_query):
    from foonkb.datalog import DatalogError, Evaluator, compile_file

    (tmp_path / "forever.dl").write_text(FOREVER)
    evaluator = Evaluator(compile_file(tmp_path / "forever.dl"), recursive_query=one_query, time_limit=0.5)
    started = time.perf_counter()
    with pytest.raises(DatalogError, match="stopped at the time limit of 0.5 s: the program may never terminate"):
        evaluator.run()
    assert time.perf_counter() - started < 3


def test_datalog_and_derive_take_a_time_limit(run, tmp_path, sample_db):
    (tmp_path / "forever.dl").write_text(FOREVER)
    result = run("datalog", tmp_path / "forever.dl", "-F", tmp_path, "-D", tmp_path / "out", "--time-limit", "0.5")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert "stopped at the time limit of 0.5 s" in result.output
    assert run("derive", "--db", sample_db, "--time-limit", "0").output.startswith("foonkb: --time-limit: ")


# ---- 4. outputs that destroy inputs or lie about what they wrote --------------------------------------


def test_plan_refuses_to_write_over_its_knowledge_base(run, kb_folder):
    db = kb_folder / "kb.duckdb"
    before = db.read_bytes()
    result = run("plan", "tea", "--db", db, "-o", db)
    assert result.exit_code == 1 and result.output.count("\n") == 2  # the summary, then the refusal
    assert "an input of this command; writing there would destroy it" in result.output
    assert db.read_bytes() == before


def test_plan_all_names_files_uniquely_and_counts_what_is_on_disk(run, tmp_path):
    """Two goals labelled soup (hot and cold), both makeable: two files, not one written twice."""
    folder = tmp_path / "kb"
    folder.mkdir()
    (folder / "FOON.txt").write_text(
        "//\nO\twater\nS\tcold\nM\tboil\nO\tsoup\nS\thot\n//\n"
        "O\twater\nS\tcold\nM\tstir\nO\tsoup\nS\tcold\n//\n"
    )
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    soups = [{"label": "soup", "states": [state], "ingredients": [], "container": None} for state in ("hot", "cold")]
    (folder / "kitchen.json").write_text(json.dumps([water]))
    (folder / "goal_nodes.json").write_text(json.dumps(soups))
    db = tmp_path / "kb.duckdb"
    assert run("load", folder, "--db", db).exit_code == 0
    assert run("derive", "--db", db).exit_code == 0
    result = run("plan", "--all", "--db", db, "-s", "idfs", "-o", tmp_path / "plans")
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in (tmp_path / "plans").iterdir())
    assert len(files) == 2 and files[0] != files[1] and all(f.startswith("soup-") for f in files)
    assert result.output.endswith(f"wrote 2 file(s) to {tmp_path / 'plans'}/\n")
    motions = sorted((tmp_path / "plans" / f).read_text().split("M\t")[1].split("\n")[0] for f in files)
    assert motions == ["boil", "stir"]


@pytest.mark.parametrize(
    "command",
    [
        ["facts", "--db", "{db}", "--out", "{disk}/out"],
        ["report", "--db", "{db}", "-o", "{disk}/out"],
        ["plan", "--all", "--db", "{db}", "-o", "{disk}/out"],
        ["datalog", "{rules}", "-F", "{facts}", "-D", "{disk}/out"],
    ],
)
def test_a_full_disk_leaves_no_partial_output(run, universal_derived_db, small_disk, tmp_path, command):
    from foonkb.derive import rules_path

    facts = tmp_path / "facts"
    assert run("facts", "--db", universal_derived_db, "--out", facts).exit_code == 0
    (small_disk / "out").mkdir()
    (small_disk / "out" / "notes.txt").write_text("mine\n")  # a file of the user's in the folder
    fill(small_disk, leave=16 * 1024)
    values = {"db": universal_derived_db, "disk": small_disk, "rules": rules_path(), "facts": facts}
    result = run(*[part.format(**values) for part in command])
    assert result.exit_code == 1, result.output
    assert result.output.splitlines()[-1].startswith("foonkb: ") and "No space left on device" in result.output
    assert sorted(p.name for p in small_disk.iterdir()) == ["filler", "out"]  # no staging folder left
    assert sorted(p.name for p in (small_disk / "out").iterdir()) == ["notes.txt"]
