"""Ctrl-C during an optimal ``plan --all`` ends it at once, whenever it comes (issue 45, item 8).

Sent at some moments, a Ctrl-C waited out the whole ``--time-limit`` (25 s): the solve's deadline
timer, started just then, was left running, and it was no daemon, so the process's exit waited
for it. At others the command ended in a traceback (``UnboundLocalError``: the Ctrl-C came before
the solve held the signals). The first tests put the Ctrl-C at those moments; the last sends real
SIGINTs to the command at moments spread over its run.
"""

from __future__ import annotations

import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from conftest import signal_and_wait

FOONKB = Path(sys.executable).parent / "foonkb"
OPTIMAL = ["-s", "with-human", "-s", "most-reliable", "--time-limit", "25"]


def _running_timers() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if isinstance(t, threading.Timer) and t.is_alive()]


def test_a_ctrl_c_as_the_deadline_timer_starts_leaves_no_timer_to_wait_for(sample_derived_db, monkeypatch):
    """Thread.start() waits for the new thread to run: a Ctrl-C then raised out of start(), past
    the cancel, and the timer (no daemon) held the exit until the deadline."""
    import foonkb

    start = threading.Timer.start

    def interrupted_start(self: threading.Timer) -> None:
        start(self)
        raise KeyboardInterrupt  # as a Ctrl-C does while start() waits for the thread

    before = set(_running_timers())
    kb = foonkb.connect(sample_derived_db, read_only=True)
    try:
        monkeypatch.setattr(threading.Timer, "start", interrupted_start)
        with pytest.raises(KeyboardInterrupt):
            kb.plan("salad", strategy="most-reliable", time_limit=25)
        monkeypatch.undo()
        left = [t for t in _running_timers() if t not in before]
        try:
            assert [t for t in left if not t.daemon] == []
        finally:
            for timer in left:
                timer.cancel()  # type: ignore[attr-defined]
    finally:
        kb.close()


def _pigeons():  # type: ignore[no-untyped-def]
    import clingo

    control = clingo.Control(["--models=1"])
    control.add("base", [], "p(1..12). h(1..11). 1 { in(P, H) : h(H) } 1 :- p(P). :- in(P1, H), in(P2, H), P1 < P2.")
    control.ground([("base", [])])
    return control


def test_a_ctrl_c_before_the_solve_holds_the_signals_is_a_keyboard_interrupt(monkeypatch):
    """A Ctrl-C that came before the signals were held: a KeyboardInterrupt, not an
    UnboundLocalError of the hand-on that followed."""
    from foonkb.plan.optimal import solve_interruptibly
    from foonkb.runtime import interrupts

    getsignal = interrupts.signal.getsignal

    def ctrl_c_now(number: int):  # type: ignore[no-untyped-def]
        raise KeyboardInterrupt  # the Ctrl-C's handler ran just as signals_held looked

    control = _pigeons()
    monkeypatch.setattr(interrupts.signal, "getsignal", ctrl_c_now)
    with pytest.raises(KeyboardInterrupt):
        solve_interruptibly(control)
    monkeypatch.setattr(interrupts.signal, "getsignal", getsignal)


def test_a_sigterm_while_the_handlers_are_set_puts_ctrl_c_back(monkeypatch):
    """SIGTERM's handler raising between setting SIGINT's note and SIGTERM's left SIGINT noted for
    good (a later Ctrl-C did nothing); now every handler set is put back."""
    from foonkb.runtime import interrupts
    from foonkb.runtime.termination import Terminated

    original_int = signal.getsignal(signal.SIGINT)
    original_term = signal.getsignal(signal.SIGTERM)
    set_handler = signal.signal
    calls = []

    def sigterm_comes(number, handler):  # type: ignore[no-untyped-def]
        calls.append(number)
        if len(calls) == 2:
            raise Terminated  # SIGTERM's handler, run as the second handler is about to be set
        return set_handler(number, handler)

    monkeypatch.setattr(interrupts.signal, "signal", sigterm_comes)
    with pytest.raises(Terminated), interrupts.signals_held():
        pass
    monkeypatch.setattr(interrupts.signal, "signal", set_handler)
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == (original_int, original_term)


def _plan_all(db: Path, out: Path) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [str(FOONKB), "plan", "--all", "--db", str(db), *OPTIMAL, "-o", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip


@pytest.mark.slow  # the universal FOON, and some twenty runs of plan --all
def test_ctrl_c_at_any_moment_of_an_optimal_plan_all_ends_it_within_seconds(universal_derived_db, tmp_path):
    """Started in the foreground (a child of this process: SIGINT is not ignored, as it is for a
    shell's `cmd &`), interrupted at moments spread over one whole run: each ends within 8 s (the
    limit is 25), as a Ctrl-C (130, one line; DuckDB's forced end after 3 s counts too) or, when
    the signal came as it finished, with all its files written; the folder is whole or absent."""
    db = tmp_path / "kb.duckdb"
    shutil.copy(universal_derived_db, db)
    started = time.perf_counter()
    whole = _plan_all(db, tmp_path / "whole")
    _, err = whole.communicate(timeout=120)
    length = time.perf_counter() - started
    assert whole.returncode == 0, err
    written = re.search(r"wrote (\d+) file\(s\)", err)
    assert written
    tries = 20
    for n in range(tries):
        out = tmp_path / f"out{n}"
        process = _plan_all(db, out)
        time.sleep(length * (0.25 + 0.75 * n / tries))  # from startup to the last files
        _, err, took = signal_and_wait(process, signal.SIGINT, 30)
        # No traceback, nor Python's "Exception ignored in: <function Control.__del__>" of a
        # Ctrl-C landing as a clingo Control was freed (it is freed with the signals held).
        assert "Traceback" not in err and "Exception ignored" not in err, err
        assert took < 8, f"try {n}: ended {took:.1f} s after the Ctrl-C"
        last = err.strip().splitlines()[-1]
        # 0, or -2 (the Ctrl-C ended it as Python finalised, its default handler back): it came
        # as the command ended, and its work is whole.
        if process.returncode in (0, -signal.SIGINT):
            assert last == f"wrote {written.group(1)} file(s) to {out}/"
        else:
            assert process.returncode == 130, err
            assert last == "foonkb: interrupted (Ctrl-C); nothing was committed" or last.startswith(
                "foonkb: interrupted (Ctrl-C), and the work under way did not stop within 3 s"
            ), err
        assert not out.exists() or len(list(out.iterdir())) == int(written.group(1))  # whole, or nothing
