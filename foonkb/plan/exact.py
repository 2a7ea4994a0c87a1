"""The exact arithmetic of the optimal strategies (:mod:`foonkb.plan.optimal`): success rates as
the decimals ``motion.txt`` writes, their products as fractions, the integer log weights the
solver sums (``round(-ln(p) * SCALE)``), and the bounds on what the rounding of those weights can
hide (:func:`rounding_margin`, :func:`unbeatable_by_rounding`); the solver's bound in the
objective's terms (:func:`solver_bound`)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from fractions import Fraction
from typing import Protocol

SCALE = 1_000_000  # log weights: round(-ln(p) * SCALE)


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


MOST_ROUNDED = 8  # unbeatable_by_rounding: the rounded steps past which it does not try


def unbeatable_by_rounding(
    own: Sequence[Fraction], weight: int, margin: int, rates: Sequence[Fraction], budget: int = 2_000
) -> bool:
    """True when no tree can beat the answer once products are exact, by arithmetic alone.

    A tree T that beats the answer A weighs w(A) <= w(T) <= w(A) + margin (the first as w(A) is
    the least, the second by :func:`rounding_margin`) and either succeeds more often, or as often
    with another weight (its order against A was then the rounding's, not the tie-breaks'). Steps
    at rate 1 weigh 0 and change neither, so only the counts of the other rates matter. Every count
    vector of those weights in that window is enumerated (at most ``budget`` partial vectors;
    False when there are more): none such beats A, then A's product is the exact optimum. With
    more than ``MOST_ROUNDED`` rounded steps the window holds too many vectors to rule out: False
    at once (on the universal FOON, answers of up to 6 such steps are ruled on, none of 9 or more).
    """
    if sum(1 for rate in own if rate != 1) > MOST_ROUNDED:
        return False
    classes = sorted((rate for rate in rates if rate != 1), key=log_weight, reverse=True)
    weights = [log_weight(rate) for rate in classes]
    if any(w <= 0 for w in weights):
        return False  # a rate so close to 1 that it weighs 0: the window bounds no count
    mine = math.prod(own, start=Fraction(1))
    own_counts = tuple(sum(1 for rate in own if rate == c) for c in classes)
    top = weight + margin
    visited = 0

    def beats(counts: tuple[int, ...], total: int) -> bool:
        if counts == own_counts:
            return False
        product = math.prod((c**n for c, n in zip(classes, counts)), start=Fraction(1))
        return product > mine or (product == mine and total != weight)

    def search(index: int, counts: tuple[int, ...], total: int) -> bool | None:
        """True: some vector beats A; None: out of budget."""
        nonlocal visited
        visited += 1
        if visited > budget:
            return None
        if index == len(classes):
            return total >= weight and beats(counts, total)
        for n in range((top - total) // weights[index] + 1):
            found = search(index + 1, counts + (n,), total + n * weights[index])
            if found is not False:
                return found
        return False

    return search(0, (), 0) is False


def rounding_margin(own: Sequence[Fraction], weight: int, rates: Sequence[Fraction], n_candidates: int) -> int:
    """How much more than ``weight`` (the answer's rounded weight) a tree at least as probable as
    the answer can weigh. Only a step whose rate is not 1 is rounded (ln 1 = 0 exactly), by at most
    a half: with m(A), m(T) such steps, w(T) <= w(A) + (m(A) + m(T)) / 2. Each such step weighs at
    least w_min (the lightest rate below 1), so m(T) * w_min <= w(T), which bounds m(T) by
    (w(A) + m(A) / 2) / (w_min - 1/2); and m(T) is at most the number of candidates."""
    rounded = [rate for rate in own if rate != 1]
    lightest = min((log_weight(rate) for rate in rates if rate != 1), default=0)
    most = n_candidates
    if lightest >= 1:
        most = min(most, math.floor((weight + len(rounded) / 2) / (lightest - 0.5)))
    return math.ceil((len(rounded) + most) / 2)


def class_counts(chosen: list[Fraction], rates: list[Fraction]) -> list[tuple[int, int]]:
    index = {rate: i for i, rate in enumerate(rates)}
    counts = {i: 0 for i in range(len(rates))}
    for rate in chosen:
        counts[index[rate]] += 1
    return list(counts.items())


class Rated(Protocol):
    """A step with a success rate (:class:`foonkb.plan.optimal_facts.Candidate`)."""

    @property
    def rate(self) -> Fraction | None: ...


def solver_bound(objective: str, lower: tuple[int, ...] | None, steps: Sequence[Rated]) -> float | None:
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
