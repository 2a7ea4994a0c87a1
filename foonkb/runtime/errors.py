"""Error types shared by every stage.

Every error a user can cause is a :class:`FoonkbError`; the CLI prints it as one line and
exits non-zero, never with a traceback. Errors tied to a place in a file carry that place and
print as ``FILE:LINE: message``.
"""

from __future__ import annotations

from pathlib import Path


class FoonkbError(Exception):
    """Base class of the errors foonkb reports to users."""


class InputError(FoonkbError):
    """Something in an input file cannot be read: printed as ``FILE:LINE: message``."""

    def __init__(self, path: str | Path, line: int | None, message: str) -> None:
        self.path = str(path)
        self.line = line
        self.message = message
        super().__init__(str(self))

    def __str__(self) -> str:
        where = self.path if self.line is None else f"{self.path}:{self.line}"
        return f"{where}: {self.message}"


class CommittedDespiteInterrupt(Exception):
    """Ctrl-C (or SIGTERM: ``terminated``) arrived while a commit was under way; the commit
    completed (what is on disk is new)."""

    def __init__(self, terminated: bool = False) -> None:
        super().__init__()
        self.terminated = terminated


# The longest wait Python's timers take (threading.TIMEOUT_MAX, about 292 years): a longer time
# limit would kill the timer thread and silently lift the limit.
LONGEST_TIME_LIMIT = 9_223_372_036.0


def time_limit_problem(seconds: object) -> str | None:
    """Why ``seconds`` is no time limit (None when it is one: a finite number above 0 and at most
    :data:`LONGEST_TIME_LIMIT`)."""
    import math

    if isinstance(seconds, bool) or not isinstance(seconds, (int, float)) or not math.isfinite(seconds) or seconds <= 0:
        return f"give a positive number of seconds, not {seconds!r}"
    if seconds > LONGEST_TIME_LIMIT:
        return f"give at most {LONGEST_TIME_LIMIT:.0f} seconds (about 292 years), not {seconds:g}"
    return None
