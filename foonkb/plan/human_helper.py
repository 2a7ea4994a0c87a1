"""A human helper for the optimal strategies (:mod:`foonkb.plan.optimal`): who does a step
(:data:`ROBOT`, :data:`HUMAN`), the helper's rates and limits (:class:`HumanHelper`), and the
helper built from the options the command line and the API share (:func:`human_helper`)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from foonkb.plan.strategies import WITH_HUMAN
from foonkb.runtime.errors import FoonkbError

ROBOT, HUMAN = "robot", "human"
DEFAULT_SUCCESS = Fraction(1, 2)  # with-human: the success threshold P


@dataclass(frozen=True)
class HumanHelper:
    """A human assistant who may do any step the robot would (the weighted FOON).

    ``rate``: the human's success rate at every motion (``--human-rate``); ``motions``: rates per
    motion that replace it (``--human-motions``, motion.txt's format); a rate of 0 means the human
    cannot do that motion. ``success``: the threshold P of ``with-human``; ``max_steps``: the cap N
    of ``most-reliable --human-steps N``.
    """

    rate: Fraction = Fraction(1)
    motions: Mapping[str, Fraction] = field(default_factory=dict)
    success: Fraction = DEFAULT_SUCCESS
    max_steps: int | None = None

    def rate_for(self, motion: str) -> Fraction | None:
        """The human's rate at ``motion``; None when the human cannot do it (rate 0)."""
        rate = self.motions.get(motion, self.rate)
        return rate if rate > 0 else None


def human_helper(
    strategy: str,
    success: str | float | Fraction | None = None,
    human_rate: str | float | Fraction | None = None,
    human_motions: str | Path | Mapping[str, str | float | Fraction] | None = None,
    human_steps: int | None = None,
) -> HumanHelper | None:
    """The helper ``strategy`` plans with, from the options the command line and the API share
    (None: the robot alone). Numbers are taken exactly as written (0.9 is 9/10); ``human_motions``
    is a file in motion.txt's format or a mapping of motion to rate."""
    if success is not None and strategy != WITH_HUMAN:
        raise FoonkbError(f"success: a threshold is for the {WITH_HUMAN} strategy, not {strategy}")
    if human_steps is not None and strategy != "most-reliable":
        raise FoonkbError(f"human steps: a cap on the human's steps is for most-reliable, not {strategy}")
    if strategy != WITH_HUMAN and human_steps is None:
        if human_rate is not None or human_motions is not None:
            raise FoonkbError(f"human rates are for {WITH_HUMAN}, or most-reliable with a number of human steps")
        return None
    if human_steps is not None and (isinstance(human_steps, bool) or not isinstance(human_steps, int) or human_steps < 0):
        raise FoonkbError(f"human steps: give a whole number from 0, not {human_steps!r}")
    rate = probability(human_rate, "the human's rate (--human-rate)", zero=True) if human_rate is not None else Fraction(1)
    motions: dict[str, Fraction] = {}
    if isinstance(human_motions, Mapping):
        motions = {str(m): probability(r, f"the human's rate at {m}", zero=True) for m, r in human_motions.items()}
    elif human_motions is not None:
        from foonkb.foon.sidecars import read_motion_rates

        motions = {m: Fraction(repr(r)) for m, r in read_motion_rates(Path(human_motions)).items()}
    threshold = probability(success, "the success threshold (--success)", zero=False) if success is not None else DEFAULT_SUCCESS
    return HumanHelper(rate, motions, threshold, human_steps)


def probability(value: str | float | Fraction, what: str, zero: bool) -> Fraction:
    """A probability exactly as written (a decimal, or a fraction such as 9/10); 0 only with ``zero``."""
    try:
        exact = Fraction(repr(value) if isinstance(value, float) else str(value).strip())
    except (ValueError, ZeroDivisionError):
        raise FoonkbError(f"{what}: {value!r} is not a number") from None
    if not ((exact >= 0 if zero else exact > 0) and exact <= 1):
        bounds = "from 0 to 1" if zero else "above 0 and at most 1"
        raise FoonkbError(f"{what}: give a probability {bounds}, not {value}")
    return exact
