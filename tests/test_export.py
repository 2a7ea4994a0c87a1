"""`foonkb export`: the merged FOON back out as FOON text, JSON or GraphML; text and JSON load back
into the same units and objects."""

from __future__ import annotations

import json
from xml.etree import ElementTree

import duckdb
import networkx
import pytest

from foonkb.render.export import export_text


def exported(db, output_format: str, goal: int | None = None) -> str:
    con = duckdb.connect(str(db), read_only=True)
    try:
        return export_text(con, output_format, goal)
    finally:
        con.close()


def counts(db) -> tuple[int, int]:
    con = duckdb.connect(str(db), read_only=True)
    try:
        return con.execute("select (select count(*) from units), (select count(*) from objects where in_foon)").fetchone()
    finally:
        con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("output_format", ["foon", "json"])
def test_an_export_loads_back_into_the_same_foon(run, sample_db, tmp_path, output_format):
    out = tmp_path / f"merged.{'txt' if output_format == 'foon' else 'json'}"
    result = run("export", "--db", sample_db, "-f", output_format, "-o", out)
    assert result.exit_code == 0 and result.output == f"wrote {out}\n"
    again = tmp_path / "again.duckdb"
    assert run("load", out, "--db", again).exit_code == 0
    assert counts(again) == counts(sample_db)
    # The same units in the same order: exporting the reloaded FOON gives the same file.
    assert exported(again, output_format) == out.read_text()


def test_the_universal_foon_round_trips(run, universal_db, tmp_path):
    out = tmp_path / "universal.txt"
    assert run("export", "--db", universal_db, "-o", out).exit_code == 0
    again = tmp_path / "again.duckdb"
    assert run("load", out, "--db", again).exit_code == 0
    assert counts(again) == counts(universal_db) == (2376, 4305)
    assert exported(again, "foon") == out.read_text()


def test_graphml_opens_in_networkx_with_every_unit_and_object(run, sample_db, tmp_path):
    out = tmp_path / "foon.graphml"
    assert run("export", "--db", sample_db, "-f", "graphml", "-o", out).exit_code == 0
    graph = networkx.read_graphml(out)
    con = duckdb.connect(str(sample_db), read_only=True)
    units, objects, inputs, outputs = con.execute(
        "select (select count(*) from units), (select count(distinct object_id) from (select object_id from unit_inputs "
        "union select object_id from unit_outputs)), (select count(*) from unit_inputs), (select count(*) from unit_outputs)"
    ).fetchone()
    rate = con.execute("select m.success_rate from units u join motions m using (motion) where u.unit_id = 0").fetchone()[0]
    con.close()
    kinds = [data["kind"] for _, data in graph.nodes(data=True)]
    assert kinds.count("motion") == units and kinds.count("object") == objects
    assert graph.number_of_edges() == inputs + outputs
    assert all(graph.nodes[s]["kind"] == "object" for s, _, d in graph.edges(data=True) if d["side"] == "input")
    assert graph.nodes["u0"].get("success_rate") == rate
    assert graph.nodes["o0"]["text"]  # the readable line


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_goals_sub_network_is_its_backward_closure(run, sample_derived_db, tmp_path):
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    (goal,) = con.execute("select object_id from goals where label = 'scrambled eggs'").fetchone()
    con.close()
    result = run("export", "--db", sample_derived_db, "-f", "json", "--goal", "scrambled eggs")
    assert result.exit_code == 0
    units = json.loads(result.output)
    made = {json.dumps(o, sort_keys=True) for u in units for o in u["output_nodes"]}
    assert units and len(units) < len(json.loads(exported(sample_derived_db, "json")))
    assert json.loads(exported(sample_derived_db, "json", goal)) == units
    # Every input is made by a unit of the sub-network, or is a kitchen item.
    kitchen = {json.dumps(o, sort_keys=True) for o in json.loads(exported_kitchen(sample_derived_db))}
    for unit in units:
        for obj in unit["input_nodes"]:
            key = json.dumps(obj, sort_keys=True)
            assert key in made or key in kitchen, obj


def exported_kitchen(db) -> str:
    from foonkb.plan.planner import Planner

    con = duckdb.connect(str(db), read_only=True)
    try:
        ids = [i for (i,) in con.execute("select object_id from kitchen_items").fetchall()]
        from foonkb.foon.writers import object_json

        return json.dumps([object_json(o) for o in Planner(con, str(db)).objects(ids).values()])
    finally:
        con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_export_writes_to_standard_output_and_checks_its_goal(run, sample_db, sample_derived_db):
    result = run("export", "--db", sample_db)
    assert result.exit_code == 0 and result.output.startswith("//\n") and result.output == exported(sample_db, "foon")
    assert ElementTree.fromstring(run("export", "--db", sample_db, "-f", "graphml", "-o", "-").output.encode())
    missing = run("export", "--db", sample_derived_db, "--goal", "no such dish")
    assert missing.exit_code == 1 and missing.output.count("\n") == 1
