"""Optimal task trees: the provably best tree for a goal under one objective, by answer set programming.

``rules/optimal_tree.lp`` is the program (clingo); this module writes its facts from
``queries/plan/optimal_candidates.sql`` (the feasible units in the goal's backward closure), solves,
and reads back the chosen units. Three objectives, each a strategy of ``foonkb plan``:

* ``fewest-units``: the fewest functional units; ties: highest success probability, then ids;
* ``most-reliable``: the highest success probability (product of the steps' motion rates, the
  global form of H1); ties: fewer units, then ids;
* ``fewest-inputs``: the fewest input objects over all steps (the global form of H2); ties:
  highest success probability, then ids.

"Ids": among trees equal on everything else, the one using the lowest unit id where they differ.

Probabilities enter the solver as integer weights ``round(-ln(p) * SCALE)``. Rounding moves a
tree's weight by at most half a unit per step, so a tree ``T`` whose exact probability is at least
that of the solver's answer ``A`` has a weight at most ``w(A) + (|A| + |T|) / 2``. The exact
re-check enumerates the rate count vectors (how many steps of each distinct rate) of every tree
within that bound, with the measures above the probability fixed at their optimum, compares their
products exactly (rates as the decimal fractions ``motion.txt`` writes), and, unless the answer's
own vector is the only best one, solves again among the best vectors with the probability no
longer weighed. So the reported tree is optimal under the exact products, not the rounded ones.

The answer says what was proven: ``optimal`` is true only when every solve exhausted its search
within the time limit; otherwise the best tree found is returned with the solver's bound.
"""

from __future__ import annotations

import functools
import math
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import duckdb

from foonkb.errors import FoonkbError
from foonkb.resources import query_text, rules_text
from foonkb.strategies import DEFAULT_TIME_LIMIT, OPTIMAL_STRATEGIES

# The objective of each optimal strategy, as the program names it (objective(fewest_units)).
OBJECTIVES = {strategy: strategy.replace("-", "_") for strategy in OPTIMAL_STRATEGIES}
SCALE = 1_000_000  # log weights: round(-ln(p) * SCALE)
PROGRAM = "optimal_tree.lp"


@dataclass(frozen=True)
class Candidate:
    """A candidate step: a feasible unit in the goal's backward closure."""

    unit_id: int
    rate: Fraction | None  # the motion's success rate, exactly as written; None when unrated
    n_inputs: int
    makes: tuple[int, ...]
    needs: tuple[int, ...]  # required objects the kitchen does not have


@dataclass(frozen=True)
class Optimum:
    """What the solver answered for one goal and objective."""

    objective: str
    unit_ids: tuple[int, ...]  # the tree, in an order that replays (rounds within the tree, then id)
    proven: bool  # every solve exhausted its search within the time limit
    bound: float | None  # when not proven: the solver's bound (see bound_text); None if it gave none
    candidates: int  # candidate steps in the goal's backward closure
    seconds: float

    @property
    def found(self) -> bool:
        """False when the time limit passed before the solver found any tree."""
        return bool(self.unit_ids)

    @property
    def label(self) -> str:
        if not self.found:
            return "no tree found within the time limit"
        return "optimal (proven)" if self.proven else "best found, not proven optimal"

    def bound_text(self) -> str:
        """The solver's bound in the objective's terms, for a tree not proven optimal."""
        if self.bound is None:
            return "the solver gave no bound"
        if self.objective == "most-reliable":
            return f"no tree succeeds with probability above {self.bound:.3g}"
        what = "units" if self.objective == "fewest-units" else "input objects"
        return f"no tree has fewer than {self.bound:g} {what}"


def _clingo():  # type: ignore[no-untyped-def]
    try:
        import clingo
    except ImportError:
        raise FoonkbError(
            "the optimal strategies need the clingo solver: pip install clingo (it is a dependency of foonkb)"
        ) from None
    return clingo


def candidates(con: duckdb.DuckDBPyConnection, goals: Sequence[int]) -> dict[int, list[Candidate]]:
    """The candidate steps of each goal (``queries/plan/optimal_candidates.sql``, one query for all)."""
    found: dict[int, list[Candidate]] = {goal: [] for goal in goals}
    rows = con.execute(query_text("plan/optimal_candidates.sql"), {"goals": list(found)}).fetchall()
    for goal_id, unit_id, rate, n_inputs, makes, needs in rows:
        found[goal_id].append(Candidate(unit_id, exact_rate(rate), n_inputs, tuple(makes), tuple(needs)))
    return found


def exact_rate(rate: float | None) -> Fraction | None:
    """The rate as the decimal motion.txt wrote (the shortest decimal that reads back as the double);
    None for no rate or 0."""
    if rate is None or rate <= 0:
        return None
    return Fraction(repr(rate))


def exact_probability(rates: Sequence[float | None]) -> Fraction:
    """The product of success rates, exactly: an unrated motion (None or 0) makes it 0."""
    product = Fraction(1)
    for rate in rates:
        exact = exact_rate(rate)
        if exact is None:
            return Fraction(0)
        product *= exact
    return product


