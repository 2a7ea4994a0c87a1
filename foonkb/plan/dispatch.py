"""The strategy dispatch: which solver answers each strategy, for the goals that need a tree.

* the greedy families (``idfs``, ``h1``, ``h2`` and the paper's): ``queries/plan/tree.sql``, from
  the choice tables ``foonkb derive`` stored;
* the optimal ones and ``with-human``: clingo (:func:`foonkb.plan.optimal.solve_many`);
* ``pddl`` and ``pddl-costs``: Fast Downward (:func:`foonkb.plan.pddl.solve_many`).

The planner (:class:`foonkb.plan.planner.Planner`) sits above it and assembles the trees; the solvers sit
below it and know nothing of the planner, so no solver imports the module that calls it.
"""

from __future__ import annotations

from collections.abc import Sequence

import duckdb

from foonkb.plan import optimal, pddl
from foonkb.plan.optimal import HumanHelper, Optimum
from foonkb.plan.strategies import (
    OPTIMAL_STRATEGIES,
    PAPER_STRATEGIES,
    PDDL_COSTS,
    PDDL_STRATEGIES,
    WITH_HUMAN,
)
from foonkb.plan.trees import Goal
from foonkb.runtime.resources import query_text


def tree_units(
    con: duckdb.DuckDBPyConnection,
    goals: Sequence[Goal],
    strategy: str,
    time_limit: float,
    helper: HumanHelper | None,
) -> tuple[dict[int, list[int]], dict[int, Optimum | None]]:
    """The units of each goal's tree in the order written, and the solver's answer (optimal and
    PDDL strategies), by goal object id, for ``goals`` (each once, each one that needs a tree)."""
    wanted = [goal.object_id for goal in goals]
    units: dict[int, list[int]] = {i: [] for i in wanted}
    optima: dict[int, Optimum | None] = {}
    if not wanted:
        return units, optima
    if strategy in OPTIMAL_STRATEGIES or strategy == WITH_HUMAN:
        optima = optimal.solve_many(con, wanted, strategy, time_limit, helper)
        for object_id, optimum in optima.items():
            units[object_id] = list(optimum.unit_ids) if optimum is not None else []
    elif strategy in PDDL_STRATEGIES:
        for object_id, (problem, solution) in pddl.solve_many(con, goals, strategy == PDDL_COSTS, time_limit).items():
            optima[object_id] = Optimum(
                strategy, solution.unit_ids, solution.solvable is not None, None, len(problem.actions), solution.seconds
            )
            units[object_id] = list(solution.unit_ids)
    else:
        rows = con.execute(
            query_text("plan/tree.sql"), {"goals": wanted, "strategy": strategy, "search_order": strategy in PAPER_STRATEGIES}
        ).fetchall()
        for object_id, unit_id, _, _ in rows:
            units[object_id].append(unit_id)
    return units, optima
