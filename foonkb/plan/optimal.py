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

With a human helper (:class:`HumanHelper`, the weighted FOON of Paulius et al. 2019) each step is
done by the robot, at ``motion.txt``'s rate, or by the human, at the human's rate, and the solver
chooses the tree and the allocation together:

* ``with-human``: the fewest human steps such that the plan succeeds with probability at least P
  (exactly: a product equal to P meets it); ties: highest success, then fewer units, then ids,
  then the allocation in which the robot does the lowest unit id where two differ. A first solve
  (``with_human`` under ``within(k)``, k the rounded threshold plus the rounding bound) finds the
  fewest human steps h of any plan that could meet P (no plan with fewer meets it exactly) and the
  most reliable such plan, which is re-checked exactly (below) among the plans of at most h human
  steps; if rounding let it through short of P, the most reliable plan with at most h + 1, h + 2,
  ... human steps is tried, and the first that meets P is the answer. When even the first solve
  finds none, no allocation meets P, and the most reliable plan with any number of human steps is
  returned, marked as short of P.
* ``most-reliable`` with ``max_human_steps`` N: the most reliable plan with at most N human steps.

The candidate steps and the program's facts are written in :mod:`foonkb.plan.optimal_facts`; the
human helper and its options are :mod:`foonkb.plan.human_helper`; the exact arithmetic of rates and
their rounded weights, :mod:`foonkb.plan.exact`.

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
import signal
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

import duckdb

from foonkb.plan import exact
from foonkb.plan.exact import (
    class_counts,
    log_weight,
    rounding_margin,
    solver_bound,
    unbeatable_by_rounding,
)
from foonkb.plan.human_helper import HUMAN, ROBOT, HumanHelper
from foonkb.plan.optimal_facts import (
    Candidate,
    candidates,
    facts_text,
    order_steps,
    rate_classes,
)
from foonkb.plan.strategies import DEFAULT_TIME_LIMIT, OPTIMAL_STRATEGIES, WITH_HUMAN
from foonkb.runtime.errors import FoonkbError, time_limit_problem
from foonkb.runtime.interrupts import interrupting, signals_held
from foonkb.runtime.resources import rules_text

# The objective of each optimal strategy, as the program names it (objective(fewest_units)).
OBJECTIVES = {strategy: strategy.replace("-", "_") for strategy in OPTIMAL_STRATEGIES}
PROGRAM = "optimal_tree.lp"


@dataclass(frozen=True)
class Optimum:
    """What the solver answered for one goal and objective."""

    objective: str
    unit_ids: tuple[int, ...]  # the tree, in an order that replays (rounds within the tree, then id)
    proven: bool  # every solve exhausted its search within the time limit
    bound: float | None  # when not proven: the solver's bound (see bound_text); None if it gave none
    candidates: int  # candidate steps in the goal's backward closure
    seconds: float
    human_units: tuple[int, ...] = ()  # with a helper: the steps the human does
    helper: HumanHelper | None = None  # the helper the plan was made with, if any
    meets_threshold: bool = True  # with-human: the plan succeeds with probability >= helper.success
    robot_alone: Fraction | None = None  # with a helper: the most reliable tree's success, robot alone

    @property
    def found(self) -> bool:
        """False when the time limit passed before the solver found any tree."""
        return bool(self.unit_ids)

    @property
    def label(self) -> str:
        if not self.found and self.proven:  # with a helper: there are trees, but no plan
            if self.helper is not None and self.helper.max_steps is not None:
                return f"no plan has at most {self.helper.max_steps} steps by the human"
            return "no plan: every tree has a step that neither the robot nor the human can do"
        if not self.found:
            return "no tree found within the time limit"
        return "optimal (proven)" if self.proven else "best found, not proven optimal"

    def bound_text(self) -> str:
        """The solver's bound in the objective's terms, for a tree not proven optimal."""
        if self.bound is None:
            return "the solver gave no bound"
        if self.objective == "with-human":
            return f"no plan meets the threshold with fewer than {self.bound:g} human steps"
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


@dataclass
class _Solve:
    """One clingo call: its best model's units, whether the search was exhausted, the solver's bound."""

    units: tuple[int, ...] | None
    exhausted: bool
    bound: tuple[int, ...] | None
    models: list[tuple[int, ...]]  # every model's shown class counts, when enumerating
    human_units: tuple[int, ...] = ()  # the steps the best model gives the human


@functools.cache
def _program_text() -> str:
    """``rules/optimal_tree.lp``, read once (every goal grounds it two or three times)."""
    return rules_text(PROGRAM)


