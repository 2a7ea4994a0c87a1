"""Under every stage: the database file, signals and interrupts, leftovers of killed
processes, the package's own files, errors, text files, progress bars, table comments, and
the freshness of what was derived (the base tables' fingerprint, every stale mark).
"""

from __future__ import annotations

import importlib
from typing import Any

# Where each public name lives; imported on first use, so that one module of the stage does not
# import the whole stage.
_PUBLIC = {
    "FoonkbError": "errors",
    "InputError": "errors",
}

__all__ = sorted(_PUBLIC)  # noqa: PLE0605 -- a list, made from the lazy names above


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
