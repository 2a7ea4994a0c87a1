"""Ctrl-C that reaches a running DuckDB query.

Python runs its SIGINT handler only between bytecodes, so while a query runs inside DuckDB a
Ctrl-C waits until the query ends, which for a Datalog program that never terminates is never.
The C-level handler does write the signal to a wakeup file descriptor at once; :func:`watch`
sets one up with a daemon thread that reads it and calls ``interrupt()`` on every connection the
command registered. DuckDB then stops the query, and the command reports one line.

SIGTERM is handled the same way (:func:`foonkb.termination.stop_on_sigterm`): the query stops, and the command
ends through the same clean-up as for Ctrl-C, with a message and exit status of its own.

If DuckDB does not stop (DuckDB 2.0.1 can wait for good when interrupted in a recursive query
that never ends, ``Executor::WaitForTask``), the main thread never runs Python again, and no
clean-up can either (so too for any C code that looks at neither, clingo's solve between models). So once it has sent an interrupt, the watcher looks again after
:data:`GRACE` seconds: if the main thread is still in the very call it was in (the same frame, at
the same instruction), it says so in one line, removes what the command made for itself
(:mod:`foonkb.leftovers`) and ends the process with the exit status of the stop (130, or 143 for
SIGTERM; 0 when an earlier commit completed, as the command reports it). Nothing uncommitted
survives a process that ends, and no interrupt is sent while a commit or the closing checkpoint runs.

Only the ``foonkb`` command uses this (a notebook's kernel has its own wakeup descriptor, which
must not be replaced). It must be started from the main thread.
"""

from __future__ import annotations

import os
import select
import signal
import sys
import threading
import time
from types import FrameType

import duckdb

from foonkb import leftovers, termination

GRACE = 3.0  # seconds DuckDB has to stop an interrupted query before the process ends without it

_connections: list[duckdb.DuckDBPyConnection] = []
_lock = threading.Lock()
_started = False
_holding = 0  # commits under way: a Ctrl-C then must not interrupt them (foonkb.database.commit)


class holding:
    """While a commit runs: Ctrl-C interrupts no query (the commit completes; see foonkb.database)."""

    def __enter__(self) -> None:
        global _holding
        with _lock:
            _holding += 1

    def __exit__(self, *_: object) -> None:
        global _holding
        with _lock:
            _holding -= 1


def watch(con: duckdb.DuckDBPyConnection) -> duckdb.DuckDBPyConnection:
    """Interrupt ``con``'s running query when Ctrl-C arrives; returns ``con``."""
    global _started
    with _lock:
        _connections.append(con)
        if not _started and threading.current_thread() is threading.main_thread():
            read_end, write_end = os.pipe()
            os.set_blocking(write_end, False)
            signal.set_wakeup_fd(write_end, warn_on_full_buffer=False)
            threading.Thread(target=_wait_for_signals, args=(read_end,), name="foonkb-interrupts", daemon=True).start()
            _started = True
    return con


def _wait_for_signals(read_end: int) -> None:
    sent: tuple[float, tuple[FrameType, int] | None] | None = None  # when an interrupt went, and where the main thread was
    while True:
        wait = None if sent is None else max(0.0, sent[0] + GRACE - time.monotonic())
        if not select.select([read_end], [], [], wait)[0]:  # the grace is over
            if sent is not None and sent[1] is not None and _main_thread_position() == sent[1]:
                _end_now()
            sent = None
            continue
        received = os.read(read_end, 512)
        if signal.SIGTERM in received:
            termination.note_sigterm()
        if signal.SIGINT in received or signal.SIGTERM in received:
            with _lock:
                targets = [] if _holding else list(_connections)
            for con in targets:
                try:
                    con.interrupt()
                except duckdb.Error:
                    pass  # closed meanwhile
            if targets and sent is None:
                sent = (time.monotonic(), _main_thread_position())


def _main_thread_position() -> tuple[FrameType, int] | None:
    """The main thread's innermost Python frame and the instruction it is at. While the thread is
    inside one call into C (a DuckDB query), neither changes; once it runs Python again (the
    KeyboardInterrupt the signal raises there, unwinding), they do."""
    frame = sys._current_frames().get(threading.main_thread().ident or 0)
    return None if frame is None else (frame, frame.f_lasti)


def _end_now() -> None:
    """End the process: the main thread is still in the call it was in when the interrupt went,
    GRACE seconds ago (DuckDB did not stop the query)."""
    database = sys.modules.get("foonkb.database")
    committed = database is not None and database.commit_count() > 0
    what = "stopped (SIGTERM)" if termination.terminated() else "interrupted (Ctrl-C)"
    outcome = "after the commit, which completed: the changes are saved" if committed else "nothing was committed"
    leftovers.remove_all()
    try:
        sys.stdout.flush()
        sys.stderr.write(f"foonkb: {what}, and the work under way did not stop within {GRACE:g} s; "
                         f"the process ends without it: {outcome}\n")
        sys.stderr.flush()
    finally:
        os._exit(0 if committed else 143 if what.startswith("stopped") else 130)