def solve_interruptibly(control: Any, on_model: Callable[[Any], bool] | None = None) -> Any:
    """``control.solve(on_model=on_model)``, which a Ctrl-C (or SIGTERM) stops cleanly.

    clingo looks at no signal while it solves, and it ends the whole process (``error in
    SolveEventHandler::on_statistics going to terminate``, exit 1) when one of its Python callbacks
    raises, as the KeyboardInterrupt of a Ctrl-C did in the next callback. So in the main thread
    both signals are held while it solves: one that comes interrupts the solve (at once in the
    ``foonkb`` command, whose watcher is told of the solve; at the next callback, or the deadline,
    elsewhere) and is delivered again, to the handler it was meant for, once the solve returned.
    A signal that is ignored stays ignored."""
    received: list[int] = []  # a KeyboardInterrupt before the signals are held has nothing to hand on
    try:
        with signals_held(on_signal=lambda _number: control.interrupt()) as received, interrupting(control):
            return control.solve(on_model=on_model)
    finally:
        for number in dict.fromkeys(received):
            signal.raise_signal(number)  # the KeyboardInterrupt (or SIGTERM's end), now outside clingo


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
        """Ground and solve ``parts``; the clingo ``Control`` is freed with the signals held.

        A Ctrl-C that lands while Python frees a Control (its ``__del__``) is printed as
        "Exception ignored in: <function Control.__del__>" with a traceback and is lost, so the
        last reference to it goes inside :func:`signals_held`, and a signal that came meanwhile
        is raised again once it is freed."""
        arguments = ["--opt-mode=ignore", "--models=0", "--project=project"] if enumerate_counts else ["--opt-mode=opt"]
        messages: list[str] = []  # clingo's own messages, kept off stderr and put into the error

        def logger(_code, message: str) -> None:  # type: ignore[no-untyped-def]
            messages.append(" ".join(message.split()))

        held = [_clingo().Control(arguments + ["--warn=none"], logger=logger)]
        try:
            return self._solved(held[0], parts, extra, enumerate_counts, messages)
        finally:
            with signals_held() as received:
                held.clear()  # the Control's __del__ runs here, where a signal is only noted
            for number in dict.fromkeys(received):
                signal.raise_signal(number)

    def _solved(
        self,
        control: Any,
        parts: Sequence[tuple[str, Sequence[int]]],
        extra: str,
        enumerate_counts: bool,
        messages: list[str],
    ) -> _Solve:
        clingo = _clingo()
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
        # A daemon, started inside the try: a Ctrl-C can come while start() waits for the thread to
        # run, and a timer left so held the process's exit until the deadline (25 s of --time-limit).
        timer = threading.Timer(remaining, control.interrupt)
        timer.daemon = True
        try:
            timer.start()
            result = solve_interruptibly(control, on_model)
        except RuntimeError as error:
            raise FoonkbError(f"clingo failed solving rules/{PROGRAM}: {error}") from None
        finally:
            timer.cancel()
            if timer.is_alive():  # it holds control.interrupt: let it end, so run() frees the Control
                timer.join()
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
        human = tuple(
            sorted(
                s.arguments[0].number
                for s in best[0]  # type: ignore[union-attr]
                if s.match("by", 2) and s.arguments[1].name == HUMAN
            )
        )
        return _Solve(units, exhausted, bound, vectors, human)


def solve_many(
    con: duckdb.DuckDBPyConnection,
    goals: Sequence[int],
    objective: str,
    time_limit: float = DEFAULT_TIME_LIMIT,
    helper: HumanHelper | None = None,
) -> dict[int, Optimum | None]:
    """The best tree of each goal under ``objective`` (None: no tree), ``time_limit`` seconds per goal.

    ``objective`` is one of the optimal strategies or ``with-human`` (which needs ``helper``);
    ``most-reliable`` with a helper whose ``max_steps`` is N: at most N steps by the human.
    The goals must not be kitchen items; a goal the kitchen cannot reach has no candidates and no tree.
    """
    if objective not in OBJECTIVES and objective != WITH_HUMAN:
        raise FoonkbError(f"unknown objective {objective!r}; choose one of {', '.join([*OBJECTIVES, WITH_HUMAN])}")
    if objective == WITH_HUMAN and helper is None:
        helper = HumanHelper()
    if helper is not None and objective not in (WITH_HUMAN, "most-reliable"):
        raise FoonkbError(f"a human helper plans only with {WITH_HUMAN} or most-reliable, not {objective}")
    check_time_limit(time_limit)
    _clingo()
    steps = candidates(con, goals, helper)
    if objective == WITH_HUMAN:
        assert helper is not None
        return {goal: _solve_with_human(goal, steps[goal], helper, time_limit) for goal in steps}
    return {goal: _solve(goal, steps[goal], objective, time_limit, helper) for goal in steps}


