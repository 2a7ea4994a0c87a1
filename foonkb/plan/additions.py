"""Why a goal cannot be made, and the fewest kitchen additions that would make it.

The rules' ``blocked(goal_object_id, object_id)`` closes backwards from an unreachable goal over every producer of an
unreachable object, so the producers of blocked objects (``queries/plan/blocked.sql``) form a small
AND/OR graph: each needs some blocked objects and makes others, and everything else it needs is
already reachable. Adding a set of blocked objects to the kitchen makes the goal reachable exactly
when forward chaining over that graph from the set reaches the goal.

The search is exact: sets of 1, 2, ... blocked objects (the goal itself excluded), stopping at the
first size that works and listing every set of that size. An object no unit makes is not forced
into every set: adding something it leads to can make it unnecessary. It stops, and says so,
after ``limit`` sets.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import duckdb

from foonkb.runtime.resources import closure_rows, query_text


@dataclass(frozen=True)
class Additions:
    """The fewest blocked objects whose addition to the kitchen makes the goal reachable."""

    sets: tuple[tuple[int, ...], ...]  # every smallest set of object ids, in id order
    searched: int  # how many sets were tried
    complete: bool  # False: the search stopped at the limit (``sets`` may then miss some ties)


def fewest_additions(con: duckdb.DuckDBPyConnection, goal: int, limit: int = 200_000) -> Additions:
    """Search the smallest sets of objects to add to the kitchen so that ``goal`` becomes reachable."""
    blocked = [o for (o,) in closure_rows(con, "plan/blocked_objects.sql", {"goal": goal})]
    units = [
        (frozenset(needs), frozenset(makes))
        for _, makes, needs in con.execute(query_text("plan/blocked.sql"), {"blocked": blocked}).fetchall()
    ]
    # Every blocked object but the goal is needed by a producer of a blocked object: that is how
    # `blocked` closes backwards. (No units: the goal is reachable, or nothing makes it at all.)
    candidates = sorted({o for needs, _ in units for o in needs} - {goal})

    def reaches(added: frozenset[int]) -> bool:
        have = set(added)
        changed = True
        while changed and goal not in have:
            changed = False
            for needs, makes in units:
                if needs <= have and not makes <= have:
                    have |= makes
                    changed = True
        return goal in have

    searched = 0
    for size in range(len(candidates) + 1):
        found = []
        for chosen in itertools.combinations(candidates, size):
            searched += 1
            if searched > limit:
                return Additions(tuple(found), searched - 1, False)
            if reaches(frozenset(chosen)):
                found.append(chosen)
        if found:
            return Additions(tuple(found), searched, True)
    return Additions((), searched, True)  # only adding the goal itself would do
