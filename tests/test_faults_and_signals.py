"""Faults at commit and signals: a failing commit, a full disk, Ctrl-C and SIGTERM during a load, a
query or a solve, and what the command says after a commit (nothing lost, nothing faked).

From the hostile rounds of issues 11 and 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import duckdb
import pytest
from conftest import (
    DATA,
    ENGINES,
    FOON,
    FOREVER,
    interrupt_after,
    need_shared,
    signal_and_wait,
)

# ---- 2. faults at commit --------------------------------------------------------------------------

@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_failing_commit_is_one_line_and_leaves_the_old_knowledge_base(run, sample_db, tmp_path, monkeypatch):
    from foonkb.runtime import database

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


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_ctrl_c_during_the_commit_is_reported_as_committed(run, sample_db, tmp_path, monkeypatch):
    from foonkb.runtime import database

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
from foonkb.runtime import database
real = database._execute_commit
def commit_then_signal(con):
    real(con)
    os.kill(os.getpid(), int(sys.argv[2]))
database._execute_commit = commit_then_signal
from foonkb.cli import main
main(["derive", "--db", sys.argv[1]])
"""


@pytest.mark.slow  # over 0.7 s here (setup and call)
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
from foonkb.runtime import database, interrupts, termination
from foonkb.render.outputs import OutputFolder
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
    from foonkb.runtime.interrupts import GRACE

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
from foonkb.runtime import interrupts
from foonkb.plan.optimal import solve_interruptibly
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


# ---- 6. SIGTERM ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_sigterm_stops_like_ctrl_c_and_leaves_no_staging_folder_or_spill(tmp_path, engine):
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    foonkb = Path(sys.executable).parent / "foonkb"
    (tmp_path / "forever.dl").write_text(FOREVER)
    process = subprocess.Popen(
        [str(foonkb), "datalog", "forever.dl", "-F", ".", "-D", "out", "--engine", engine],
        cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    time.sleep(2)
    _, err, _ = signal_and_wait(process, signal.SIGTERM, 30)
    assert (process.returncode, err) == (143, "foonkb: stopped (SIGTERM); nothing was committed\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["forever.dl"]  # no .out.*.partial, no .tmp


# ---- 4. what Ctrl-C says after a commit -------------------------------------------------------------

@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_ctrl_c_right_after_a_loads_commit_says_the_changes_are_saved(run, tmp_path, monkeypatch):
    import duckdb
    from conftest import DATA

    from foonkb.runtime import database

    real = database.commit

    def then_ctrl_c(con):
        real(con)
        raise KeyboardInterrupt  # as if Ctrl-C came the moment the commit returned

    monkeypatch.setattr(database, "commit", then_ctrl_c)
    monkeypatch.setattr(database, "_commits", 0)
    db = tmp_path / "kb.duckdb"
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 0, result.output
    assert result.output.endswith("foonkb: interrupted (Ctrl-C) after the commit, which completed: the changes are saved\n")
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select count(*) from units").fetchall() == [(20,)]  # what it says is on disk
    con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_ctrl_c_while_the_database_closes_after_a_commit_is_no_aborted(run, sample_db, tmp_path, monkeypatch):
    import os
    import shutil
    import signal

    from foonkb.runtime import database

    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    real = database.close_holding_interrupts

    def ctrl_c_during_close(con):
        signal.signal(signal.SIGINT, signal.default_int_handler)
        original = con.close

        class Closing:
            def close(self):
                os.kill(os.getpid(), signal.SIGINT)  # arrives while the file is being closed
                original()

        return real(Closing())

    monkeypatch.setattr(database, "close_holding_interrupts", ctrl_c_during_close)
    monkeypatch.setattr(database, "_commits", 0)
    result = run("derive", "--db", db)
    assert "Aborted!" not in result.output
    assert result.exit_code == 0 and result.output.endswith(
        "foonkb: interrupted (Ctrl-C) after the commit, which completed: the changes are saved\n"
    ), result.output
