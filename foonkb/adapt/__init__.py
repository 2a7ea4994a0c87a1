"""The adapt stage: a recipe (ingredients and a dish) onto the FOON, as a task tree for that
recipe (``foonkb adapt``), with the lexicon and the analogies it matches by.
"""

from __future__ import annotations

import importlib
from typing import Any

# Where each public name lives; imported on first use, so that one module of the stage does not
# import the whole stage.
_PUBLIC = {
    "Adapter": "adapt",
    "adapt_recipes": "adapt",
}

__all__ = sorted(_PUBLIC)  # noqa: PLE0605 -- a list, made from the lazy names above


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
