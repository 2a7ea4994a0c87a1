"""Errors of the Datalog stages: ``PROGRAM:LINE: message``, like every foonkb input error."""

from __future__ import annotations

from foonkb.errors import InputError


class DatalogError(InputError):
    """A program the engine rejects: syntax, an undeclared relation, a wrong arity, an ungrounded
    variable, negation through recursion, an unsupported construct, or unreadable facts."""
