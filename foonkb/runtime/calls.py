"""The Python API's calls (:mod:`foonkb.api`): a path argument checked, one call at a time."""

from __future__ import annotations

import functools
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import duckdb

from foonkb.runtime.database import one_line
from foonkb.runtime.errors import FoonkbError

F = TypeVar("F", bound=Callable[..., Any])


def path_argument(what: str, value: object) -> str | Path:
    """``value`` when it is a path (a non-empty str or a PathLike giving one), else a FoonkbError
    naming ``what`` (a TypeError from deep inside before: ``kb.load(None)``, ``kb.validate(5)``)."""
    if isinstance(value, (str, os.PathLike)) and isinstance(os.fspath(value), str) and os.fspath(value):
        return value  # type: ignore[return-value]
    raise FoonkbError(f"{what}: give a file or folder path (a str or Path), not {value!r}")


def one_call_at_a_time(method: F) -> F:
    """A method of the knowledge base: calls from several threads take turns (one DuckDB
    connection runs one query at a time); after :meth:`KnowledgeBase.close`, or on a DuckDB error
    (a table of foonkb's dropped by hand, say), a :class:`FoonkbError` in one line (but for the
    command's knowledge base, whose command reports it)."""

    @functools.wraps(method)
    def wrapper(self: Any, *args: Any, **kwargs: Any) -> Any:
        with self._lock:
            if self._closed:
                raise FoonkbError(f"{self.name}: this knowledge base is closed (connect again)")
            try:
                return method(self, *args, **kwargs)
            except duckdb.Error as error:
                if isinstance(error, duckdb.InterruptException) or self._command:
                    raise  # Ctrl-C; the command's knowledge base: the command says it
                raise FoonkbError(f"{method.__name__}: {self.name}: {one_line(error)}") from None

    return wrapper  # type: ignore[return-value]
