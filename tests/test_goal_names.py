"""``goal_id`` means one thing: a row of the goals file (``goals.goal_id``). Where the planner's
queries and code hold the object a goal names, it is an object id, called ``goal_object_id`` (the
rules' name, as in ``blocked``) or ``object_id``."""

from __future__ import annotations

import re
from pathlib import Path

import duckdb

from foonkb.plan.planner import Planner
from foonkb.runtime.resources import query_text

REPO = Path(__file__).resolve().parent.parent


def test_the_planner_queries_name_the_goals_object_goal_object_id(sample_derived_db):
    with duckdb.connect(str(sample_derived_db), read_only=True) as con:
        goals = dict(con.execute("select object_id, goal_id from goals").fetchall())
        wanted = sorted(goals)
        con.execute(query_text("macros/backward_closure.sql"))
        for name, params in [
            ("plan/tree.sql", {"goals": wanted, "strategy": "idfs", "search_order": False}),
            ("plan/goal_status.sql", {"goals": wanted}),
            ("plan/optimal_candidates.sql", {"goals": wanted}),
        ]:
            cursor = con.execute(query_text(name), params)
            assert cursor.description[0][0] == "goal_object_id", name
            # the values are the goals' object ids, which here differ from their goal_id
            assert {row[0] for row in cursor.fetchall()} <= set(goals), name
        assert any(object_id != goal_id for object_id, goal_id in goals.items())


def test_no_query_calls_an_object_id_goal_id():
    """Every ``goal_id`` in queries/ is the goals table's column (``goals.goal_id``, ``g.goal_id``
    with ``goals g``), in a query that reads ``goals``."""
    for path in sorted((REPO / "queries").rglob("*.sql")):
        text = "\n".join(line.split("--")[0] for line in path.read_text(encoding="utf-8").splitlines())
        if re.search(r"\bgoal_id\b", text):
            assert re.search(r"\b(from|join)\s+goals\b", text), path


def test_the_planner_finds_a_goal_by_its_object_id(sample_derived_db):
    with duckdb.connect(str(sample_derived_db), read_only=True) as con:
        object_id, goal_id = con.execute("select object_id, goal_id from goals order by goal_id limit 1").fetchone()
        planner = Planner(con)
        goal = planner.goal_by_object_id(object_id)
        assert (goal.object_id, goal.goal_id) == (object_id, goal_id)
        assert not hasattr(planner, "goal_by_id")
