"""What foonkb shows and writes: a goal's answer and its forms (text, JSON, HTML, DOT,
Markdown), the HTML view and its static files, DOT drawings, exports, Markdown tables, the
schema page, output folders.
"""

from __future__ import annotations

import importlib
from typing import Any

# Where each public name lives; imported on first use, so that one module of the stage does not
# import the whole stage.
_PUBLIC = {
    "Answer": "answer",
}

__all__ = sorted(_PUBLIC)  # noqa: PLE0605 -- a list, made from the lazy names above


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
