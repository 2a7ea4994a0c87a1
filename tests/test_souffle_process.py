"""Soufflé runs in a process group of its own, and a time limit or a Ctrl-C kills the whole group
(issue 45, item 11): killing Soufflé alone left its children (a compiled program's binary, the C++
compiler) running on as orphans.

No Soufflé output is faked here. The stand-in named by ``FOONKB_SOUFFLE`` writes nothing a test
reads: it starts a child, as Soufflé does, notes the child's pid and waits; the tests assert only
that the child is gone once foonkb has stopped the run. What Soufflé itself does is tested with the
real binary, in the tests that skip without it (tests/test_souffle_engine.py).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import signal_and_wait

# Soufflé's place: a child that would run for five minutes, its pid noted, and a wait for it.
STAND_IN = """#!/bin/sh
sleep 300 &
echo $! > "$STAND_IN_CHILD"
wait
"""


@pytest.fixture
def stand_in(tmp_path, monkeypatch) -> Path:
    """FOONKB_SOUFFLE set to the stand-in; the file its child's pid will be noted in."""
    program = tmp_path / "souffle-stand-in"
    program.write_text(STAND_IN)
    program.chmod(0o755)
    child = tmp_path / "child.pid"
    monkeypatch.setenv("FOONKB_SOUFFLE", str(program))
    monkeypatch.setenv("STAND_IN_CHILD", str(child))
    return child


def running(pid: int) -> bool:
    """Whether ``pid`` is a process still running (a zombie, killed and awaiting its reaper, is not)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError):
        return False
    return state != "Z"


def child_of(noted: Path) -> int:
    for _ in range(200):  # the stand-in notes it at once; on a loaded machine, give it a while
        if noted.exists() and noted.read_text().strip():
            return int(noted.read_text())
        time.sleep(0.05)
    raise AssertionError("the stand-in never started its child")


def gone_within(pid: int, seconds: float) -> bool:
    deadline = time.monotonic() + seconds
    while running(pid):
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)  # not to outlive the test
            return False
        time.sleep(0.05)
    return True


@pytest.mark.parametrize("outputs", [None, ["reachable.csv"]], ids=["unchecked", "through-pipes"])
def test_the_time_limit_kills_souffles_children_too(tmp_path, stand_in, outputs):
    from foonkb.datalog import DatalogError
    from foonkb.datalog.souffle_binary import run_souffle

    (tmp_path / "program.dl").write_text("")
    started = time.perf_counter()
    with pytest.raises(DatalogError, match="stopped at the time limit of 0.5 s"):
        run_souffle(tmp_path / "program.dl", tmp_path, tmp_path / "out", time_limit=0.5, outputs=outputs)
    assert time.perf_counter() - started < 10
    assert gone_within(child_of(stand_in), 5), "Soufflé's child runs on after the time limit"


RUN_UNDER_CTRL_C = """
import sys
from pathlib import Path
from foonkb.datalog.souffle_binary import run_souffle
folder = Path(sys.argv[1])
print("running", flush=True)
try:
    run_souffle(folder / "program.dl", folder, folder / "out")
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_ctrl_c_kills_souffles_children_too(tmp_path, stand_in):
    """A signal sent to foonkb alone (``kill -INT``; before, a terminal's Ctrl-C reached Soufflé's
    group too, which it no longer does in a group of its own): foonkb kills the group."""
    (tmp_path / "program.dl").write_text("")
    process = subprocess.Popen(
        [sys.executable, "-c", RUN_UNDER_CTRL_C, str(tmp_path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    assert process.stdout.readline() == "running\n"
    child = child_of(stand_in)
    out, err, _ = signal_and_wait(process, signal.SIGINT, 30)
    assert (out, err) == ("interrupted\n", "")
    assert gone_within(child, 5), "Soufflé's child runs on after the Ctrl-C"


CTRL_C_AS_IT_STARTS = """
import signal, subprocess, sys, time
from pathlib import Path
import foonkb.datalog.souffle_binary as souffle_binary
folder = Path(sys.argv[1])

class CtrlCAsItStarts(subprocess.Popen):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        while not (folder / "child.pid").exists() or not (folder / "child.pid").read_text().strip():
            time.sleep(0.01)
        signal.raise_signal(signal.SIGINT)  # the Ctrl-C, just as Popen returns

souffle_binary.subprocess.Popen = CtrlCAsItStarts
try:
    souffle_binary.run_souffle(folder / "program.dl", folder, folder / "out")
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


def test_a_ctrl_c_as_souffle_starts_kills_its_children_too(tmp_path, stand_in):
    """Popen waits for the exec: a Ctrl-C then came before the process was known to the code that
    kills its group, and the group ran on. Soufflé now starts with the signals held."""
    (tmp_path / "program.dl").write_text("")
    done = subprocess.run(
        [sys.executable, "-c", CTRL_C_AS_IT_STARTS, str(tmp_path)], capture_output=True, text=True, timeout=60, check=False
    )
    assert (done.stdout, done.stderr) == ("interrupted\n", "")
    assert gone_within(child_of(stand_in), 5), "Soufflé's child runs on after the Ctrl-C"
