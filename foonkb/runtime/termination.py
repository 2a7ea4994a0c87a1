"""SIGTERM, handled like Ctrl-C: what ``kill``, ``timeout`` and CI runners send.

A light module (no DuckDB), so that the ``foonkb`` command can install the handler before any
subcommand without slowing ``--help``. The handler raises :class:`Terminated` (a
KeyboardInterrupt), so every clean-up that runs for Ctrl-C runs for it too: staged outputs are
removed and the open transaction is rolled back. :mod:`foonkb.runtime.interrupts` stops a running DuckDB
query on it as on Ctrl-C, and the command words the stop by :func:`terminated`.
"""

from __future__ import annotations

import signal
import threading

_terminated = False


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived."""


def note_sigterm() -> None:
    global _terminated
    _terminated = True


def terminated() -> bool:
    """Whether the stop under way came from SIGTERM rather than Ctrl-C."""
    return _terminated


def stop_on_sigterm() -> None:
    """Make SIGTERM raise :class:`Terminated` in the main thread (only the ``foonkb`` command calls this)."""
    if threading.current_thread() is not threading.main_thread():
        return

    def terminate(_signum, _frame):  # type: ignore[no-untyped-def]
        note_sigterm()
        raise Terminated()

    signal.signal(signal.SIGTERM, terminate)
