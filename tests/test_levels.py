"""FOON's levels of detail for a goal (issue 21, item 4; FOON_API's levels): 3 the whole object, 2
its label and states, 1 its label. Below 3 the goal is the best object that matches: one the
kitchen has or can make, the shallowest, then the lowest id; checked here against the derived
tables read directly, on the universal FOON, for every label several objects share."""

from __future__ import annotations

import json

import pytest

import foonkb
from foonkb.plan.planner import Planner
from foonkb.runtime.errors import FoonkbError


def best_by_hand(con, ids: list[int]) -> int:
    """The object a loose level should pick among ``ids``, from the derived tables."""
    kitchen = {i for (i,) in con.execute("select object_id from kitchen_items").fetchall()}
    reachable = {i for (i,) in con.execute("select object_id from reachable").fetchall()}
    depth = dict(con.execute("select object_id, rounds from depth").fetchall())

    def rank(i: int) -> tuple:
        had = i in kitchen or i in reachable
        return (not had, i not in kitchen, depth.get(i) is None, depth.get(i) or 0, i)

    return min(ids, key=rank)


def test_level_1_takes_the_best_object_of_the_label(universal_con):
    planner = Planner(universal_con)
    shared = universal_con.execute(
        "select label, list(object_id order by object_id) from objects group by label having count(*) > 1 order by label"
    ).fetchall()
    assert len(shared) > 50
    for label, ids in shared:
        goal = planner.find_goal(label, level=1)
        assert goal.label == label and goal.object_id == best_by_hand(universal_con, ids), label


def test_level_2_matches_label_and_states_and_level_3_the_whole_object(universal_con):
    planner = Planner(universal_con)
    rows = universal_con.execute(
        """
        select o.object_id, o.label, coalesce(list(distinct s.state order by s.state) filter (s.state is not null), [])
        from objects o left join object_states s using (object_id)
        group by all order by o.object_id
        """
    ).fetchall()
    by_label_states: dict[tuple[str, tuple[str, ...]], list[int]] = {}
    for object_id, label, states in rows:
        by_label_states.setdefault((label, tuple(states)), []).append(object_id)
    several = [(key, ids) for key, ids in by_label_states.items() if len(ids) > 1]
    assert several
    for (label, states), ids in several:
        text = json.dumps({"label": label, "states": list(states), "ingredients": ["no such thing"]})
        assert planner.find_goal(text, level=2).object_id == best_by_hand(universal_con, ids), (label, states)
        with pytest.raises(FoonkbError, match="no object in the knowledge base is"):
            planner.find_goal(text, level=3)


def test_the_command_and_the_api_say_the_level(run, universal_derived_db):
    result = run("plan", "salad", "--level", "1", "--db", universal_derived_db)
    assert result.exit_code == 0, result.output
    first = result.stderr.splitlines()[0]
    assert first.startswith("goal at level 1 (the label): salad") and first.endswith(")")
    assert run("plan", "--all", "--level", "1", "--db", universal_derived_db).exit_code == 2
    assert run("plan", "salad", "--level", "4", "--db", universal_derived_db).exit_code == 2
    with foonkb.connect(universal_derived_db, read_only=True) as kb:
        answer = kb.plan("salad", level=1)
        assert answer.tree.goal.label == "salad" and answer.tree.goal.object_id == Planner(kb.con).find_goal("salad", 1).object_id
        with pytest.raises(FoonkbError, match="level: one of 1, 2, 3"):
            kb.plan("salad", level=0)