def solve(
    con: duckdb.DuckDBPyConnection, goal: int, objective: str, time_limit: float = DEFAULT_TIME_LIMIT
) -> Optimum | None:
    """The best tree of ``goal`` under ``objective``; None when no tree exists (unreachable goal)."""
    return solve_many(con, [goal], objective, time_limit)[goal]


def check_time_limit(seconds: float) -> None:
    problem = time_limit_problem(seconds)
    if problem is not None:
        raise FoonkbError(f"time limit: {problem}")


@dataclass(frozen=True)
class _Plan:
    """A tree and who does each of its steps."""

    units: tuple[int, ...]
    human: tuple[int, ...]

    def rates(self, by_id: Mapping[int, Candidate]) -> list[Fraction | None]:
        return [by_id[u].rate_of(HUMAN if u in self.human else ROBOT) for u in self.units]

    def probability(self, by_id: Mapping[int, Candidate]) -> Fraction:
        product = Fraction(1)
        for rate in self.rates(by_id):
            if rate is None:
                return Fraction(0)
            product *= rate
        return product


def _best_plan(
    solver: _Solver, objective: str, steps: list[Candidate], helper: bool, fixed: list[tuple[str, Sequence[int]]]
) -> tuple[_Plan | None, _Solve]:
    """The solver's best plan under ``objective`` and the ``fixed`` parts, made optimal under exact
    products by the re-check when every step of it is rated."""
    by_id = {s.unit_id: s for s in steps}
    first = solver.run(fixed)
    if first.units is None:
        return None, first
    found = _Plan(first.units, first.human_units)
    if all(rate is not None for rate in found.rates(by_id)):
        found = _exact_recheck(
            solver, objective, found, by_id, rate_classes(steps, helper), len(steps), fixed, lightest=first.exhausted
        )
    return found, first


def _optimum(
    objective: str, found: _Plan, steps: list[Candidate], solver: _Solver, bound: float | None, started: float, **more
) -> Optimum:
    by_id = {s.unit_id: s for s in steps}
    ordered = order_steps([by_id[u] for u in found.units])
    return Optimum(
        objective,
        tuple(s.unit_id for s in ordered),
        solver.proven,
        None if solver.proven else bound,
        len(steps),
        time.perf_counter() - started,
        human_units=found.human,
        **more,
    )


def _solve(
    goal: int, steps: list[Candidate], objective: str, time_limit: float, helper: HumanHelper | None = None
) -> Optimum | None:
    started = time.perf_counter()
    if not steps:
        return None
    with_helper = helper is not None
    solver = _Solver(facts_text(goal, steps, objective, with_helper), started + time_limit)
    cap = [("cap_humans", [helper.max_steps])] if helper is not None and helper.max_steps is not None else []
    found, first = _best_plan(solver, objective, steps, with_helper, cap)
    if found is None:
        if first.exhausted and cap:  # trees there are (the goal is reachable), but none within the cap
            return Optimum(objective, (), True, None, len(steps), time.perf_counter() - started, helper=helper)
        if first.exhausted:
            return None  # no tree at all (the rules' reachability says otherwise only for a bad input)
        # Nothing found in time: an answer with no steps, not proven.
        return Optimum(objective, (), False, solver_bound(objective, first.bound, steps), len(steps), time.perf_counter() - started)
    more = {"helper": helper, "robot_alone": _robot_alone(goal, steps, started + time_limit)} if with_helper else {}
    return _optimum(objective, found, steps, solver, solver_bound(objective, first.bound, steps), started, **more)


def _robot_alone(goal: int, steps: list[Candidate], deadline: float) -> Fraction | None:
    """The success probability of the most reliable tree without the helper (None: none found in time)."""
    alone = _solve(goal, steps, "most-reliable", max(deadline - time.perf_counter(), 1e-6))
    if alone is None or not alone.found:
        return None
    by_id = {s.unit_id: s for s in steps}
    return _Plan(alone.unit_ids, ()).probability(by_id)


