"""What the optimal strategies' program reads (:mod:`foonkb.plan.optimal`): each goal's candidate
steps (:class:`Candidate`, from ``queries/plan/optimal_candidates.sql``), written as the facts of
``rules/optimal_tree.lp`` (:func:`facts_text`), and the order in which a chosen tree's steps are
written (:func:`order_steps`)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import duckdb

from foonkb.plan.exact import exact_rate, log_weight
from foonkb.plan.human_helper import HUMAN, ROBOT, HumanHelper
from foonkb.runtime.resources import closure_rows


@dataclass(frozen=True)
class Candidate:
    """A candidate step: a feasible unit in the goal's backward closure."""

    unit_id: int
    rate: Fraction | None  # the motion's success rate, exactly as written; None when unrated
    n_inputs: int
    makes: tuple[int, ...]
    needs: tuple[int, ...]  # required objects the kitchen does not have
    motion: str = ""
    human_rate: Fraction | None = None  # with a helper: the human's rate at it (None: cannot)

    def actors(self, helper: bool) -> list[tuple[str, Fraction | None]]:
        """Who may do this step, each with their rate (None: unrated, probability 0)."""
        if not helper:
            return [(ROBOT, self.rate)]
        return [(actor, rate) for actor, rate in ((ROBOT, self.rate), (HUMAN, self.human_rate)) if rate is not None]

    def rate_of(self, actor: str) -> Fraction | None:
        return self.human_rate if actor == HUMAN else self.rate


def candidates(
    con: duckdb.DuckDBPyConnection, goals: Sequence[int], helper: HumanHelper | None = None
) -> dict[int, list[Candidate]]:
    """The candidate steps of each goal (``queries/plan/optimal_candidates.sql``, one query for all),
    with the helper's rate at each (when there is a helper)."""
    found: dict[int, list[Candidate]] = {goal: [] for goal in goals}
    rows = closure_rows(con, "plan/optimal_candidates.sql", {"goals": list(found)})
    for object_id, unit_id, rate, n_inputs, makes, needs, motion in rows:
        human = helper.rate_for(motion) if helper is not None else None
        found[object_id].append(
            Candidate(unit_id, exact_rate(rate), n_inputs, tuple(makes), tuple(needs), motion, human)
        )
    return found


def rate_classes(steps: Sequence[Candidate], helper: bool = False) -> list[Fraction]:
    """The distinct rates of the candidates' actors, lowest first: class C of
    ``rated(U, A, W, C)`` is the C-th."""
    return sorted({rate for s in steps for _, rate in s.actors(helper) if rate is not None})


def facts_text(goal: int, steps: Sequence[Candidate], objective: str, helper: bool = False) -> str:
    """The facts of ``rules/optimal_tree.lp`` for one goal (see the program's header); ``objective``
    is a strategy name or ``with-human``; ``helper``: the human may do steps too."""
    classes = {rate: index for index, rate in enumerate(rate_classes(steps, helper))}
    lines = [f"goal({goal}).", f"objective({objective.replace('-', '_')}).", f"candidates({len(steps)})."]
    for rank, step in enumerate(sorted(steps, key=lambda s: s.unit_id), start=1):
        u = step.unit_id
        lines.append(f"unit({u}). rank({u},{rank}). inputs({u},{step.n_inputs}).")
        lines.extend(f"makes({u},{o})." for o in step.makes)
        lines.extend(f"needs({u},{o})." for o in step.needs)
        for actor, rate in step.actors(helper):
            if rate is None:
                lines.append(f"unrated({u},{actor}).")
            else:
                lines.append(f"rated({u},{actor},{log_weight(rate)},{classes[rate]}).")
    if helper:
        lines.append("helper.")
        lines.extend(_swap_facts(steps))
    return "\n".join(lines) + "\n"


def _swap_facts(steps: Sequence[Candidate]) -> list[str]:
    """``profile``, ``swap_gains`` and ``swap_ties`` (see the program): exact comparisons of rate pairs."""
    pairs = sorted({(s.rate, s.human_rate) for s in steps if s.rate is not None and s.human_rate is not None})
    index = {pair: n for n, pair in enumerate(pairs)}
    lines = [
        f"profile({s.unit_id},{index[(s.rate, s.human_rate)]})."
        for s in steps
        if s.rate is not None and s.human_rate is not None
    ]
    for p in pairs:
        for q in pairs:
            kept, swapped = p[1] * q[0], p[0] * q[1]  # human at P and robot at Q; the other way round
            if swapped >= kept:
                lines.append(f"swap_{'gains' if swapped > kept else 'ties'}({index[p]},{index[q]}).")
    return lines


def order_steps(steps: Sequence[Candidate]) -> list[Candidate]:
    """The steps in rounds within the tree (a step runs one round after what it needs is made),
    then by unit id: an order that replays, whatever depth the rules gave each unit elsewhere."""
    made: set[int] = set()
    waiting = sorted(steps, key=lambda s: s.unit_id)
    ordered: list[Candidate] = []
    while waiting:
        ready = [s for s in waiting if all(o in made for o in s.needs)]
        if not ready:  # cannot happen for a model of the program; keep what is left in id order
            return ordered + waiting
        ordered.extend(ready)
        for step in ready:
            made.update(step.makes)
        waiting = [s for s in waiting if s not in ready]
    return ordered
