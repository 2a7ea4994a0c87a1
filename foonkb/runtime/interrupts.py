"""Ctrl-C that reaches a running DuckDB query.

Python runs its SIGINT handler only between bytecodes, so while a query runs inside DuckDB a
Ctrl-C waits until the query ends, which for a Datalog program that never terminates is never.
The C-level handler does write the signal to a wakeup file descriptor at once; :func:`watch`
sets one up with a daemon thread that reads it and calls ``interrupt()`` on every connection the
command registered. DuckDB then stops the query, and the command reports one line.

SIGTERM is handled the same way (:func:`foonkb.runtime.termination.stop_on_sigterm`): the query stops, and the command
ends through the same clean-up as for Ctrl-C, with a message and exit status of its own.

If DuckDB does not stop (DuckDB 2.0.1 can wait for good when interrupted in a recursive query
that never ends, ``Executor::WaitForTask``), the main thread never runs Python again, and no
clean-up can either (so too in any other C code that looks at no signal and was not handed the
interrupt: clingo's solve is, through :func:`interrupting`). Python runs a signal's handler in
the main thread as soon as that thread runs any Python at all, so :func:`watch` puts a marker in
front of the SIGINT and SIGTERM handlers: the handler ran. Once it has sent an interrupt, the
watcher looks again after :data:`GRACE` seconds; if no handler has run since, the main thread is
stuck in C, and the watcher says so in one line, removes what the command made for itself
(:mod:`foonkb.runtime.leftovers`) and ends the process with the exit status of the stop (130, or 143 for
SIGTERM; 0 when an earlier commit completed, as the command reports it). Nothing uncommitted
survives a process that ends, and no interrupt is sent while a commit or the closing checkpoint
runs (their own handlers hold the signals meanwhile).

Only the ``foonkb`` command uses this (a notebook's kernel has its own wakeup descriptor, which
must not be replaced). It must be started from the main thread.
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from typing import Protocol

import duckdb

from foonkb.runtime import leftovers, termination

GRACE = 3.0  # seconds DuckDB has to stop an interrupted query before the process ends without it


class Interruptible(Protocol):
    """What a Ctrl-C interrupts: a DuckDB connection, a clingo Control (thread-safe ``interrupt()``)."""

    def interrupt(self) -> object: ...


_connections: list[Interruptible] = []
_lock = threading.Lock()
_started = False
_holding = 0  # commits under way: a Ctrl-C then must not interrupt them (foonkb.runtime.database.commit)


class holding:
    """While a commit runs: Ctrl-C interrupts no query (the commit completes; see foonkb.runtime.database)."""

    def __enter__(self) -> None:
        global _holding
        with _lock:
            _holding += 1

    def __exit__(self, *_: object) -> None:
        global _holding
        with _lock:
            _holding -= 1


@contextlib.contextmanager
def signals_held(
    numbers: tuple[int, ...] = (signal.SIGINT, signal.SIGTERM), on_signal: Callable[[int], object] | None = None
) -> Iterator[list[int]]:
    """While the block runs in the main thread, the signals ``numbers`` are noted instead of acted
    on (``on_signal`` is called with each as it comes); yields the list of those that came, for the
    caller to act on once its work is done (a commit or a checkpoint that must complete, a solve
    that must not see a KeyboardInterrupt in its callbacks). In another thread no handler can be
    set: nothing is held and the list stays empty. A signal that is ignored, or whose handler is
    not Python's, is left as it is."""
    received: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return

    def note(number: int, _frame: object) -> None:
        received.append(number)
        if on_signal is not None:
            on_signal(number)

    previous: dict[int, object] = {}
    try:  # a signal whose handler raises meanwhile (SIGTERM's) puts back those set already
        for number in numbers:
            if signal.getsignal(number) not in (signal.SIG_IGN, None):
                previous[number] = signal.signal(number, note)
        yield received
    finally:
        _put_back(list(previous.items()))


def _put_back(handlers: list[tuple[int, object]]) -> None:
    """Set each signal's handler again, every one even when a signal that comes as the first is
    put back raises (a Ctrl-C: SIGTERM's handler stayed the note, and a later SIGTERM was lost)."""
    if handlers:
        (number, handler), rest = handlers[0], handlers[1:]
        try:
            signal.signal(number, handler)  # type: ignore[arg-type]
        finally:
            _put_back(rest)


def watch(con: duckdb.DuckDBPyConnection) -> duckdb.DuckDBPyConnection:
    """Interrupt ``con``'s running query when Ctrl-C arrives (and start the watcher); returns ``con``."""
    global _started
    from foonkb.runtime.resources import query_text

    try:  # where DuckDB spills for it: a process that ends at once removes its files there
        (folder,) = con.execute(query_text("catalog/temp_directory.sql")).fetchone() or ("",)
    except duckdb.Error:
        folder = ""
    if folder:
        leftovers.note_spill_folder(folder)
    with _lock:
        _connections.append(con)
        if not _started and threading.current_thread() is threading.main_thread():
            for number in (signal.SIGINT, signal.SIGTERM):
                _mark_when_handled(number)
            read_end, write_end = os.pipe()
            os.set_blocking(write_end, False)
            signal.set_wakeup_fd(write_end, warn_on_full_buffer=False)
            threading.Thread(target=_wait_for_signals, args=(read_end,), name="foonkb-interrupts", daemon=True).start()
            _started = True
    return con


_handled = threading.Event()  # the main thread ran a signal's handler since the watcher last looked


def _mark_when_handled(number: int) -> None:
    """Put the marker in front of the signal's Python handler (Python's KeyboardInterrupt for
    SIGINT, :mod:`foonkb.runtime.termination`'s for SIGTERM); an ignored signal, or one Python does not
    handle, is left as it is."""
    handler = signal.getsignal(number)
    if not callable(handler):
        return

    def marked(signum: int, frame: object) -> object:
        _handled.set()
        return handler(signum, frame)

    signal.signal(number, marked)


@contextlib.contextmanager
def interrupting(target: Interruptible) -> Iterator[None]:
    """While the block runs, a Ctrl-C interrupts ``target`` too, in the ``foonkb`` command (where
    :func:`watch` started the watcher; elsewhere this does nothing): clingo's solve looks at no
    signal, so the command waited for its time limit."""
    with _lock:
        if not _started:
            target = None  # type: ignore[assignment]
        else:
            _connections.append(target)
    try:
        yield
    finally:
        if target is not None:
            with _lock:
                _connections.remove(target)


def _wait_for_signals(read_end: int) -> None:
    sent: float | None = None  # when an interrupt went, unanswered so far
    while True:
        wait = None if sent is None else max(0.0, sent + GRACE - time.monotonic())
        if not select.select([read_end], [], [], wait)[0]:  # the grace is over
            if not _handled.is_set():
                _end_now()  # the main thread has run no Python since the signal: stuck in C
            _handled.clear()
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
                sent = time.monotonic()


def _end_now() -> None:
    """End the process: the main thread has run no Python since the interrupt went, GRACE seconds
    ago (DuckDB did not stop the query)."""
    database = sys.modules.get("foonkb.runtime.database")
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
