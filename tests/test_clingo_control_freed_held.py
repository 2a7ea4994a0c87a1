"""A clingo ``Control`` is freed with SIGINT and SIGTERM held, so a Ctrl-C then is not lost.

A Ctrl-C that landed while Python freed a Control (its ``__del__``) was printed as "Exception
ignored in: <function Control.__del__>" with a traceback, and the interrupt was lost: seen once in
40 real Ctrl-Cs of an optimal ``plan --all`` (tests/test_interrupt_optimal_plan_all.py).
"""

from __future__ import annotations

import signal

import pytest

import foonkb
import foonkb.plan.optimal


@pytest.mark.slow
def test_every_control_an_optimal_plan_makes_is_freed_with_the_signals_held(sample_derived_db, monkeypatch):
    clingo = foonkb.plan.optimal._clingo()
    default = signal.getsignal(signal.SIGINT)
    seen: list[tuple[object, object]] = []  # (SIGINT's handler, SIGTERM's) as each Control is freed

    class Recorded(clingo.Control):  # type: ignore[misc, name-defined]
        def __del__(self) -> None:
            seen.append((signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)))
            super().__del__()

    monkeypatch.setattr(clingo, "Control", Recorded)
    kb = foonkb.connect(sample_derived_db, read_only=True)
    try:
        answer = kb.plan("salad", strategy="most-reliable", time_limit=25)
    finally:
        kb.close()
    assert answer.steps
    assert seen, "no clingo Control was made"
    assert all(sigint is not default and sigint is sigterm for sigint, sigterm in seen), seen
    assert signal.getsignal(signal.SIGINT) is default  # put back after each
