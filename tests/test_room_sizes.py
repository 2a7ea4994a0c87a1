"""Issue 42: no room over 500 lines. The planner's optimal strategies, the view and the Datalog
evaluator were split into modules of one job each (pure moves); each is under 500 lines, and what
other modules read from the old module is still there."""

from __future__ import annotations

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
SPLIT = {
    "foonkb/plan/optimal.py": 489,
    "foonkb/plan/optimal_facts.py": 115,
    "foonkb/plan/exact.py": 135,
    "foonkb/plan/human_helper.py": 81,
    "foonkb/render/view.py": 387,
    "foonkb/render/view_data.py": 207,
    "foonkb/render/view_dot.py": 95,
    "foonkb/datalog/evaluate.py": 467,
    "foonkb/datalog/deadline.py": 44,
    "foonkb/datalog/rows.py": 51,
}


@pytest.mark.parametrize("path", sorted(SPLIT))
def test_each_split_module_is_under_500_lines(path):
    lines = len((REPO / path).read_text(encoding="utf-8").splitlines())
    assert lines < 500
    assert lines <= SPLIT[path] + 20, f"{path} grew from {SPLIT[path]} to {lines} lines"


def test_what_other_modules_read_from_the_old_rooms_is_still_there():
    from foonkb.plan import optimal
    from foonkb.render import view

    for name in ("HUMAN", "ROBOT", "HumanHelper", "Optimum", "Candidate", "solve_many", "solve_interruptibly", "log_weight"):
        assert hasattr(optimal, name), name
    for name in ("ViewStep", "tree_data", "tree_page", "View", "page", "index_page", "IndexRow", "object_page"):
        assert hasattr(view, name), name
