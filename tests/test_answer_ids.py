"""Answers join by id: every node of ``plan -f json``, ``adapt -f json`` and the API carries its
``object_id``, each step its ``unit_id``, the goal its ``object_id`` and, where it is a listed
goal, its ``goal_id``; joined to ``objects``, ``units`` and ``goals`` by those ids alone (no
text is matched), the rows are the answer's own."""

from __future__ import annotations

import json
from pathlib import Path

import duckdb
import pytest
from conftest import FOON, need_shared

import foonkb


def _plan_json(run, db: Path, goal: str, *options: str) -> dict:
    result = run("plan", goal, "--db", str(db), "-f", "json", *options)
    assert result.exit_code in (0, 1), result.output
    return json.loads(result.stdout)


def _nodes(document: dict) -> list[dict]:
    return [node for step in document["steps"] for side in ("input_nodes", "output_nodes") for node in step[side]]


def _text_of(con: duckdb.DuckDBPyConnection, object_id: int) -> str:
    (text,) = con.execute("select text from object_text where object_id = ?", [object_id]).fetchone()
    return text


def _describe(node: dict) -> str:
    from foonkb.foon.model import FoonObject

    return FoonObject(node["label"], tuple(node["states"]), tuple(node["ingredients"]), node["container"]).describe()


def test_a_plans_json_joins_objects_units_and_goals_by_id(run, sample_derived_db):
    document = _plan_json(run, sample_derived_db, "scrambled eggs")
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    try:
        # The goal: its object and its line of the goals file, by id.
        goal = document["goal"]
        assert con.execute(
            "select g.label, g.object_id from goals g where g.goal_id = ?", [goal["goal_id"]]
        ).fetchone() == ("scrambled eggs", goal["object_id"])
        assert _text_of(con, goal["object_id"]) == _describe(goal)
        # Every node and every step, joined by id in one query over the JSON itself.
        con.execute("create temp table answer as select * from read_json_auto(?)", [str(_write(document))])
        joined = con.execute(
            """
            with step as (select unnest(steps) as s from answer),
                 node as (select s.unit_id, s.motion_node, unnest(s.input_nodes || s.output_nodes) as n from step)
            select node.unit_id, u.motion, node.motion_node, (node.n).object_id, t.text
            from node
            join units u using (unit_id)
            join object_text t on t.object_id = (node.n).object_id
            order by all
            """
        ).fetchall()
        nodes = _nodes(document)
        assert len(joined) == len(nodes) == 21
        assert all(motion == motion_node for _, motion, motion_node, _, _ in joined)
        by_id = {object_id: text for _, _, _, object_id, text in joined}
        assert all(by_id[node["object_id"]] == _describe(node) for node in nodes)
    finally:
        con.close()


def _write(document: dict) -> Path:
    import tempfile

    path = Path(tempfile.mkdtemp(prefix="foonkb-ids-")) / "answer.json"
    path.write_text(json.dumps([document]))
    return path


def test_a_goal_no_goals_line_names_has_a_null_goal_id(run, sample_derived_db):
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    try:
        (object_id,) = con.execute(
            "select object_id from reachable where object_id not in (select object_id from goals) "
            "and object_id not in (select object_id from kitchen_items) order by object_id limit 1"
        ).fetchone()
    finally:
        con.close()
    goal = _plan_json(run, sample_derived_db, str(object_id))["goal"]
    assert (goal["object_id"], goal["goal_id"]) == (object_id, None)


def test_what_blocks_a_goal_and_what_to_add_carry_their_ids(run, sample_derived_db):
    document = _plan_json(run, sample_derived_db, "lemonade")
    assert document["status"] == "cannot be made"
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    try:
        blocked = {o for (o,) in con.execute(
            "select b.object_id from blocked b join goals g on b.goal_object_id = g.object_id where g.goal_id = ?",
            [document["goal"]["goal_id"]],
        ).fetchall()}
        assert {node["object_id"] for node in document["blocked"]} == blocked
        for node in document["blocked"] + [n for group in document["fewest_additions"] for n in group]:
            assert _text_of(con, node["object_id"]) == _describe(node)
    finally:
        con.close()


def test_a_plan_with_ids_reads_back_in_validate(run, sample_derived_db, tmp_path):
    tree = tmp_path / "eggs.json"
    assert run("plan", "scrambled eggs", "--db", str(sample_derived_db), "-f", "json", "-o", str(tree)).exit_code == 0
    result = run("validate", str(tree), "--db", str(sample_derived_db))
    assert result.exit_code == 0, result.output


def test_the_apis_steps_join_objects_by_id(sample_derived_db):
    with foonkb.connect(sample_derived_db, read_only=True) as kb:
        answer = kb.plan("scrambled eggs")
        assert [(answer.tree.goal.object_id, answer.tree.goal.goal_id)] == kb.sql(
            "select object_id, goal_id from goals where label = 'scrambled eggs'"
        ).fetchall()
        for step in answer.steps:
            assert len(step.input_ids) == len(step.inputs) and len(step.output_ids) == len(step.outputs)
        answer.to_relation("steps")
        rows = kb.sql(
            "select s.step, t.text from (select step, unnest(input_ids) as object_id from steps) s "
            "join object_text t using (object_id) order by s.step, t.text"
        ).fetchall()
    expected = sorted((n, o.describe()) for n, s in enumerate(answer.steps, start=1) for o in s.inputs)
    assert rows == expected