def log_weight(rate: Fraction) -> int:
    return round(-math.log(rate) * SCALE)


def rate_classes(steps: Sequence[Candidate]) -> list[Fraction]:
    """The distinct rates of the candidates, lowest first: class C of ``rate_class(U, C)`` is the C-th."""
    return sorted({s.rate for s in steps if s.rate is not None})


def facts_text(goal: int, steps: Sequence[Candidate], objective: str) -> str:
    """The facts of ``rules/optimal_tree.lp`` for one goal (see the program's header)."""
    classes = {rate: index for index, rate in enumerate(rate_classes(steps))}
    lines = [f"goal({goal}).", f"objective({OBJECTIVES[objective]})."]
    for rank, step in enumerate(sorted(steps, key=lambda s: s.unit_id), start=1):
        u = step.unit_id
        lines.append(f"unit({u}). rank({u},{rank}). inputs({u},{step.n_inputs}).")
        lines.extend(f"makes({u},{o})." for o in step.makes)
        lines.extend(f"needs({u},{o})." for o in step.needs)
        if step.rate is None:
            lines.append(f"unrated({u}).")
        else:
            lines.append(f"cost({u},{log_weight(step.rate)}). rate_class({u},{classes[step.rate]}).")
    return "\n".join(lines) + "\n"


@dataclass
class _Solve:
    """One clingo call: its best model's units, whether the search was exhausted, the solver's bound."""

    units: tuple[int, ...] | None
    exhausted: bool
    bound: tuple[int, ...] | None
    models: list[tuple[int, ...]]  # every model's shown class counts, when enumerating


@functools.cache
def _program_text() -> str:
    """``rules/optimal_tree.lp``, read once (every goal grounds it two or three times)."""
    return rules_text(PROGRAM)


class _Solver:
    """The program and one goal's facts, solved under a shared deadline."""

    def __init__(self, facts: str, deadline: float) -> None:
        self.facts = facts
        self.deadline = deadline
        self.proven = True

    def out_of_time(self) -> bool:
        """The deadline has passed (checked at each model, besides the timer that interrupts)."""
        return time.perf_counter() >= self.deadline

    def run(self, parts: Sequence[tuple[str, Sequence[int]]], extra: str = "", enumerate_counts: bool = False) -> _Solve:
        clingo = _clingo()
        arguments = ["--opt-mode=ignore", "--models=0", "--project=project"] if enumerate_counts else ["--opt-mode=opt"]
        messages: list[str] = []  # clingo's own messages, kept off stderr and put into the error

        def logger(_code, message: str) -> None:  # type: ignore[no-untyped-def]
            messages.append(" ".join(message.split()))

        control = clingo.Control(arguments + ["--warn=none"], logger=logger)
        try:
            control.add("base", [], _program_text())
            # The facts go in a block of their own: after the program's last #program line they
            # would otherwise belong to that part.
            control.add("base", [], self.facts + extra)
            control.ground([("base", [])] + [(name, [clingo.Number(n) for n in args]) for name, args in parts])
        except RuntimeError as error:
            detail = messages[0] if messages else str(error)
            raise FoonkbError(f"clingo failed on rules/{PROGRAM}: {detail}") from None
        best: list[object] = [None]
        counts: list[tuple[int, ...]] = []

        def on_model(model) -> bool:  # type: ignore[no-untyped-def]
            # Keep the symbols; decode only the last (best) model's: decoding costs more than solving.
            if enumerate_counts:
                counts.append(model.symbols(shown=True))
            else:
                best[0] = model.symbols(shown=True)
            return not self.out_of_time()  # False stops the search

        remaining = self.deadline - time.perf_counter()
        if remaining <= 0:
            self.proven = False
            return _Solve(None, False, None, [])
        # A synchronous solve, interrupted by a timer at the deadline (clingo's async handle costs
        # a quarter of a second per call in its wait loop).
        timer = threading.Timer(remaining, control.interrupt)
        timer.start()
        try:
            result = control.solve(on_model=on_model)
        except RuntimeError as error:
            raise FoonkbError(f"clingo failed solving rules/{PROGRAM}: {error}") from None
        finally:
            timer.cancel()
        finished = not result.interrupted
        exhausted = bool(finished and result.exhausted)
        if not exhausted:
            self.proven = False
        bound = None
        if not exhausted:  # reading the statistics costs a millisecond or two: only when needed
            lower = control.statistics.get("summary", {}).get("lower")
            bound = tuple(int(x) for x in lower) if lower else None
        vectors = [
            tuple(sorted((s.arguments[0].number, s.arguments[1].number) for s in symbols if s.match("class_count", 2)))
            for symbols in counts
        ]
        if result.unsatisfiable or best[0] is None:
            return _Solve(None, exhausted, bound, vectors)
        units = tuple(sorted(s.arguments[0].number for s in best[0] if s.match("use", 1)))  # type: ignore[union-attr]
        return _Solve(units, exhausted, bound, vectors)


