"""The proven choice of a consolidated tree's steps (``rules/consolidate_optimal.lp``, clingo).

``foonkb consolidate`` builds trees greedily (:mod:`foonkb.llm.consolidate`); this module takes the
best of them (the greedy tree) and the pool of steps of every tree built for the recipe that
``check`` found no defect in, and asks the solver which step of the pool makes each object the tree
needs: every object the greedy tree makes, and whatever a chosen step takes in that is not given.
The tree must replay and bring every listed ingredient to the dish; among such trees it has the
fewest steps not from the candidates, then the most candidate agreement, then the cheapest
motions (:data:`OBJECTIVE`). The answer says whether the search was exhausted within the time
limit (proven optimal) or not (the best tree found so far, or none).
"""

from __future__ import annotations

import functools
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from foonkb.foon.model import FoonObject, ObjectKey
from foonkb.plan.optimal import _clingo, solve_interruptibly
from foonkb.plan.replay import required_inputs
from foonkb.runtime.errors import FoonkbError
from foonkb.runtime.resources import rules_text

PROGRAM = "consolidate_optimal.lp"
OBJECTIVE = ("every needed object made and every listed ingredient in the dish; then the fewest steps not from "
             "the candidates, the most candidate agreement, the cheapest motions")
COST_SCALE = 1000  # a motion's cost as a whole number for the solver
DEFAULT_TIME_LIMIT = 2.0  # seconds per recipe


@dataclass(frozen=True)
class PoolStep:
    """A step the solver may choose: its motion, objects and candidates."""

    motion: str
    inputs: tuple[FoonObject, ...]
    outputs: tuple[FoonObject, ...]
    candidates: tuple[int, ...]
    greedy: bool  # a step of the greedy tree


@dataclass(frozen=True)
class Choice:
    """What the solver chose: the pool's steps (indices), whether it proved them best, and why not."""

    steps: tuple[int, ...] | None  # None: no tree found (unsatisfiable, or out of time before one)
    last: int | None  # the dish's step
    proven: bool
    note: str


@functools.cache
def _program() -> str:
    return rules_text(PROGRAM)


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def facts_text(pool: Sequence[PoolStep], goal: FoonObject, listed: Sequence[str], given: Callable[[FoonObject], bool],
               utensils: frozenset[str], cost: Mapping[str, float]) -> str:
    """The facts of ``rules/consolidate_optimal.lp`` for one recipe (its comments say what each is)."""
    ids: dict[ObjectKey, int] = {}

    def oid(obj: FoonObject) -> int:
        return ids.setdefault(obj.key, len(ids) + 1)

    lines = [f"goal({oid(goal)})."]
    lines.extend(f"dish({_quote(x)})." for x in dict.fromkeys((goal.label, *goal.ingredients)))
    lines.extend(f"listed({_quote(x)})." for x in dict.fromkeys(listed))
    kept: set[int] = set()
    for s, step in enumerate(pool):
        lines.append(f"step({s}). cost({s},{round(cost.get(step.motion, 1.0) * COST_SCALE)}).")
        if step.candidates:
            lines.append(f"from_candidates({s}). agreement({s},{len(step.candidates)}).")
        made = [o for o in step.outputs if not o.is_bare_tool]
        for obj in made:
            lines.append(f"makes({s},{oid(obj)}).")
            if given(obj):
                lines.append(f"given({oid(obj)}).")
        for obj in required_inputs(step.inputs, utensils):
            if not given(obj):
                lines.append(f"needs({s},{oid(obj)}).")
        for obj in (*step.inputs, *step.outputs):
            lines.extend(f"holds({s},{_quote(obj.label)},{_quote(x)})." for x in obj.ingredients)
        if step.greedy:
            lines.append(f"greedy({s}).")
            kept.update(oid(o) for o in made if not given(o))
    lines.extend(f"kept({o})." for o in sorted(kept))
    return "\n".join(lines) + "\n"


def choose(facts: str, time_limit: float = DEFAULT_TIME_LIMIT) -> Choice:
    """Solve; the best model's steps, and whether the search was exhausted before ``time_limit``."""
    clingo = _clingo()
    messages: list[str] = []
    control = clingo.Control(["--opt-mode=opt", "--warn=none"], logger=lambda _c, m: messages.append(" ".join(m.split())))
    try:
        control.add("base", [], _program())
        control.add("base", [], facts)
        control.ground([("base", [])])
    except RuntimeError as error:
        raise FoonkbError(f"clingo failed on rules/{PROGRAM}: {messages[0] if messages else error}") from None
    best: list[Any] = [None]
    deadline = time.perf_counter() + time_limit

    def on_model(model: Any) -> bool:
        best[0] = model.symbols(shown=True)
        return time.perf_counter() < deadline

    timer = threading.Timer(time_limit, control.interrupt)  # as foonkb.plan.optimal does
    timer.daemon = True
    try:
        timer.start()
        result = solve_interruptibly(control, on_model)
    except RuntimeError as error:
        raise FoonkbError(f"clingo failed solving rules/{PROGRAM}: {error}") from None
    finally:
        timer.cancel()
        if timer.is_alive():
            timer.join()
    exhausted = bool(not result.interrupted and result.exhausted)
    if best[0] is None:
        note = ("no tree meets the hard constraints" if exhausted else
                f"the solver found no tree within {time_limit:g} s")
        return Choice(None, None, False, note)
    steps = tuple(sorted(s.arguments[0].number for s in best[0] if s.match("use", 1)))
    last = next(s.arguments[0].number for s in best[0] if s.match("last", 1))
    note = "proven optimal" if exhausted else f"the solver ran out of time ({time_limit:g} s): the best tree it found, not proven"
    return Choice(steps, last, exhausted, note)
