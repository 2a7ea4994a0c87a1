"""Empty and degenerate input and answers: an empty FOON file, a unit with no inputs, an empty tree,
a goal the kitchen holds, an unreachable object that is no goal.

From the hostile rounds of issues 11 and 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import json

import duckdb
import pytest
from conftest import kitchen_folder

# ---- 6. empty or meaningless input -----------------------------------------------------------------

def test_an_empty_foon_file_is_an_error(run, tmp_path):
    folder = kitchen_folder(tmp_path, foon="// nothing here\n")
    result = run("load", folder, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1
    assert result.output == f"foonkb: {folder / 'FOON.txt'}: holds no functional unit; an empty FOON file is not a knowledge base\n"


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_unit_with_no_inputs_is_a_bad_block(run, tmp_path):
    folder = kitchen_folder(tmp_path, foon="//\nO\twater\nS\tcold\nM\tboil\nO\twater\nS\thot\n//\nM\tconjure\nO\tgold\nS\tshiny\n//\n")
    db = tmp_path / "kb.duckdb"
    result = run("load", folder, "--db", db)
    assert result.exit_code == 1
    assert result.output == f"foonkb: {folder / 'FOON.txt'}:8: unit has no input objects: it would make its outputs from nothing\n"
    skipped = run("load", folder, "--db", db, "--skip-bad-blocks")
    assert skipped.exit_code == 0 and "skipped block" in skipped.output
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select line, kind from load_warnings").fetchall() == [(8, "skipped block")]
    assert con.execute("select count(*) from units").fetchall() == [(1,)]
    con.close()


def test_the_universal_foon_records_its_notes(run, universal_db):
    con = duckdb.connect(str(universal_db), read_only=True)
    rows = con.execute("select message from load_warnings where kind = 'note'").fetchall()
    con.close()
    makes_nothing = [m for (m,) in rows if m.endswith("has no output objects: it makes nothing")]
    bare = [m for (m,) in rows if "is a bare tool" in m]
    assert (len(makes_nothing), len(bare), len(rows)) == (1, 141, 142)


def test_an_empty_tree_does_not_replay(run, sample_db, tmp_path):
    (tmp_path / "empty.json").write_text('{"steps": []}\n')
    result = run("validate", tmp_path / "empty.json", "--db", sample_db)
    assert result.exit_code == 1
    assert result.output == (
        f"foonkb: {tmp_path / 'empty.json'}: holds no functional unit: there is nothing to replay (and no goal is given)\n"
    )
    (tmp_path / "empty.txt").write_text("//\n")
    assert run("validate", tmp_path / "empty.txt", "--db", sample_db).exit_code == 1


# ---- 9. degenerate answers ----------------------------------------------------------------------------

@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_what_plan_writes_for_a_goal_in_the_kitchen_replays(run, sample_derived_db, tmp_path):
    sugar = '{"label": "sugar", "states": ["granulated"], "container": "bowl"}'
    for form in ("foon", "json"):
        out = tmp_path / f"sugar.{form}"
        result = run("plan", sugar, "--db", sample_derived_db, "-f", form, "-o", out)
        assert result.exit_code == 0 and "already in the kitchen" in result.output
        goal = [] if form == "json" else ["--goal", sugar]  # the JSON names its goal
        checked = run("validate", out, "--db", sample_derived_db, *goal)
        assert checked.exit_code == 0, checked.output
        assert checked.output.splitlines()[-2:] == ["goal reached: sugar (granulated) in [bowl]", "replays"]
    # Without a goal the kitchen has, an empty tree still replays nothing.
    tea = json.dumps({"label": "tea", "states": ["brewed"], "container": "mug"})
    result = run("validate", tmp_path / "sugar.foon", "--db", sample_derived_db, "--goal", tea)
    assert result.exit_code == 1 and "holds no functional unit, and the kitchen has no tea (brewed) in [mug]" in result.output


@pytest.mark.slow
def test_an_unreachable_object_that_is_no_goal_is_explained(universal_con):
    from foonkb.plan.planner import Planner

    planner = Planner(universal_con)
    # blocked_objects.sql, taken for any object, is the rules' blocked relation for every goal.
    for goal in planner.goals():
        stored = [o for (o,) in universal_con.execute("select object_id from blocked where goal_object_id = ? order by 1", [goal.object_id]).fetchall()]
        assert planner.blocked_ids(goal) == stored, goal.label
    from foonkb.plan.replay import kitchen_from_database
    from foonkb.render.answer import answer_many

    pudding_mix = next(
        planner.goal_by_object_id(o)
        for (o,) in universal_con.execute(
            "select o.object_id from objects o anti join reachable r using (object_id) "
            "where o.label = 'pudding mix' order by 1"
        ).fetchall()
    )
    assert pudding_mix.object_id not in {g.object_id for g in planner.goals()}
    (answer,) = answer_many(planner, [pudding_mix], "idfs", kitchen_from_database(universal_con))
    assert answer.status == "cannot be made" and len(answer.tree.blocked) == 2
    assert answer.explanation[-2] == "Fewest kitchen additions that make it reachable (1 object); add this:"
