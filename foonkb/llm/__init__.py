"""Task trees an LLM wrote: checked against the knowledge base (``foonkb check``) and
consolidated into it (``foonkb consolidate``).
"""

from __future__ import annotations

import importlib
from typing import Any

# Where each public name lives; imported on first use, so that one module of the stage does not
# import the whole stage.
_PUBLIC = {
    "Consolidator": "consolidate",
    "check_candidates": "check",
}

__all__ = sorted(_PUBLIC)  # noqa: PLE0605 -- a list, made from the lazy names above


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
