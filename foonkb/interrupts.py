"""Ctrl-C that reaches a running DuckDB query.

Python runs its SIGINT handler only between bytecodes, so while a query runs inside DuckDB a
Ctrl-C waits until the query ends, which for a Datalog program that never terminates is never.
The C-level handler does write the signal to a wakeup file descriptor at once; :func:`watch`
sets one up with a daemon thread that reads it and calls ``interrupt()`` on every connection the
command registered. DuckDB then stops the query, and the command reports one line.

SIGTERM is handled the same way (:func:`foonkb.termination.stop_on_sigterm`): the query stops, and the command
ends through the same clean-up as for Ctrl-C, with a message and exit status of its own.

Only the ``foonkb`` command uses this (a notebook's kernel has its own wakeup descriptor, which
must not be replaced). It must be started from the main thread.
"""

from __future__ import annotations

import os
import signal
import threading

import duckdb

from foonkb import termination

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
    while True:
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
