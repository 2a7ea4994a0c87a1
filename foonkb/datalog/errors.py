"""Errors of the Datalog stages: ``PROGRAM:LINE: message``, like every foonkb input error."""

from __future__ import annotations

from pathlib import Path

from foonkb.runtime.errors import InputError


class DatalogError(InputError):
    """A program the engine rejects: syntax, an undeclared relation, a wrong arity, an ungrounded
    variable, negation through recursion, an unsupported construct, or unreadable facts."""


def program_name(path: Path) -> str:
    """How errors name a ``.dl`` file: as given, or by its name alone in the current folder."""
    return path.name if path.parent == Path(".") else str(path)
