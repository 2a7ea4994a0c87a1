"""The FOON format: the object and unit records, the text and JSON forms read and written,
and the side files (utensils, motion success rates). The loader, the planner and the replay
all read FOON through it.
"""

from __future__ import annotations

import importlib
from typing import Any

# Where each public name lives; imported on first use, so that one module of the stage does not
# import the whole stage.
_PUBLIC = {
    "FoonObject": "model",
    "ObjectKey": "model",
    "UnitOccurrence": "model",
    "foon_text": "writers",
}

__all__ = sorted(_PUBLIC)  # noqa: PLE0605 -- a list, made from the lazy names above


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
