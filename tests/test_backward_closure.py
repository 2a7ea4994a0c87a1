"""The backward closure of a goal is written once, as the macro ``backward_closure``
(queries/macros/backward_closure.sql); the four queries that read it give, row for row, what
each gave when it wrote its own closure (the former queries, kept verbatim as oracles in
tests/oracle/former_closures/), on the bundled data/ and on the universal FOON."""

from __future__ import annotations

from pathlib import Path

import duckdb
import pytest

from foonkb.runtime.resources import closure_rows, query_text

FORMER = Path(__file__).resolve().parent / "oracle" / "former_closures"
# (query under queries/, the former one, its parameter, how the parameter is given)
QUERIES = [
    ("pddl/closure.sql", "pddl_closure.sql", "goal", "one"),
    ("export/units.sql", "export_units.sql", "goal", "one"),
    ("plan/blocked_objects.sql", "plan_blocked_objects.sql", "goal", "one"),
    ("plan/optimal_candidates.sql", "plan_optimal_candidates.sql", "goals", "list"),
]


def former_and_now(con: duckdb.DuckDBPyConnection, objects: list[int]) -> list[tuple[str, object, list, list]]:
    """For each query and object (and, for the list query, all of them at once): the former
    query's rows and today's."""
    results = []
    for name, former, param, kind in QUERIES:
        old = (FORMER / former).read_text(encoding="utf-8")
        values = [[o] for o in objects] + [objects] if kind == "list" else list(objects)
        if name == "export/units.sql":
            values.append(None)  # every unit
        for value in values:
            results.append(
                (name, value, con.execute(old, {param: value}).fetchall(), closure_rows(con, name, {param: value}))
            )
    return results


def temp_macros(con: duckdb.DuckDBPyConnection) -> int:
    return con.execute(
        "select count(*) from duckdb_functions() where database_name = 'temp' and function_type like '%macro%'"
    ).fetchone()[0]


def closure_objects(con: duckdb.DuckDBPyConnection, goal: int, *tables: str) -> set[int]:
    con.execute(query_text("macros/backward_closure.sql"))
    rows = con.execute("select goal_object_id, object_id from backward_closure([?], ?, ?, ?, ?)", [goal, *tables]).fetchall()
    assert {g for g, _ in rows} <= {goal}
    return {o for _, o in rows}


@pytest.mark.slow  # 206 pairs of queries: over 3 s here
def test_every_query_gives_what_its_own_closure_gave_on_data(sample_derived_db):
    with duckdb.connect(str(sample_derived_db), read_only=True) as con:
        objects = [o for (o,) in con.execute("select object_id from objects order by 1").fetchall()]
        results = former_and_now(con, objects)
    assert len(objects) == 51 and len(results) == 3 * 51 + 1 + 52
    for name, value, old, new in results:
        assert new == old, (name, value)
    assert sum(1 for _, _, old, _ in results if old) == 74  # not all empty


@pytest.mark.slow
def test_every_query_gives_what_its_own_closure_gave_on_the_universal_foon(universal_con):
    goals = [o for (o,) in universal_con.execute("select object_id from goals order by goal_id").fetchall()]
    unreachable = [
        o for (o,) in universal_con.execute(
            "select object_id from objects anti join reachable using (object_id) order by object_id limit 20"
        ).fetchall()
    ]
    results = former_and_now(universal_con, goals + unreachable)
    for name, value, old, new in results:
        assert new == old, (name, value)
    whipped_cream = universal_con.execute("select object_id from goals where label = 'whipped cream'").fetchone()[0]
    blocked = [new for name, value, _, new in results if name == "plan/blocked_objects.sql" and value == whipped_cream]
    assert len(blocked[0]) == 10  # plan --all: "whipped cream [idfs]: cannot be made (10 blocked objects)"


def test_the_closure_stops_where_it_is_told(sample_derived_db):
    with duckdb.connect(str(sample_derived_db), read_only=True) as con:
        goal = con.execute("select object_id from goals order by goal_id limit 1").fetchone()[0]
        everything = closure_objects(con, goal, "produces", "required", "units", "kitchen_items")
        feasible = closure_objects(con, goal, "produces", "required", "unit_depth", "kitchen_items")
        kitchen = {o for (o,) in con.execute("select object_id from kitchen_items").fetchall()}
        assert goal in everything and feasible <= everything
        assert not (everything - {goal}) & kitchen
        assert con.execute("select count(*) from backward_closure([null], 'produces', 'required', 'units', 'kitchen_items')").fetchone() == (0,)


def test_a_connection_keeps_nothing_of_the_macro(sample_derived_db):
    """The planner, pddl and export define the macro for their query and drop it after, so a
    notebook's connection is left as it was."""
    from foonkb.plan.additions import fewest_additions
    from foonkb.plan.pddl import goal_problem
    from foonkb.plan.planner import Planner
    from foonkb.render.export import exported_units

    with duckdb.connect(str(sample_derived_db), read_only=True) as con:
        planner = Planner(con)
        lemonade = planner.find_goal("lemonade")  # the sample's goal the kitchen cannot make
        assert len(planner.blocked_ids(lemonade)) == 3 and temp_macros(con) == 0
        assert fewest_additions(con, lemonade.object_id).sets and temp_macros(con) == 0
        assert goal_problem(con, lemonade).actions and temp_macros(con) == 0
        assert exported_units(con, lemonade.object_id)[0] and temp_macros(con) == 0
        assert any(tree.steps for tree in planner.plan_many(planner.goals(), "fewest-units"))
        assert temp_macros(con) == 0
        with pytest.raises(duckdb.Error):  # not left behind for a later query either
            con.execute("select * from backward_closure([1], 'produces', 'required', 'units', 'kitchen_items')")
