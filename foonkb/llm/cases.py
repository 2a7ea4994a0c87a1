"""One recipe on its way through ``consolidate`` (:mod:`foonkb.llm.consolidate`): its candidates,
merges and network (``_Case``), and the trees built on each backbone (``_Build``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from foonkb.foon.model import FoonObject, ObjectKey
from foonkb.llm.check import (
    Candidate,
    Check,
)
from foonkb.llm.consolidation import (
    ConsolidatedStep,
    Merge,
    NetworkUnit,
    Origin,
    Repair,
)
from foonkb.llm.order import Instructions
from foonkb.loader.recipes import Recipe
from foonkb.plan.replay import Replay


@dataclass
class _Case:
    """One recipe on its way: its candidates, merges, network and the trees built so far."""

    recipe: Recipe
    paths: list[str]
    refused: list[str]
    candidates: dict[int, Candidate]  # by number
    merges: dict[str, Merge] = field(default_factory=dict)
    units: list[NetworkUnit] = field(default_factory=list)
    started: float = 0.0
    passing: int = 0
    instructions: Instructions | None = None
    lines: dict[Origin, int] = field(default_factory=dict)  # each candidate step's instruction line


@dataclass
class _Build:
    """A tree built on one backbone, and the repairs the check asked for."""

    case: _Case
    backbone: int
    drop: dict[Origin, str] = field(default_factory=dict)  # candidate steps dropped, and why
    undo: dict[tuple[Origin, ObjectKey], tuple[str, str, str]] = field(default_factory=dict)  # change undone
    steps: list[ConsolidatedStep] = field(default_factory=list)
    dropped: list[str] = field(default_factory=list)  # unlisted foods dropped
    brought: dict[ObjectKey, FoonObject] = field(default_factory=dict)
    repairs: list[Repair] = field(default_factory=list)
    goal: FoonObject | None = None
    check: Check | None = None
    replay: Replay | None = None
    out_of_order_before: int = 0  # pairs of steps against the instructions' order, as built

    @property
    def name(self) -> str:
        return f"{self.case.recipe.path} (consolidated on candidate {self.backbone})"




def _passes(build: _Build) -> bool:
    """The tree built replays, makes a dish, and check finds no defect in it."""
    return (build.replay is not None and build.replay.ok and build.goal is not None and build.check is not None
            and build.check.ok)