@pytest.mark.slow
def test_an_adapted_tree_gives_the_kbs_ids_and_null_for_new_objects(run, tmp_path):
    need_shared()
    db = tmp_path / "u22.duckdb"
    assert run("load", str(FOON / "universal-2022"), "--db", str(db)).exit_code == 0
    assert run("derive", "--db", str(db)).exit_code == 0
    # null: the knowledge base holds no such object. The default design composes the salad of the
    # recipe's own food: the uncooked noodle boiled in its own pot (noodle (cooked) in [pot], an
    # object the knowledge base holds: unit 1027's), each ingredient joining the salad bowl and the
    # cooked noodle last, drained into the strainer (an object it does not hold), each step making a
    # mixture the knowledge base does not hold, then served onto a plate. The edit
    # design (--design edit): the ingredients put in the reference's salad bowl, and the adapted salad.
    expected = {
        "skeleton": [  # drained into the strainer, then served onto a plate last (tests/test_adapt_order_and_finish.py)
            "noodle (cooked) in [strainer]",
            "salad (mixed) containing {ranch dressing, corn, green bean, cheddar, cilantro, noodle} in [plate]",
            "salad (mixed) containing {ranch dressing, corn, green bean, cheddar, cilantro, noodle} in [salad bowl]",
            "salad containing {ranch dressing, corn, green bean, cheddar, cilantro, noodle} in [salad bowl]",
            "salad containing {ranch dressing, corn, green bean, cheddar, cilantro} in [salad bowl]",
            "salad containing {ranch dressing, corn, green bean, cheddar} in [salad bowl]",
            "salad containing {ranch dressing, corn, green bean} in [salad bowl]",
            "salad containing {ranch dressing, corn} in [salad bowl]",
            "salad containing {ranch dressing} in [salad bowl]",
        ],
        "edit": [  # the kitchen's ranch dressing, a kind of the listed salad dressing (no vaguer kind stands in)
            "cheddar (grated) in [salad bowl]",
            "cilantro (chopped) in [salad bowl]",
            "corn (whole) in [salad bowl]",
            "green bean (whole) in [salad bowl]",
            "noodle (uncooked) in [salad bowl]",
            "salad (mixed) containing {cheddar, cilantro, corn, green bean, noodle, ranch dressing} in [salad bowl]",
        ],
    }
    for design, new_objects in expected.items():
        out = tmp_path / f"salad-{design}.json"
        recipe = str(FOON / "recipe1m" / "test" / "00a7b36a48.json")
        result = run("adapt", recipe, "--db", str(db), "-f", "json", "-o", str(out), "--design", design)
        assert result.exit_code == 0, result.output
        document = json.loads(out.read_text())
        con = duckdb.connect(str(db), read_only=True)
        try:
            nodes = _nodes(document) + [document["goal"], document["dish"]["object"]]
            nodes += [m["stands_for_it"] for m in document["ingredients"] if m["stands_for_it"]] + document["brought"]
            new = [n for n in nodes if n["object_id"] is None]
            held = [n for n in nodes if n["object_id"] is not None]
            assert all(_text_of(con, n["object_id"]) == _describe(n) for n in held)
            texts = {t for (t,) in con.execute("select text from object_text").fetchall()}
            assert new and all(_describe(n) not in texts for n in new)
            assert document["goal"]["object_id"] is None
            assert document["dish"]["object"]["object_id"] == document["dish"]["object_id"] == 4194
            assert sorted({_describe(n) for n in new}) == new_objects, design
        finally:
            con.close()


@pytest.mark.slow
def test_blocked_joins_goals_on_the_goals_object(universal_con):
    """``blocked.goal_object_id`` is the goal's object (``goals.object_id``), never ``goals.goal_id``:
    the join on the object gives the 35 blocked objects of the two goals the kitchen cannot reach."""
    con = universal_con
    assert con.execute(
        "select count(*) from goals g join blocked b on b.goal_object_id = g.object_id"
    ).fetchone() == (35,)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_plans_goal_with_its_ids_plans_again_and_a_wrong_id_is_refused(run, sample_derived_db):
    goal = _plan_json(run, sample_derived_db, "scrambled eggs")["goal"]
    again = _plan_json(run, sample_derived_db, json.dumps(goal))
    assert again["status"] == "valid" and again["goal"] == goal
    wrong = run("plan", json.dumps(goal | {"object_id": goal["object_id"] + 1}), "--db", str(sample_derived_db))
    assert wrong.exit_code == 1
    assert wrong.output.strip().splitlines()[-1] == (
        f"foonkb: goal: scrambled eggs (cooked) in [frying pan] is object {goal['object_id']}, "
        f"not object_id {goal['object_id'] + 1}"
    )


def test_every_object_of_the_knowledge_base_is_found_by_its_identity(sample_derived_db):
    """queries/api/object_ids.sql (what adapt's nodes are given their ids by) finds each object of
    the knowledge base as itself, and an object it does not hold not at all."""
    from foonkb.foon.model import FoonObject
    from foonkb.plan.planner import Planner

    con = duckdb.connect(str(sample_derived_db), read_only=True)
    try:
        planner = Planner(con)
        objects = planner.objects(i for (i,) in con.execute("select object_id from objects").fetchall())
        reordered = {i: FoonObject(o.label, o.states[::-1], o.ingredients[::-1], o.container) for i, o in objects.items()}
        found = planner.ids_of([*reordered.values(), FoonObject("egg", ("whole",), (), "salad bowl")])
    finally:
        con.close()
    assert len(objects) == 51
    assert found == {o.key: i for i, o in reordered.items()}
