"""The plan stage: task trees for goals.

:class:`.planner.Planner` answers a goal under a strategy; :mod:`.dispatch` hands each
strategy to its solver (``queries/plan/tree.sql`` for the greedy ones, clingo in
:mod:`.optimal`, Fast Downward in :mod:`.pddl`); :mod:`.trees` holds the records they all
speak in; :mod:`.additions` explains a goal the kitchen cannot reach; :mod:`.replay` checks
any tree from the kitchen, independently of the planner.
"""

from __future__ import annotations

import importlib
from typing import Any

# Where each public name lives; imported on first use, so that one module of the stage does not
# import the whole stage.
_PUBLIC = {
    "Goal": "trees",
    "Kitchen": "replay",
    "Planner": "planner",
    "STRATEGIES": "strategies",
    "Step": "trees",
    "TaskTree": "trees",
}

__all__ = sorted(_PUBLIC)  # noqa: PLE0605 -- a list, made from the lazy names above


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
