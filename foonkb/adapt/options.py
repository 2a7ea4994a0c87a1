"""The options of adapting, one record for both faces (``foonkb adapt``'s options and
:meth:`foonkb.api.KnowledgeBase.adapt`'s keywords), and the one place an :class:`Adapter` is
made from them."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

import duckdb

from foonkb.adapt.adapt import Adapter
from foonkb.plan.planner import Planner
from foonkb.plan.strategies import (
    DEFAULT_ADAPT_DESIGN,
    DEFAULT_ADAPT_STRATEGY,
    DEFAULT_MAX_ADDED_STEPS,
    DEFAULT_THRESHOLD,
    DEFAULT_TIME_LIMIT,
)
from foonkb.runtime.errors import FoonkbError


@dataclass(frozen=True)
class AdaptOptions:
    """How trees are adapted: ``strategy`` plans the reference dish's and added ingredients' trees
    (``-s``); ``threshold``: the Jaro-Winkler similarity at which labels match when the dish is
    chosen; ``time_limit``: seconds per tree of an optimal strategy; ``max_added_steps``: the most
    steps an added ingredient may take; ``cook_brings``: False is ``--kitchen-only``; ``level``: the
    level of detail an ingredient is matched at (1, 2, 3); ``design``: skeleton or edit."""

    strategy: str = DEFAULT_ADAPT_STRATEGY
    threshold: float = DEFAULT_THRESHOLD
    time_limit: float = DEFAULT_TIME_LIMIT
    max_added_steps: int = DEFAULT_MAX_ADDED_STEPS
    cook_brings: bool = True
    level: int = 1
    design: str = DEFAULT_ADAPT_DESIGN

    def __post_init__(self) -> None:
        steps = self.max_added_steps
        if isinstance(steps, bool) or not isinstance(steps, int) or steps < 0:
            raise FoonkbError(f"max_added_steps: give a whole number of steps, 0 or more, not {steps!r}")

    @classmethod
    def of(cls, what: str, options: Mapping[str, Any]) -> AdaptOptions:
        """The record from keywords, an unknown one a FoonkbError naming ``what`` (not a TypeError)."""
        unknown = set(options) - {f.name for f in fields(cls)}
        if unknown:
            raise FoonkbError(f"{what}: unknown option(s) {', '.join(sorted(unknown))}")
        return cls(**options)

    def adapter(self, con: duckdb.DuckDBPyConnection, planner: Planner) -> Adapter:
        """An adapter on ``con`` with these options, planning with ``planner`` from its kitchen."""
        return Adapter(
            con, planner, planner.kitchen(), self.strategy, self.threshold, self.time_limit, self.max_added_steps,
            cook_brings=bool(self.cook_brings), level=self.level, design=self.design,
        )