def _solve_with_human(goal: int, steps: list[Candidate], helper: HumanHelper, time_limit: float) -> Optimum | None:
    """The fewest human steps that meet ``helper.success`` (see the module docs)."""
    started = time.perf_counter()
    if not steps:
        return None
    deadline = started + time_limit
    threshold = helper.success
    by_id = {s.unit_id: s for s in steps}
    weight_bound = math.floor(-math.log(threshold) * exact.SCALE + len(steps) / 2) + 1
    lower = _Solver(facts_text(goal, steps, WITH_HUMAN, helper=True), deadline)
    reliable = _Solver(facts_text(goal, steps, "most-reliable", helper=True), deadline)
    first = lower.run([("within", [weight_bound])])
    if first.units is None and not first.exhausted:  # nothing found in time
        return Optimum(WITH_HUMAN, (), False, None, len(steps), time.perf_counter() - started, helper=helper)
    best: _Plan | None = None
    if first.units is None:  # no plan meets the threshold: the most reliable one, any human steps
        best, _ = _best_plan(reliable, "most-reliable", steps, True, [])
    else:
        # The first answer is the most reliable plan with that many human steps, by rounded
        # weights: re-checked exactly, it is the answer when it meets the threshold.
        humans = len(first.human_units)
        best = _Plan(first.units, first.human_units)
        if all(rate is not None for rate in best.rates(by_id)):
            classes = rate_classes(steps, True)
            best = _exact_recheck(
                reliable, "most-reliable", best, by_id, classes, len(steps), [("cap_humans", [humans])],
                lightest=first.exhausted,
            )
        while best is not None and best.probability(by_id) < threshold and humans < len(steps):
            humans += 1  # rounding let a plan through that falls short: one more human step
            best, _ = _best_plan(reliable, "most-reliable", steps, True, [("cap_humans", [humans])])
    if best is None:  # no plan at all (proven), or none found in time
        proven = lower.proven and reliable.proven
        return Optimum(WITH_HUMAN, (), proven, None, len(steps), time.perf_counter() - started, helper=helper)
    solver = lower if not lower.proven else reliable
    if lower.proven:  # the first solve's answer is a proven lower bound on the human steps
        bound = float(len(first.human_units)) if first.units is not None else None
    else:
        bound = float(first.bound[0]) if first.bound else None
    return _optimum(
        WITH_HUMAN, best, steps, solver, bound, started,
        helper=helper, meets_threshold=best.probability(by_id) >= threshold, robot_alone=_robot_alone(goal, steps, deadline),
    )


def _exact_recheck(
    solver: _Solver,
    objective: str,
    chosen: _Plan,
    by_id: Mapping[int, Candidate],
    rates: list[Fraction],
    n_candidates: int,
    fixed_parts: Sequence[tuple[str, Sequence[int]]] = (),
    lightest: bool = False,
) -> _Plan:
    """Make the answer optimal under exact products, not rounded weights (see the module docs).

    ``lightest``: the solver proved the answer's rounded weight the least of every tree allowed
    (the measures above it fixed); then, when no count vector at all (realisable or not) could
    beat it within the rounding bound (:func:`unbeatable_by_rounding`), no solve is needed."""
    fixed: list[tuple[str, Sequence[int]]] = list(fixed_parts)
    if objective == "fewest-units":
        fixed.append(("fix_units", [len(chosen.units)]))
    elif objective == "fewest-inputs":
        fixed.append(("fix_inputs", [sum(by_id[u].n_inputs for u in chosen.units)]))
    own_rates = [rate for rate in chosen.rates(by_id) if rate is not None]
    weight = sum(log_weight(rate) for rate in own_rates)
    margin = rounding_margin(own_rates, weight, rates, n_candidates)
    if lightest and unbeatable_by_rounding(own_rates, weight, margin, rates):
        return chosen
    found = solver.run(fixed + [("within", [weight + margin]), ("counts", [])], enumerate_counts=True)
    vectors = set(found.models)
    if not vectors:
        return chosen
    product = {v: math.prod((rates[c] ** n for c, n in v), start=Fraction(1)) for v in vectors}
    best = max(product.values())
    best_vectors = sorted(v for v in vectors if product[v] == best)
    own = tuple(sorted(class_counts(own_rates, rates)))
    if best_vectors == [own]:
        return chosen
    allowed = "\n".join(f"allowed({i},{c},{n})." for i, v in enumerate(best_vectors) for c, n in v)
    again = solver.run(fixed + [("counts", []), ("exact", [])], extra=allowed + "\n")
    return _Plan(again.units, again.human_units) if again.units is not None else chosen
