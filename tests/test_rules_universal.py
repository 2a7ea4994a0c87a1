"""rules/reachability.dl on the universal FOON: the issue's figures, stored by `foonkb derive`."""

from __future__ import annotations

import duckdb
import pytest
from conftest import VECTORS

from foonkb.datalog import souffle_path

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def derived(universal_derived_db):
    con = duckdb.connect(str(universal_derived_db), read_only=True)
    yield con
    con.close()


def scalar(con, sql, *params):
    return con.execute(sql, list(params)).fetchall()[0][0]


def test_reachable_and_feasible_counts(derived):
    assert scalar(derived, "select count(*) from reachable") == 4191
    assert scalar(derived, "select count(*) from feasible") == 2306


def test_required_inputs_equal_the_vector_need_relation(derived):
    need = {
        tuple(int(v) for v in line.split("\t")[::2])
        for line in (VECTORS / "chain_universal_foon" / "need.facts").read_text().splitlines()
    }
    assert set(derived.execute("select unit_id, object_id from required").fetchall()) == need


@pytest.mark.parametrize("label,depth", [("greek salad", 13), ("macaroni", 5), ("sweet potato", 3), ("ice", 1)])
def test_goal_depths(derived, label, depth):
    got = scalar(derived, "select rounds from goals g join depth using (object_id) where g.label = ?", label)
    assert got == depth


def test_depth_is_one_per_reachable_object(derived):
    assert scalar(derived, "select count(*) from depth") == 4191
    assert scalar(derived, "select count(distinct object_id) from depth") == 4191
    # a unit is one more than its deepest required input (spot-check the definition)
    violations = scalar(
        derived,
        """
        select count(*) from unit_depth ud
        where ud.rounds <> 1 + coalesce((select max(dp.rounds) from required r join depth dp using (object_id)
                                         where r.unit_id = ud.unit_id), 0)
        """,
    )
    assert violations == 0


@pytest.mark.parametrize("label,size", [("whipped cream", 10), ("fried rice", 25)])
def test_unreachable_goals_and_blocked_sets(derived, label, size):
    goal = scalar(derived, "select object_id from goals where label = ?", label)
    assert scalar(derived, "select count(*) from reachable where object_id = ?", goal) == 0
    assert scalar(derived, "select count(*) from blocked where goal_object_id = ?", goal) == size
    assert scalar(derived, "select count(*) from blocked where goal_object_id = ? and object_id = ?", goal, goal) == 1
    assert scalar(derived, "select count(*) from missing where goal_object_id = ?", goal) == 0  # they fail on cycles


def test_only_two_goals_unreachable(derived):
    assert scalar(derived, "select count(*) from goals where object_id not in (select object_id from reachable)") == 2


def test_derivation_is_recorded(derived):
    # One engine for the rules' outputs; the planner's choice tables and the cook's classes
    # (queries/derive/cook_classes.sql) are listed as made by SQL.
    assert scalar(derived, "select count(distinct engine) from derivation where engine <> 'sql'") == 1
    assert derived.execute("select relation from derivation where engine = 'sql' order by 1").fetchall() == [
        ("choice",), ("cook_term",), ("food_role",), ("motion_class",), ("place_class",), ("required_input",)
    ]
    assert scalar(derived, "select count(*) from derivation") == 10 + 2 + 4  # every .output, the choices, the classes


@pytest.mark.skipif(souffle_path() is None, reason="the souffle binary is not installed here (not on PATH, FOONKB_SOUFFLE unset)")
def test_souffle_and_embedded_agree_on_the_rules(universal_db, tmp_path):
    from foonkb.loader import export_facts

    from foonkb.datalog import run
    from foonkb.derive.derive import rules_path
    from foonkb.runtime.database import open_database

    export_facts(open_database(universal_db), tmp_path / "facts")
    for engine in ("souffle", "duckdb"):
        run(rules_path(), tmp_path / "facts", tmp_path / engine, engine=engine)
    for csv in (tmp_path / "souffle").glob("*.csv"):
        assert set(csv.read_text().splitlines()) == set((tmp_path / "duckdb" / csv.name).read_text().splitlines())


def test_both_embedded_strategies_agree_on_the_rules(universal_db, tmp_path):
    """The one-query form (used at this size) and the statement loop (used at 100x) give the same relations."""
    from foonkb.loader.facts import fact_query

    from foonkb.datalog import Evaluator, compile_file
    from foonkb.derive.derive import rules_path
    from foonkb.runtime.database import open_database

    checked = compile_file(rules_path())
    outputs = {}
    for recursive_query in (True, False):
        con = open_database(universal_db)
        evaluator = Evaluator(checked, recursive_query=recursive_query, con=con)
        for directive in checked.program.io("input"):
            evaluator.load_query(directive.relation, fact_query(directive.relation))
        evaluator.run()
        outputs[recursive_query] = {d.relation: set(evaluator.rows(d.relation)) for d in checked.program.io("output")}
        con.close()
    assert outputs[True] == outputs[False]
    assert len(outputs[True]["reachable"]) == 4191


def test_the_choice_tables_are_the_same_filled_at_once_or_one_strategy_at_a_time(universal_derived_db, tmp_path, monkeypatch):
    """store_choices fills the choice table in one statement below CHOICES_AT_ONCE_BELOW units and
    one strategy at a time above: both ways give the same rows, in strategy order. The edges tree.sql
    closes over (each choice's required inputs) come from one strategy-free table, required_input."""
    import shutil

    import duckdb

    import foonkb.plan.planner
    from foonkb.plan.planner import store_choices

    tables = {}
    for way, below in (("at once", 10**9), ("per strategy", 0)):
        copy = tmp_path / f"{way}.duckdb"
        shutil.copy(universal_derived_db, copy)
        monkeypatch.setattr(foonkb.plan.planner, "CHOICES_AT_ONCE_BELOW", below)
        with duckdb.connect(str(copy)) as con:
            store_choices(con)
            tables[way] = (
                con.execute("select * from choice").fetchall(),
                con.execute(
                    "select c.strategy, c.object_id, r.position, r.input_object_id from choice c join required_input r using (unit_id)"
                ).fetchall(),
                con.execute("select * from required_input").fetchall(),
            )
    at_once, per_strategy = tables["at once"], tables["per strategy"]
    # 48,639 chosen edges over six strategies, from 5,947 required inputs stored once
    assert len(at_once[0]) == 18_450 and len(at_once[1]) == 48_639 and len(at_once[2]) == 5_947
    assert sorted(at_once[0]) == sorted(per_strategy[0]) and sorted(at_once[1]) == sorted(per_strategy[1])
    assert at_once[2] == per_strategy[2] == sorted(at_once[2])  # in unit and position order
    # Sorted by strategy either way (a query for one strategy skips the others' row groups).
    for rows in (at_once[0], per_strategy[0]):
        strategies = [row[0] for row in rows]
        assert strategies == sorted(strategies)