def _bound(objective: str, lower: tuple[int, ...] | None, steps: Sequence[Candidate]) -> float | None:
    """The solver's lower bound on its first cost levels, in the objective's terms.

    The cost vector holds the priority levels that occur in the ground program, highest first:
    units or inputs always lead; under most-reliable the zero level leads when a candidate is
    unrated, then the log weight, which bounds the probability from above (rounding aside).
    """
    if not lower:
        return None
    if objective != "most-reliable":
        return float(lower[0]) if lower[0] > 0 else None  # 0 bounds nothing
    if any(s.rate is None for s in steps):
        if lower[0] > 0:
            return 0.0
        lower = lower[1:]
    return math.exp(-lower[0] / SCALE) if lower and lower[0] > 0 else None  # 1 bounds nothing


def solve_many(
    con: duckdb.DuckDBPyConnection, goals: Sequence[int], objective: str, time_limit: float = DEFAULT_TIME_LIMIT
) -> dict[int, Optimum | None]:
    """The best tree of each goal under ``objective`` (None: no tree), ``time_limit`` seconds per goal.

    The goals must not be kitchen items; a goal the kitchen cannot reach has no candidates and no tree.
    """
    if objective not in OBJECTIVES:
        raise FoonkbError(f"unknown objective {objective!r}; choose one of {', '.join(OBJECTIVES)}")
    check_time_limit(time_limit)
    _clingo()
    steps = candidates(con, goals)
    return {goal: _solve(goal, steps[goal], objective, time_limit) for goal in steps}


def solve(
    con: duckdb.DuckDBPyConnection, goal: int, objective: str, time_limit: float = DEFAULT_TIME_LIMIT
) -> Optimum | None:
    """The best tree of ``goal`` under ``objective``; None when no tree exists (unreachable goal)."""
    return solve_many(con, [goal], objective, time_limit)[goal]


def check_time_limit(seconds: float) -> None:
    if not (isinstance(seconds, (int, float)) and math.isfinite(seconds) and seconds > 0):
        raise FoonkbError(f"time limit: give a positive number of seconds, not {seconds!r}")


def _solve(goal: int, steps: list[Candidate], objective: str, time_limit: float) -> Optimum | None:
    started = time.perf_counter()
    if not steps:
        return None
    by_id = {s.unit_id: s for s in steps}
    solver = _Solver(facts_text(goal, steps, objective), started + time_limit)
    first = solver.run([])
    if first.units is None:
        if first.exhausted:
            return None  # no tree at all (the rules' reachability says otherwise only for a bad input)
        # Nothing found in time: an answer with no steps, not proven.
        return Optimum(objective, (), False, _bound(objective, first.bound, steps), len(steps), time.perf_counter() - started)
    units = first.units
    chosen = [by_id[u] for u in units]
    if all(s.rate is not None for s in chosen):
        units = _exact_recheck(solver, objective, chosen, rate_classes(steps), len(steps), units)
        chosen = [by_id[u] for u in units]
    ordered = order_steps(chosen)
    return Optimum(
        objective,
        tuple(s.unit_id for s in ordered),
        solver.proven,
        None if solver.proven else _bound(objective, first.bound, steps),
        len(steps),
        time.perf_counter() - started,
    )


def _exact_recheck(
    solver: _Solver,
    objective: str,
    chosen: list[Candidate],
    rates: list[Fraction],
    n_candidates: int,
    units: tuple[int, ...],
) -> tuple[int, ...]:
    """Make the answer optimal under exact products, not rounded weights (see the module docs)."""
    fixed: list[tuple[str, Sequence[int]]] = []
    if objective == "fewest-units":
        fixed.append(("fix_units", [len(chosen)]))
    elif objective == "fewest-inputs":
        fixed.append(("fix_inputs", [sum(s.n_inputs for s in chosen)]))
    weight = sum(log_weight(s.rate) for s in chosen if s.rate is not None)
    margin = math.ceil((len(chosen) + n_candidates) / 2)
    found = solver.run(fixed + [("within", [weight + margin]), ("counts", [])], enumerate_counts=True)
    vectors = set(found.models)
    if not vectors:
        return units
    product = {v: math.prod((rates[c] ** n for c, n in v), start=Fraction(1)) for v in vectors}
    best = max(product.values())
    best_vectors = sorted(v for v in vectors if product[v] == best)
    own = tuple(sorted(_class_counts(chosen, rates)))
    if best_vectors == [own]:
        return units
    allowed = "\n".join(f"allowed({i},{c},{n})." for i, v in enumerate(best_vectors) for c, n in v)
    again = solver.run(fixed + [("counts", []), ("exact", [])], extra=allowed + "\n")
    return again.units if again.units is not None else units


def _class_counts(chosen: list[Candidate], rates: list[Fraction]) -> list[tuple[int, int]]:
    index = {rate: i for i, rate in enumerate(rates)}
    counts = {i: 0 for i in range(len(rates))}
    for step in chosen:
        assert step.rate is not None
        counts[index[step.rate]] += 1
    return list(counts.items())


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
