"""foonkb: a relational and Datalog knowledge base for FOON task tree retrieval.

One import for notebooks (:mod:`foonkb.api`)::

    import foonkb
    kb = foonkb.connect("universal.duckdb")
    kb.load("../shared/foon/universal"); kb.derive()
    kb.plan("greek salad", strategy="fewest-units")

The pipeline, one stage per module:

* ``foonkb.loader`` — parse FOON files (text and JSON forms), normalise objects and units by the
  reference identity rules, store them as relational facts in a DuckDB file;
* ``foonkb.datalog`` — run the Soufflé programs in ``rules/`` on the real ``souffle`` binary or on
  the embedded DuckDB engine;
* ``foonkb.derive.derive`` — run ``rules/`` over a loaded knowledge base and store the derived relations;
* ``foonkb.plan.planner``, ``foonkb.plan.optimal`` — task trees by SQL (greedy) and by clingo (optimal);
* ``foonkb.plan.replay`` — the independent replay of any tree from the kitchen;
* ``foonkb.render.answer`` — one goal's answer: tree, replay, and why not;
* ``foonkb.cli`` — the ``foonkb`` command.
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"
__all__ = ["STRATEGIES", "Answer", "FoonkbError", "KnowledgeBase", "connect"]


def __getattr__(name: str) -> Any:
    # Imported on first use, so the command line starts without loading DuckDB and the planner.
    if name in ("connect", "KnowledgeBase"):
        from foonkb import api

        return getattr(api, name)
    if name == "Answer":
        from foonkb.render.answer import Answer

        return Answer
    if name == "STRATEGIES":
        from foonkb.plan.strategies import STRATEGIES

        return STRATEGIES
    if name == "FoonkbError":
        from foonkb.runtime.errors import FoonkbError

        return FoonkbError
    raise AttributeError(f"module 'foonkb' has no attribute {name!r}")
