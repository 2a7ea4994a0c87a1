"""The time limit of an evaluation: a thread that interrupts the connection's queries once the
time is up (:class:`Deadline`, used by :class:`foonkb.datalog.evaluate.Evaluator`)."""

from __future__ import annotations

import threading

import duckdb


class Deadline:
    """Interrupts a connection's queries once ``seconds`` have passed, until cancelled.

    DuckDB forgets an interrupt that arrives while no query runs (a new query starts
    uninterrupted), and a statement can begin just after the evaluator last looked at the clock:
    one interrupt may then be lost, and a program that never ends runs on. So once the time is up
    it interrupts every ``INTERRUPT_EVERY`` seconds until :meth:`cancel`, which waits for the
    thread: after it returns, no interrupt reaches the connection."""

    INTERRUPT_EVERY = 0.05

    def __init__(self, con: duckdb.DuckDBPyConnection, seconds: float) -> None:
        self.con = con
        self.seconds = seconds
        self.passed = threading.Event()  # the time is up
        self._cancelled = threading.Event()
        self._thread = threading.Thread(target=self._watch, name="foonkb-datalog-time-limit", daemon=True)
        self._thread.start()

    def _watch(self) -> None:
        if self._cancelled.wait(self.seconds):
            return
        self.passed.set()
        while True:
            try:
                self.con.interrupt()
            except duckdb.Error:
                return  # the connection was closed meanwhile
            if self._cancelled.wait(self.INTERRUPT_EVERY):
                return

    def cancel(self) -> None:
        self._cancelled.set()
        self._thread.join()
