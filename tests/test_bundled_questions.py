"""The bundled questions count what their comments say: needs_knife the task trees `plan` gives
(not every goal's backward closure), and the per-file questions tell nothing on a FOON read from one file.
"""

from __future__ import annotations

import json

import duckdb
import pytest
from conftest import REPO

import foonkb

NEEDS_KNIFE = REPO / "rules" / "questions" / "needs_knife.dl"


# Every goal's backward closure (every unit making it, or an input of such a unit, again and
# again), with a knife among its units' inputs: what needs_knife counted before.
CLOSURE_KNIFE = """
with recursive goal_unit(goal_object_id, unit_id) as (
    select g.object_id, o.unit_id from goals g join unit_outputs o on o.object_id = g.object_id
    union
    select gu.goal_object_id, o.unit_id
    from goal_unit gu join unit_inputs i on i.unit_id = gu.unit_id join unit_outputs o on o.object_id = i.object_id
)
select count(distinct gu.goal_object_id) from goal_unit gu
join unit_inputs i on i.unit_id = gu.unit_id join objects k on k.object_id = i.object_id and k.label = 'knife'
"""


def _knife_dishes(run, db) -> list[str]:
    result = run("datalog", NEEDS_KNIFE, "--db", db, "--print", "--format", "json")
    assert result.exit_code == 0, result.output
    return sorted(row["dish"] for row in json.loads(result.stdout)["needs_knife"])


def _planned_with_a_knife(db) -> tuple[list[str], int]:
    """The goals whose idfs tree, planned here, has a step taking a knife; and how many have a tree."""
    with foonkb.connect(db, read_only=True) as kb:
        answers = kb.plan_many([row[1] for row in kb.goals().fetchall()], "idfs")
    knife = sorted({a.tree.goal.label for a in answers if any(o.label == "knife" for s in a.steps for o in s.inputs)})
    return knife, sum(1 for a in answers if a.steps)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_needs_knife_counts_the_trees_plan_gives_on_the_sample(run, sample_derived_db):
    planned, with_tree = _planned_with_a_knife(sample_derived_db)
    assert _knife_dishes(run, sample_derived_db) == planned
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    try:
        assert con.execute(CLOSURE_KNIFE).fetchall() == [(3,)]  # lemonade's closure takes a knife, its tree does not exist
    finally:
        con.close()
    assert (planned, with_tree) == (["salad", "sweet potato"], 4)


@pytest.mark.slow
def test_needs_knife_counts_the_trees_plan_gives_on_the_universal_foon(run, universal_derived_db):
    planned, with_tree = _planned_with_a_knife(universal_derived_db)
    assert _knife_dishes(run, universal_derived_db) == planned
    assert (len(planned), with_tree) == (14, 23)
    assert "whipped cream" not in planned and "fried rice" not in planned  # no tree: the kitchen cannot make them
    con = duckdb.connect(str(universal_derived_db), read_only=True)
    try:
        assert con.execute(CLOSURE_KNIFE).fetchall() == [(25,)]  # what the closure says, docs/datalog.md's other figure
    finally:
        con.close()


def test_the_other_questions_say_they_count_backward_closures():
    for name in ("shared_subtrees", "unused_kitchen"):
        for path in (REPO / "rules" / "questions" / f"{name}.dl", REPO / "queries" / "questions" / f"{name}.sql"):
            header = path.read_text().split(".decl")[0].split("with recursive")[0]
            assert "backward closure" in header and "not the task tree" in header, path


# ---- explanations and the examples of docs/api.md and docs/planning.md ----------------------

@pytest.mark.slow
def test_the_per_file_questions_tell_nothing_on_the_universal_foon(run, universal_derived_db):
    """Why the report leaves them out of a one-file FOON: one row about the file, or none."""
    rows = {
        name: len(json.loads(run("sql", "--db", universal_derived_db, "--file", f"queries/analytics/{name}.sql", "-f", "json").stdout))
        for name in ("units_per_recipe", "recipes_per_dish", "shared_intermediates")
    }
    assert rows == {"units_per_recipe": 1, "recipes_per_dish": 1, "shared_intermediates": 0}
