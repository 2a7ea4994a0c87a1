"""A goal as the command line and the API both take it: the one goal parser."""

from __future__ import annotations

import json
import sys

from foonkb.plan.planner import Goal, Planner
from foonkb.runtime.errors import FoonkbError


def parse_goal(planner: Planner, goal: object, level: int = 3) -> Goal:
    """A :class:`Goal`, an object id (an int, or text of digits: ``841``), a label (of a goal of
    the goals file, else of a unique FOON object) or a JSON object (as text or a dict), matched at
    FOON's ``level`` of detail (3 the whole object, 2 label and states, 1 the label)."""
    if isinstance(goal, Goal):
        return goal
    if isinstance(goal, str):
        if not goal.strip().isdigit():
            return planner.find_goal(goal, level)
        try:
            number = int(goal)
        except ValueError:  # past Python's digit limit: no object has such an id
            limit = sys.get_int_max_str_digits()
            raise FoonkbError(f"goal: no object has an id of over {limit} digits ({len(goal.strip())} given)") from None
        return planner.goal_by_object_id(number)
    if isinstance(goal, dict):
        try:
            text = json.dumps(goal)
        except ValueError:  # an int past Python's digit limit, which json cannot write either
            limit = sys.get_int_max_str_digits()
            raise FoonkbError(f"plan: goal: an integer of over {limit} digits (at most {limit} are read)") from None
        return planner.find_goal(text, level)
    if isinstance(goal, int) and not isinstance(goal, bool):
        return planner.goal_by_object_id(goal)
    raise FoonkbError(f"plan: a goal is a label, a JSON object (text or dict) or an object id, not {goal!r}")
