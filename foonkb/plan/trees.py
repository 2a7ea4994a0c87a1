"""The records of a task tree: a goal, its steps and the tree a strategy answers.

The planner (:mod:`foonkb.plan.planner`) and the solvers under its strategy dispatch
(:mod:`foonkb.plan.dispatch`: clingo in :mod:`foonkb.plan.optimal`, Fast Downward in :mod:`foonkb.plan.pddl`) all
speak in these, and read objects from the base tables with :func:`read_objects`.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, field

import duckdb

from foonkb.foon.model import FoonObject, TreeStep
from foonkb.foon.writers import foon_text
from foonkb.plan.exact import exact_probability
from foonkb.plan.optimal import HUMAN, ROBOT, HumanHelper, Optimum
from foonkb.runtime.resources import query_text


@dataclass(frozen=True)
class Goal:
    """A goal object of the knowledge base: ``object_id`` its object (``objects.object_id``),
    ``goal_id`` the first line of the goals file that names it (``goals.goal_id``), None for an
    object no goal names."""

    object_id: int
    obj: FoonObject
    goal_id: int | None = None

    @property
    def label(self) -> str:
        return self.obj.label


@dataclass(frozen=True)
class Step(TreeStep):
    """One functional unit of a task tree, as the planner gives it (a :class:`TreeStep`)."""

    unit_id: int
    depth: int | None  # the round it can run in at the earliest; None when not feasible
    success_rate: float | None  # the rate of whoever does it (the robot's: motion.txt); None when unrated
    n_inputs: int  # input objects as written
    by: str = ROBOT  # who does it: "robot", or "human" where planned with a human helper
    # The objects' ids (objects.object_id), side by side with inputs and outputs; None for an
    # object the knowledge base does not hold (a step cloned for a new ingredient).
    input_ids: tuple[int | None, ...] = ()
    output_ids: tuple[int | None, ...] = ()


@dataclass(frozen=True)
class TaskTree:
    """What a strategy answers for a goal: the steps in the order written, and where the goal stands.

    ``steps`` is empty when the goal is in the kitchen, and under the default family when the goal
    is unreachable (``reachable`` false); paper strategies return their tree regardless.
    """

    goal: Goal
    strategy: str
    steps: tuple[Step, ...]
    in_kitchen: bool
    reachable: bool
    depth: int | None
    blocked: tuple[FoonObject, ...] = field(default=())
    optimum: Optimum | None = None  # what the solver proved, for the optimal strategies
    blocked_ids: tuple[int, ...] = ()  # the blocked objects' ids, side by side with blocked

    @functools.cached_property
    def success_probability(self) -> float:
        """The product of the steps' motion success rates (an unrated motion counts 0; no steps: 1),
        computed exactly and rounded once, so equal sets of steps give equal figures in any order."""
        return float(exact_probability([step.success_rate for step in self.steps]))

    @property
    def human_steps(self) -> int:
        """Steps the human helper does (0 without one)."""
        return sum(step.by == HUMAN for step in self.steps)

    @property
    def total_inputs(self) -> int:
        """Input objects over all steps, as written (the global form of H2's measure)."""
        return sum(step.n_inputs for step in self.steps)

    @functools.cached_property
    def lines(self) -> int:
        """Lines of the paper's output file for this tree (Table 1)."""
        return len(self.text().splitlines())

    @property
    def helper(self) -> HumanHelper | None:
        """The human helper the tree was planned with (None: the robot alone)."""
        return self.optimum.helper if self.optimum is not None else None

    def text(self) -> str:
        """The tree in the paper's output file format; planned with a helper, each step opens with
        a ``#`` line saying who does it."""
        notes = None
        if self.helper is not None:
            notes = [
                f"step {n}: by the {step.by} (success rate {_rate_text(step.success_rate)})"
                for n, step in enumerate(self.steps, start=1)
            ]
        return foon_text(((step.inputs, step.motion, step.outputs) for step in self.steps), notes)


def _rate_text(rate: float | None) -> str:
    return "none" if rate is None else f"{rate:g}"


def read_objects(con: duckdb.DuckDBPyConnection, ids: Sequence[int]) -> dict[int, FoonObject]:
    """The objects of ``ids`` that exist, by id, from the base tables (``queries/plan/objects.sql``)."""
    return {
        object_id: FoonObject(label, tuple(states), tuple(ingredients), container)
        for object_id, label, states, ingredients, container in con.execute(query_text("plan/objects.sql"), {"objects": list(ids)}).fetchall()
    }
