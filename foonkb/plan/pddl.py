"""FOON planning problems as PDDL, and Fast Downward as a solver (``foonkb pddl``, ``plan -s pddl``).

A goal's problem (:func:`goal_problem`): every functional unit of its backward closure
(``queries/pddl/closure.sql``) is an action with no parameters; its preconditions are the objects
the unit requires (the rules' ``required``: what the replay checks), its effects the objects it
makes (``produces``); FOON's reachability is monotone, so nothing is deleted. Each object is a
constant ``oN`` (N its object id) of the domain and ``(available oN)`` says it is there; the
kitchen's objects are the initial state and the goal object the goal. With ``costs``, each action
costs ``round(COST_SCALE * -ln(rate))`` of its motion's success rate (a rate of 1 costs 0; an
unrated motion :data:`UNRATED_COST`), so a cheapest plan is a most reliable one up to that
rounding. Comments name every unit and object.

:func:`solve` runs Fast Downward's own driver (translator, then A* with the admissible LM-cut
heuristic and stubborn-set pruning: an optimal plan, or a proof that there is none) from the ``up-fast-downward`` package
of the ``planning`` extra, and maps the plan back to unit ids in the order it runs them.
"""

from __future__ import annotations

import math
import subprocess
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import duckdb

from foonkb.foon.model import FoonObject
from foonkb.plan.trees import Goal, read_objects
from foonkb.runtime.errors import FoonkbError
from foonkb.runtime.resources import closure_rows, query_text

COST_SCALE = 1000  # action cost = round(COST_SCALE * -ln(success rate))
UNRATED_COST = 1_000_000  # a motion motion.txt does not rate (success 0): only when nothing else will do
# Optimal: A* with the admissible LM-cut heuristic. FOON's problems have no deletes, so the order
# of independent steps does not matter: stubborn sets prune those orders (a safe partial-order
# reduction; optimality is kept). Without them, a 46-step goal (beef stroganoff) ran past 200 s.
SEARCH = "astar(lmcut(), pruning=atom_centric_stubborn_sets())"
INSTALL_HINT = (
    "Fast Downward is not installed: from a clone of foonkb, .venv/bin/pip install -e '.[planning]' "
    "(unified-planning and up-fast-downward)"
)


@dataclass(frozen=True)
class Action:
    """One unit as a PDDL action."""

    unit_id: int
    motion: str
    success_rate: float | None
    requires: tuple[int, ...]  # object ids
    makes: tuple[int, ...]

    @property
    def name(self) -> str:
        return f"u{self.unit_id}"

    def cost(self) -> int:
        if self.success_rate is None or self.success_rate <= 0:
            return UNRATED_COST
        return round(COST_SCALE * -math.log(self.success_rate))


@dataclass(frozen=True)
class Problem:
    """A goal's planning problem: its actions, the kitchen objects it starts from, the objects."""

    name: str  # a PDDL name for the domain and problem
    goal: int  # object id
    actions: tuple[Action, ...]
    initial: tuple[int, ...]  # kitchen objects among the actions' preconditions (and the goal, if the kitchen has it)
    objects: dict[int, FoonObject]  # every object the problem mentions
    costs: bool

    def domain_text(self) -> str:
        """``domain.pddl``."""
        requirements = ":strips :action-costs" if self.costs else ":strips"
        lines = [
            f"; The FOON planning domain of {self.objects[self.goal].describe()} (object {self.goal}), by foonkb.",
            "; One action per functional unit of the goal's backward closure: preconditions, the objects",
            "; it requires; effects, the objects it makes (reachability is monotone: no deletes).",
        ]
        if self.costs:
            lines.append(
                f"; Action cost: round({COST_SCALE} * -ln(success rate of the unit's motion)); "
                f"an unrated motion costs {UNRATED_COST}."
            )
        lines += [f"(define (domain {self.name})", f"  (:requirements {requirements})", "  (:constants"]
        lines += [f"    o{object_id} ; {obj.describe()}" for object_id, obj in sorted(self.objects.items())]
        lines += ["  )", "  (:predicates (available ?x))"]
        if self.costs:
            lines.append("  (:functions (total-cost) - number)")
        for action in self.actions:
            rate = "unrated" if action.success_rate is None else f"success rate {action.success_rate:g}"
            lines.append(f"  ; unit {action.unit_id}: {action.motion} ({rate})")
            lines.append(f"  (:action {action.name}")
            lines.append("    :parameters ()")
            if action.requires:
                lines.append(f"    :precondition (and {' '.join(f'(available o{o})' for o in action.requires)})")
            effects = [f"(available o{o})" for o in action.makes]
            if self.costs:
                effects.append(f"(increase (total-cost) {action.cost()})")
            lines.append(f"    :effect (and {' '.join(effects)}))")
        lines.append(")")
        return "\n".join(lines) + "\n"

    def problem_text(self) -> str:
        """``problem.pddl``."""
        lines = [
            f"; The kitchen and the goal {self.objects[self.goal].describe()}, by foonkb.",
            f"(define (problem {self.name}-problem)",
            f"  (:domain {self.name})",
            "  (:init",
        ]
        lines += [f"    (available o{o}) ; {self.objects[o].describe()}" for o in self.initial]
        if self.costs:
            lines.append("    (= (total-cost) 0)")
        lines += ["  )", f"  (:goal (available o{self.goal}))"]
        if self.costs:
            lines.append("  (:metric minimize (total-cost))")
        lines.append(")")
        return "\n".join(lines) + "\n"

    def write(self, folder: Path) -> None:
        """``domain.pddl`` and ``problem.pddl`` into ``folder`` (which exists)."""
        (folder / "domain.pddl").write_text(self.domain_text(), encoding="utf-8")
        (folder / "problem.pddl").write_text(self.problem_text(), encoding="utf-8")


