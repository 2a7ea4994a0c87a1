"""The report: figures of the whole pipeline, over every stage (``foonkb report``): the
knowledge base, the strategies side by side as in the paper's Table 1, adaptation.
"""

from __future__ import annotations

import importlib
from typing import Any

# Where each public name lives; imported on first use, so that one module of the stage does not
# import the whole stage.
_PUBLIC = {
    "write_report": "report",
}

__all__ = sorted(_PUBLIC)  # noqa: PLE0605 -- a list, made from the lazy names above


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
