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
    """Ctrl-C arrived while a commit was under way; the commit completed (what is on disk is new)."""
