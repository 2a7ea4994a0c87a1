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
from conftest import DATA, ENGINES, FOON, mounted_tmpfs, need_shared, signal_and_wait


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


# ---- shared helpers for faults ------------------------------------------------------------------

FOONKB = Path(sys.executable).parent / "foonkb"


@pytest.fixture
def small_disk(tmp_path):
    """A 256 KiB tmpfs: a real full disk."""
    with mounted_tmpfs(tmp_path / "disk", "size=256k") as mount:
        yield mount


def fill(disk: Path, leave: int) -> None:
    """Fill ``disk`` until only about ``leave`` bytes are free."""
    free = shutil.disk_usage(disk).free
    (disk / "filler").write_bytes(b"\0" * max(0, free - leave))


def interrupt_after(seconds: float, *args: str, cwd: Path | None = None) -> tuple[int, str, float]:
    """Run foonkb, send it SIGINT after ``seconds``; its exit status, stderr and how long it took to stop."""
    process = subprocess.Popen([str(FOONKB), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
    time.sleep(seconds)
    _, err, took = signal_and_wait(process, signal.SIGINT, 30)
    return process.returncode, err, took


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


# A signal that arrives as the commit returns: its handler runs at the next bytecode, which was
# before the commit was counted, so SIGTERM there made derive say nothing was committed (exit
# 143) while the derived tables were on disk.
SIGNAL_AT_COMMIT = """
import os, sys
from foonkb import database
real = database._execute_commit
def commit_then_signal(con):
    real(con)
    os.kill(os.getpid(), int(sys.argv[2]))
database._execute_commit = commit_then_signal
from foonkb.cli import main
main(["derive", "--db", sys.argv[1]])
"""


@pytest.mark.parametrize(("sent", "what"), [(signal.SIGTERM, "SIGTERM"), (signal.SIGINT, "Ctrl-C")])
def test_a_signal_as_the_commit_returns_is_reported_as_committed(sample_db, tmp_path, sent, what):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    done = subprocess.run([sys.executable, "-c", SIGNAL_AT_COMMIT, str(db), str(int(sent))], capture_output=True, text=True, check=False)
    assert (done.returncode, done.stderr.splitlines()[-1]) == (
        0, f"foonkb: {what} came during the commit, which completed: the changes are saved"
    )
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select count(*) from depth").fetchall()[0][0] > 0  # what it says is on disk
    con.close()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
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


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_ctrl_c_during_a_long_query_is_one_line(sample_db):
    status, err, took = interrupt_after(2, "sql", "select count(*) from range(1000000000000) a", "--db", str(sample_db))
    assert (status, err) == (130, "foonkb: interrupted (Ctrl-C); nothing was committed\n")
    assert took < 1


# A command whose DuckDB call does not return when interrupted (DuckDB 2.0.1 can wait for good in
# a recursive query that never ends, interrupted on two threads): here the main thread blocks the
# signals and sits in a C call that ignores them, as it sits in Executor::WaitForTask then. It
# made what a command makes for itself first (a private temp folder, a staged output folder), and
# with "committed" committed once. "busy": the main thread gets the Ctrl-C and then spends longer
# than the grace in Python (a slow clean-up), which must be left to finish.
STUCK = """
import ctypes, os, signal, sys, time
import duckdb
from foonkb import database, interrupts, termination
from foonkb.outputs import OutputFolder
termination.stop_on_sigterm()
con = interrupts.watch(duckdb.connect(sys.argv[1] + ".duckdb"))
folder = database.private_temp_folder("foonkb-stuck-")
staged = OutputFolder(sys.argv[1]).__enter__().staging
# What DuckDB 2.0.1 spills into DB.tmp, as it names it: this process's files, and (committed)
# another process's, which stays.
os.mkdir(sys.argv[1] + ".duckdb.tmp")
for pid in [os.getpid()] + ([1] if sys.argv[2] == "committed" else []):
    open(f"{sys.argv[1]}.duckdb.tmp/duckdb_temp_{pid}_0_storage_DEFAULT-0.tmp", "wb").write(b"spilled")
if sys.argv[2] == "committed":
    con.execute("create table t (x integer)")
    con.execute("begin")
    con.execute("insert into t values (1)")
    database.commit(con)
print(folder, staged, flush=True)
if sys.argv[2] == "busy":
    try:
        while True:
            time.sleep(0.01)
    except KeyboardInterrupt:
        ends = time.monotonic() + interrupts.GRACE + 1
        while time.monotonic() < ends:
            sum(range(1000))
        sys.exit(7)
signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
ctypes.CDLL(None).sleep(60)
"""


@pytest.mark.parametrize(
    ("mode", "sent", "status", "what", "outcome"),
    [
        ("stuck", signal.SIGINT, 130, "interrupted (Ctrl-C)", "nothing was committed"),
        ("stuck", signal.SIGTERM, 143, "stopped (SIGTERM)", "nothing was committed"),
        ("committed", signal.SIGINT, 0, "interrupted (Ctrl-C)", "after the commit, which completed: the changes are saved"),
        ("busy", signal.SIGINT, 7, None, None),
    ],
)
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_query_duckdb_does_not_stop_ends_the_process_after_the_grace(tmp_path, mode, sent, status, what, outcome):
    """When the main thread is still in the call it was in GRACE seconds after the interrupt went,
    the process ends: one line saying why and what is on disk, the stop's exit status, and nothing
    left of what the command made for itself. A main thread that runs Python after the interrupt
    (unwinding, cleaning up) is left to finish, however long it takes."""
    from foonkb.interrupts import GRACE

    process = subprocess.Popen(
        [sys.executable, "-c", STUCK, str(tmp_path / "out"), mode], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )  # out: the staged output folder; out.duckdb: the database, out.duckdb.tmp: its DB.tmp
    made = [Path(p) for p in process.stdout.readline().split()]
    assert len(made) == 2 and all(p.is_dir() for p in made)
    time.sleep(0.2)
    _, err, took = signal_and_wait(process, sent, GRACE + 20)
    assert process.returncode == status, err
    if mode == "busy":
        assert err == "" and took >= GRACE + 1  # its own clean-up ran to the end
        return
    assert err == f"foonkb: {what}, and the work under way did not stop within {GRACE:g} s; the process ends without it: {outcome}\n"
    assert GRACE <= took < GRACE + 5
    assert not any(p.exists() for p in made)
    assert not (tmp_path / "out").exists()
    # this process's spill files gone (and DB.tmp, which it made, once empty); another's kept
    kept = ["out.duckdb.tmp/duckdb_temp_1_0_storage_DEFAULT-0.tmp"] if mode == "committed" else []
    left = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*") if p.is_file() and not p.name.startswith("out.duckdb"))
    assert left == kept
    if mode == "committed":  # what it says is saved is there: its log replays on the next open
        assert sorted(p.name for p in tmp_path.iterdir()) == ["out.duckdb", "out.duckdb.tmp", "out.duckdb.wal"]
        con = duckdb.connect(str(tmp_path / "out.duckdb"), read_only=True)
        assert con.execute("select x from t").fetchall() == [(1,)]
        con.close()
    else:
        assert [p.name for p in tmp_path.iterdir()] == ["out.duckdb"]


# clingo's solve looks at no signal, and a KeyboardInterrupt raised in one of its Python callbacks
# ended the whole process ("error in SolveEventHandler::on_statistics going to terminate", exit
# 1). Twelve pigeons in eleven holes keep it busy for minutes. "watched": in the command (the
# watcher started); "deadline": elsewhere, with the deadline's timer foonkb's solver sets.
PIGEONS = """
import sys, threading, time
import clingo, duckdb
from foonkb import interrupts
from foonkb.optimal import solve_interruptibly
control = clingo.Control(["--models=1"])
control.add("base", [], "p(1..12). h(1..11). 1 { in(P, H) : h(H) } 1 :- p(P). :- in(P1, H), in(P2, H), P1 < P2.")
control.ground([("base", [])])
if sys.argv[1] == "watched":
    interrupts.watch(duckdb.connect())
else:
    threading.Timer(2.0, control.interrupt).start()
print("solving", flush=True)
try:
    solve_interruptibly(control, on_model=lambda model: True)
    time.sleep(5)
    print("the signal was lost", flush=True)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(5)
"""


@pytest.mark.parametrize(("mode", "within"), [("watched", (0, 1)), ("deadline", (1.2, 5))])
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_ctrl_c_stops_a_clingo_solve_cleanly(mode, within):
    """A plan with an optimal strategy solves with clingo: a Ctrl-C during the solve now stops it
    (at once in the command, at the deadline elsewhere) and arrives as a KeyboardInterrupt after
    it, so the command stops as for any query, instead of clingo ending the process."""
    process = subprocess.Popen([sys.executable, "-c", PIGEONS, mode], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert process.stdout.readline() == "solving\n"
    time.sleep(0.5)
    out, err, took = signal_and_wait(process, signal.SIGINT, 20)
    assert (process.returncode, out, err) == (5, "interrupted\n", "")
    assert within[0] <= took < within[1]


# ---- 3. a Datalog program that never ends -----------------------------------------------------------


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_program_that_never_ends_stops_on_ctrl_c_within_a_second(tmp_path, engine):
    (tmp_path / "forever.dl").write_text(FOREVER)
    status, err, took = interrupt_after(2, "datalog", "forever.dl", "-F", ".", "-D", "out", "--engine", engine, cwd=tmp_path)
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


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_never_ending_recursive_query_stops_at_its_time_limit_every_time(tmp_path):
    """DuckDB 2.0.1, interrupting a recursive query that never ends on two threads, waited for good
    1 run in 16-40 here (the suite hung on it twice); the evaluator runs such queries on one
    thread. Forty runs in a child process, which is killed if one of them hangs."""
    (tmp_path / "forever.dl").write_text(FOREVER)
    script = (
        "import sys\n"
        "from foonkb.datalog import DatalogError, Evaluator, compile_file\n"
        "for _ in range(40):\n"
        "    try:\n"
        "        Evaluator(compile_file(sys.argv[1]), recursive_query=True, time_limit=0.15).run(threads=2)\n"
        "    except DatalogError:\n"
        "        pass\n"
        "    else:\n"
        "        raise SystemExit('a never-ending program ended')\n"
        "print('stopped 40 times')\n"
    )
    try:
        done = subprocess.run(
            [sys.executable, "-c", script, str(tmp_path / "forever.dl")], capture_output=True, text=True, timeout=90
        )
    except subprocess.TimeoutExpired:
        pytest.fail("an evaluation stopped at its time limit hung (DuckDB waiting on a recursive query's tasks)")
    assert (done.returncode, done.stdout) == (0, "stopped 40 times\n"), done.stderr


@pytest.mark.parametrize("one_query", [True, False])
def test_the_time_limit_holds_when_an_interrupt_is_lost(tmp_path, one_query):
    """DuckDB forgets an interrupt that arrives between two queries; the suite once hung on it (the
    recursive query of a never-ending program began just after the time limit's one interrupt).
    The first interrupt is dropped here: the next one, 50 ms later, stops the evaluation."""
    import threading

    from foonkb.datalog import DatalogError, Evaluator, compile_file

    class FirstInterruptLost:
        def __init__(self, con):
            self._con, self.interrupts = con, 0

        def interrupt(self):
            self.interrupts += 1
            if self.interrupts > 1:
                self._con.interrupt()

        def __getattr__(self, name):
            return getattr(self._con, name)

    (tmp_path / "forever.dl").write_text(FOREVER)
    evaluator = Evaluator(compile_file(tmp_path / "forever.dl"), recursive_query=one_query, time_limit=0.5)
    real = evaluator.con
    evaluator.con = lossy = FirstInterruptLost(real)
    rescue = threading.Timer(10, real.interrupt)  # so that a regression fails the test, not hangs it
    rescue.start()
    started = time.perf_counter()
    try:
        with pytest.raises(DatalogError, match="stopped at the time limit of 0.5 s"):
            evaluator.run()
    finally:
        rescue.cancel()
    # one recursive query: only a second interrupt stops it; the loop also looks between statements
    assert time.perf_counter() - started < 3 and lossy.interrupts >= (2 if one_query else 1)
    calls = lossy.interrupts
    time.sleep(0.2)
    assert lossy.interrupts == calls  # none after run() returned
    assert real.execute("select 42").fetchall() == [(42,)]  # the connection is usable again


@pytest.mark.parametrize("engine", ENGINES)
def test_datalog_and_derive_take_a_time_limit(run, tmp_path, sample_db, engine):
    (tmp_path / "forever.dl").write_text(FOREVER)
    started = time.perf_counter()
    result = run(
        "datalog", tmp_path / "forever.dl", "-F", tmp_path, "-D", tmp_path / "out", "--time-limit", "0.5", "--engine", engine
    )
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert "stopped at the time limit of 0.5 s" in result.output
    assert time.perf_counter() - started < 5
    assert not (tmp_path / "out").exists() and [p.name for p in tmp_path.iterdir()] == ["forever.dl"]
    result = run("derive", "--db", sample_db, "--time-limit", "0", "--engine", engine)
    assert result.output.startswith("foonkb: --time-limit: ")


# ---- 4. outputs that destroy inputs or lie about what they wrote --------------------------------------


def test_plan_refuses_to_write_over_its_knowledge_base(run, kb_folder):
    db = kb_folder / "kb.duckdb"
    before = db.read_bytes()
    result = run("plan", "tea", "--db", db, "-o", db)
    assert result.exit_code == 1 and result.output.count("\n") == 2  # the summary, then the refusal
    assert "an input of this command; writing there would destroy it" in result.output
    assert db.read_bytes() == before


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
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
        ["datalog", "{rules}", "-F", "{facts}", "-D", "{disk}/out", "--engine", "duckdb"],
        pytest.param(
            ["datalog", "{rules}", "-F", "{facts}", "-D", "{disk}/out", "--engine", "souffle"],
            marks=ENGINES[1].marks,
        ),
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
    if command[0] != "datalog" or command[-1] == "duckdb":
        # The folder the user gave, not a hidden staging name, nor no name at all (issue 22).
        assert result.output.splitlines()[-1] == f"foonkb: {small_disk / 'out'}: No space left on device", result.output
    assert sorted(p.name for p in small_disk.iterdir()) == ["filler", "out"]  # no staging folder left
    assert sorted(p.name for p in (small_disk / "out").iterdir()) == ["notes.txt"]


# ---- 5. text that would not survive its own round trip ---------------------------------------------


def kitchen_folder(tmp_path: Path, foon: str | None = None, kitchen: list | None = None) -> Path:
    folder = tmp_path / "kb"
    folder.mkdir(exist_ok=True)
    (folder / "FOON.txt").write_text(foon or "//\nO\twater\nS\tcold\nM\tboil\nO\twater\nS\thot\n//\n")
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    items = kitchen if kitchen is not None else [water]
    (folder / "kitchen.json").write_text("[\n" + ",\n".join(json.dumps(item) for item in items) + "\n]\n")  # line 2, 3, ...
    return folder


@pytest.mark.parametrize(
    "item, message",
    [
        ({"label": "tea\tbag", "states": [], "ingredients": [], "container": None}, "label 'tea\\tbag' holds U+0009"),
        ({"label": "bowl", "states": ["hot\nwet"], "ingredients": [], "container": None}, "state 'hot\\nwet' holds U+000A"),
        ({"label": "bowl", "states": [], "ingredients": ["salt, pepper"], "container": None}, "ingredient 'salt, pepper' holds ','"),
        ({"label": "bowl", "states": ["under [pan"], "ingredients": [], "container": None}, "state 'under [pan' has an unclosed '['"),
        ({"label": "egg", "states": [], "ingredients": [], "container": "pa\x0bn"}, "container 'pa\\x0bn' holds U+000B"),
        ({"label": "egg\u2028white", "states": [], "ingredients": [], "container": None}, "holds U+2028"),
    ],
)
def test_names_foon_text_cannot_carry_are_refused_at_load_with_file_and_line(run, tmp_path, item, message):
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    folder = kitchen_folder(tmp_path, kitchen=[water, item])
    db = tmp_path / "kb.duckdb"
    result = run("load", folder, "--db", db)
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {folder / 'kitchen.json'}:3: ") and message in result.output, result.output
    assert not db.exists()


# ---- 6. empty or meaningless input -----------------------------------------------------------------


def test_an_empty_foon_file_is_an_error(run, tmp_path):
    folder = kitchen_folder(tmp_path, foon="// nothing here\n")
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1
    assert result.output == f"foonkb: {folder / 'FOON.txt'}: holds no functional unit; an empty FOON file is not a knowledge base\n"


def test_a_unit_with_no_inputs_is_a_bad_block(run, tmp_path):
    folder = kitchen_folder(tmp_path, foon="//\nO\twater\nS\tcold\nM\tboil\nO\twater\nS\thot\n//\nM\tconjure\nO\tgold\nS\tshiny\n//\n")
    db = tmp_path / "kb.duckdb"
    result = run("load", folder, "--db", db)
    assert result.exit_code == 1
    assert result.output == f"foonkb: {folder / 'FOON.txt'}:8: unit has no input objects: it would make its outputs from nothing\n"
    skipped = run("load", folder, "--db", db, "--skip-bad-blocks")
    assert skipped.exit_code == 0 and "skipped block" in skipped.output
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select line, kind from load_warnings").fetchall() == [(8, "skipped block")]
    assert con.execute("select count(*) from units").fetchall() == [(1,)]
    con.close()


def test_the_universal_foon_records_its_notes(run, universal_db):
    con = duckdb.connect(str(universal_db), read_only=True)
    rows = con.execute("select message from load_warnings where kind = 'note'").fetchall()
    con.close()
    makes_nothing = [m for (m,) in rows if m.endswith("has no output objects: it makes nothing")]
    bare = [m for (m,) in rows if "is a bare tool" in m]
    assert (len(makes_nothing), len(bare), len(rows)) == (1, 141, 142)


def test_an_empty_tree_does_not_replay(run, sample_db, tmp_path):
    (tmp_path / "empty.json").write_text('{"steps": []}\n')
    result = run("validate", tmp_path / "empty.json", "--db", sample_db)
    assert result.exit_code == 1
    assert result.output == (
        f"foonkb: {tmp_path / 'empty.json'}: holds no functional unit: there is nothing to replay (and no goal is given)\n"
    )
    (tmp_path / "empty.txt").write_text("//\n")
    assert run("validate", tmp_path / "empty.txt", "--db", sample_db).exit_code == 1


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


def test_a_huge_bad_line_is_not_echoed_whole(run, tmp_path):
    foon = "//\nO\twater\nS\tcold\nM\tboil\nO\twater\nS\thot\n//\n" + "Q" * 10_000_000 + "\n"
    folder = kitchen_folder(tmp_path, foon=foon)
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and len(result.output) < 300
    assert result.output.startswith(f"foonkb: {folder / 'FOON.txt'}:8: unknown line tag 'QQQQ")


# ---- 7. stale derived tables -------------------------------------------------------------------------


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_plan_refuses_derived_tables_made_from_other_base_tables(run, sample_derived_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    assert run("plan", "tea", "--db", db).exit_code == 0
    # The kitchen loses an item behind derive's back: the stored depths no longer hold.
    changed = run("sql", "delete from kitchen_items where item_id = 0", "--db", db, "--write")
    assert changed.exit_code == 0, changed.output
    result = run("plan", "tea", "--db", db)
    assert result.exit_code == 1
    assert result.output == (
        f"foonkb: {db}: the derived tables are stale (the base tables changed after 'foonkb derive', "
        f"or it did not record what it ran on); run 'foonkb derive --db {db}' again\n"
    )
    assert run("derive", "--db", db).exit_code == 0
    assert run("plan", "tea", "--db", db).exit_code in (0, 1)  # planned again from what is there now
    assert "stale" not in run("plan", "tea", "--db", db).output


def test_a_default_tree_that_does_not_replay_exits_1(run, sample_derived_db, tmp_path, monkeypatch):
    """Were the planner ever to write a default-family tree that fails its replay, plan says so and
    exits 1 (simulated: the replay is told the kitchen is empty)."""
    from foonkb import answer as answer_module
    from foonkb.validate import Kitchen

    real_replay = answer_module.replay

    def from_an_empty_kitchen(steps, kitchen, goal):
        return real_replay(steps, Kitchen((), kitchen.utensils), goal)

    monkeypatch.setattr(answer_module, "replay", from_an_empty_kitchen)
    result = run("plan", "tea", "--db", sample_derived_db, "-o", tmp_path / "tea.txt")
    assert result.exit_code == 1 and "DOES NOT REPLAY" in result.output
    assert (tmp_path / "tea.txt").exists()  # written all the same, for inspection
    everything = run("plan", "--all", "--db", sample_derived_db, "-s", "idfs", "-o", tmp_path / "plans")
    assert everything.exit_code == 1
    assert "tree(s) of strategies whose trees must replay do not" in everything.output