def goal_problem(con: duckdb.DuckDBPyConnection, goal: Goal, costs: bool = False) -> Problem:
    """The planning problem of ``goal`` (see the module documentation)."""
    rows = closure_rows(con, "pddl/closure.sql", {"goal": goal.object_id})
    actions = tuple(Action(u, motion, rate, tuple(req or ()), tuple(made or ())) for u, motion, rate, req, made in rows)
    mentioned = {goal.object_id} | {o for a in actions for o in a.requires + a.makes}
    initial = tuple(o for (o,) in con.execute(query_text("pddl/kitchen.sql"), {"objects": sorted(mentioned)}).fetchall())
    return Problem(_pddl_name(goal.label), goal.object_id, actions, initial, read_objects(con, sorted(mentioned)), costs)


def _pddl_name(text: str) -> str:
    """A PDDL name (a letter, then letters, digits, - and _) for a domain from a goal's label."""
    cleaned = "".join(c if c.isascii() and (c.isalnum() or c in "-_") else "-" for c in text.lower()).strip("-_")
    return "foon-" + (cleaned or "goal")


@dataclass(frozen=True)
class Solution:
    """What Fast Downward answered: a plan (unit ids in the order it runs them), or none."""

    unit_ids: tuple[int, ...]
    solvable: bool | None  # False: proven unsolvable; None: stopped (time or memory) before an answer
    cost: int | None  # the plan's cost (its length without costs)
    seconds: float


def downward_driver() -> Path:
    """Fast Downward's driver script, from the ``up-fast-downward`` package (the ``planning`` extra)."""
    try:
        import up_fast_downward
    except ImportError:
        raise FoonkbError(INSTALL_HINT) from None
    driver = Path(up_fast_downward.__file__).parent / "downward" / "fast-downward.py"
    if not driver.is_file():
        raise FoonkbError(f"{driver}: Fast Downward's driver is missing from up-fast-downward; reinstall it ({INSTALL_HINT})")
    return driver


def solve(problem: Problem, time_limit: float) -> Solution:
    """An optimal plan of ``problem`` by Fast Downward (translator, then :data:`SEARCH`)."""
    driver = downward_driver()
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="foonkb-pddl-") as work:
        folder = Path(work)
        problem.write(folder)
        command = [
            sys.executable, str(driver), "--plan-file", str(folder / "plan"),
            "--search-time-limit", f"{max(1, math.ceil(time_limit))}s",
            str(folder / "domain.pddl"), str(folder / "problem.pddl"), "--search", SEARCH,
        ]
        done = subprocess.run(command, cwd=folder, capture_output=True, text=True, check=False)
        seconds = time.perf_counter() - started
        if done.returncode in (10, 11):  # TRANSLATE_UNSOLVABLE, SEARCH_UNSOLVABLE
            return Solution((), False, None, seconds)
        if done.returncode in (12, 22, 23, 24):  # unsolved within the limits
            return Solution((), None, None, seconds)
        if done.returncode != 0:
            last = (done.stderr.strip() or done.stdout.strip()).splitlines()
            raise FoonkbError(f"Fast Downward failed (exit status {done.returncode}): {last[-1] if last else 'no output'}")
        return _read_plan((folder / "plan").read_text(encoding="utf-8"), seconds)


def _read_plan(text: str, seconds: float) -> Solution:
    """Fast Downward's plan file: one ``(uN)`` per line, then ``; cost = C (unit cost|general cost)``."""
    units, cost = [], None
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("(u") and line.endswith(")"):
            units.append(int(line[2:-1]))
        elif line.startswith("; cost ="):
            cost = int(line.split("=")[1].split()[0])
    return Solution(tuple(units), True, cost, seconds)


def solve_many(con: duckdb.DuckDBPyConnection, goals: Sequence[Goal], costs: bool, time_limit: float) -> dict[int, tuple[Problem, Solution]]:
    """Each goal's problem and Fast Downward's answer, by goal object id."""
    downward_driver()  # one line naming the install, before any work
    answers = {}
    for goal in goals:
        problem = goal_problem(con, goal, costs)
        answers[goal.object_id] = (problem, solve(problem, time_limit))
    return answers
