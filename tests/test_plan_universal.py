"""Task tree retrieval on the universal FOON: the paper's Tables 1 and 2, and plans that replay."""

from __future__ import annotations

import json
import shutil

import duckdb
import pytest
from conftest import FOON

from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.plan.strategies import DEFAULT_STRATEGIES, PAPER_STRATEGIES
from foonkb.render.answer import CANNOT_BE_MADE, DOES_NOT_REPLAY, VALID, answer_many

pytestmark = pytest.mark.slow

# ../shared/docs/reference-semantics.md, Tables 1 and 2: (lines, units) per strategy.
PAPER_TABLES = {
    "greek salad": {"paper-idfs": (378, 28), "paper-h1": (490, 35), "paper-h2": (380, 28)},
    "macaroni": {"paper-idfs": (99, 7), "paper-h1": (113, 7), "paper-h2": (109, 8)},
    "whipped cream": {"paper-idfs": (187, 10), "paper-h1": (196, 10), "paper-h2": (267, 15)},
    "ice": {"paper-idfs": (19, 1), "paper-h1": (17, 1), "paper-h2": (17, 1)},
    "sweet potato": {"paper-idfs": (30, 3), "paper-h1": (30, 3), "paper-h2": (30, 3)},
}
UNREACHABLE = {"whipped cream", "fried rice"}


@pytest.fixture(scope="module")
def con(universal_con):
    return universal_con


@pytest.fixture(scope="module")
def planner(con):
    return Planner(con)


@pytest.fixture(scope="module")
def answers(planner, con):
    kitchen = kitchen_from_database(con)
    goals = planner.goals()
    return {s: answer_many(planner, goals, s, kitchen) for s in DEFAULT_STRATEGIES + PAPER_STRATEGIES}


def by_goal(answers, strategy):
    return {a.tree.goal.label: a for a in answers[strategy]}


def test_the_paper_five_are_the_first_five_goals(planner):
    assert {g.label for g in planner.goals()[:5]} == set(PAPER_TABLES)


@pytest.mark.parametrize("goal", list(PAPER_TABLES))
@pytest.mark.parametrize("strategy", PAPER_STRATEGIES)
def test_tables_1_and_2_cell_for_cell(answers, goal, strategy):
    tree = by_goal(answers, strategy)[goal].tree
    assert (tree.lines, len(tree.steps)) == PAPER_TABLES[goal][strategy]
    assert len(tree.text().splitlines()) == tree.lines


def test_every_default_plan_replays_and_only_two_goals_cannot_be_made(answers):
    for strategy in DEFAULT_STRATEGIES:
        statuses = {label: a.status for label, a in by_goal(answers, strategy).items()}
        assert len(statuses) == 25
        assert {g for g, s in statuses.items() if s == CANNOT_BE_MADE} == UNREACHABLE, strategy
        assert {s for g, s in statuses.items() if g not in UNREACHABLE} == {VALID}, strategy


def test_default_plans_are_written_in_depth_order(answers):
    for strategy in DEFAULT_STRATEGIES:
        for answer in answers[strategy]:
            depths = [step.depth for step in answer.tree.steps]
            assert None not in depths
            assert depths == sorted(depths)
            if depths:
                assert depths[-1] == answer.tree.depth  # the last step makes the goal at its depth


def test_idfs_trees_are_the_shallowest(answers):
    idfs = by_goal(answers, "idfs")
    assert idfs["greek salad"].tree.depth == 13
    assert idfs["macaroni"].tree.depth == 5


def test_paper_trees_that_fail_replay_are_counted(answers):
    """A figure, not a failure: most paper-mode trees ask for something before it is made."""
    failing = {s: sum(a.status == DOES_NOT_REPLAY for a in answers[s]) for s in PAPER_STRATEGIES}
    print(f"paper-mode trees that do not replay (of 25): {failing}")
    for strategy, count in failing.items():
        assert 0 < count < 25, strategy
    # Unreachable goals still get a paper tree, and it can never replay in any order.
    for strategy in PAPER_STRATEGIES:
        for goal in UNREACHABLE:
            answer = by_goal(answers, strategy)[goal]
            assert answer.status == DOES_NOT_REPLAY and not answer.replay.any_order


def test_whipped_cream_is_explained_with_the_fewest_additions(answers):
    answer = by_goal(answers, "idfs")["whipped cream"]
    assert len(answer.tree.blocked) == 10
    assert answer.additions_search.complete
    assert {len(group) for group in answer.additions} == {1}
    assert "mixing bowl containing {pudding} in [mixer]" in {group[0].describe() for group in answer.additions}


def test_the_addition_really_makes_whipped_cream_reachable(tmp_path):
    """Independent of the search: load the FOON again with the addition in the kitchen, derive."""
    from foonkb.loader import Sidecars, load

    from foonkb.derive.derive import derive

    kitchen = json.loads((FOON / "universal" / "kitchen.json").read_text())
    kitchen.append({"label": "mixing bowl", "states": [], "ingredients": ["pudding"], "container": "mixer"})
    (tmp_path / "kitchen.json").write_text(json.dumps(kitchen))
    db = tmp_path / "added.duckdb"
    load([FOON / "universal"], db, Sidecars(kitchen=tmp_path / "kitchen.json"))
    derive(db, engine="duckdb")
    con = duckdb.connect(str(db), read_only=True)
    planner = Planner(con)
    (answer,) = answer_many(planner, [planner.find_goal("whipped cream")], "h1", kitchen_from_database(con))
    assert answer.status == VALID
    assert answer.tree.steps
    con.close()


def test_every_written_plan_passes_the_validate_command(run, universal_derived_db, tmp_path):
    """--all writes one file per goal and strategy; the validate command replays each from the file."""
    out = tmp_path / "plans"
    result = run("plan", "--all", "--db", universal_derived_db, "-o", out, "-s", "idfs", "-s", "h1", "-s", "h2")
    assert result.exit_code == 0, result.output
    files = sorted(out.glob("*.txt"))
    assert len(files) == 3 * 23
    for path in files:
        goal = path.name.split(".")[0].replace("_", " ")
        checked = run("validate", path, "--db", universal_derived_db, "--goal", goal)
        assert checked.exit_code == 0, (path.name, checked.output)
        assert checked.output.rstrip().endswith("replays")


def test_validate_disagrees_with_paper_trees_exactly_where_the_planner_does(run, answers, universal_derived_db, tmp_path):
    for answer in answers["paper-h1"][:10]:
        path = tmp_path / f"{answer.tree.goal.object_id}.json"
        path.write_text(answer.json_text())
        checked = run("validate", path, "--kitchen", FOON / "universal" / "kitchen.json")
        assert (checked.exit_code == 0) == (answer.status == VALID), checked.output


def test_one_goal_from_the_cli_as_json(run, universal_derived_db):
    probe = run("plan", "ice", "--db", universal_derived_db, "-f", "json")
    document = json.loads(probe.stdout)
    goal = json.dumps(document["goal"])
    result = run("plan", goal, "--db", universal_derived_db, "-s", "h1", "-f", "json")
    assert result.exit_code == 0
    assert json.loads(result.stdout)["status"] == VALID
    assert json.loads(result.stdout)["units"] == 1


def test_plan_needs_derive_first(run, universal_db, tmp_path):
    db = tmp_path / "underived.duckdb"
    shutil.copy(universal_db, db)
    result = run("plan", "ice", "--db", db)
    assert result.exit_code == 1
    assert "foonkb derive" in result.output


def test_paper_table_command_prints_tables_1_and_2(run, universal_derived_db):
    result = run("paper-table", "--db", universal_derived_db, "--goals", "5")
    assert result.exit_code == 0, result.output
    rows = {
        line.split("|")[1].strip(): [c.strip() for c in line.split("|")[2:-1]]
        for line in result.output.split("Greedy against optimal")[0].splitlines()
        if line.startswith("| ") and not line.startswith("| goal")
    }
    table1 = result.output.split("Table 2")[0]
    greek = next(line for line in table1.splitlines() if line.startswith("| greek salad"))
    assert [c.strip() for c in greek.split("|")[2:5]] == ["378", "490", "380"]
    assert rows["whipped cream"].count("cannot be made") == 3  # the third table: idfs, h1, h2
    assert "Paper-mode trees of these 5 goals that do not replay" in result.output
    # The last table: greedy against optimal (units, probability, inputs), every optimum proven.
    last = result.output.split("Greedy against optimal")[1]
    greek = next(line for line in last.splitlines() if line.startswith("| greek salad"))
    assert [c.strip() for c in greek.split("|")[2:-1]] == ["30", "25", "1.11e-12", "1.83e-10", "92", "76", "yes"]


def test_paper_table_as_csv_and_json_has_the_tables_figures(run, universal_derived_db):
    """paper-table -f csv|json: a row per goal and strategy with the figures Tables 1 and 2 print."""
    import csv
    import io

    rows = json.loads(run("paper-table", "--db", universal_derived_db, "--goals", "5", "-f", "json").stdout)
    assert len(rows) == 5 * 6  # the five goals under the paper's three searches and foonkb's three
    greek = {r["strategy"]: r for r in rows if r["goal"] == "greek salad"}
    assert [greek[s]["lines"] for s in ("paper-idfs", "paper-h1", "paper-h2")] == [378, 490, 380]
    assert greek["paper-idfs"]["replays"] == "no (wrong order)" and greek["idfs"]["units"] == 30
    whipped = [r for r in rows if r["goal"] == "whipped cream" and r["strategy"] in ("idfs", "h1", "h2")]
    assert [(r["units"], r["replays"]) for r in whipped] == [(None, "cannot be made")] * 3
    table = list(csv.DictReader(io.StringIO(run("paper-table", "--db", universal_derived_db, "--goals", "5", "-f", "csv").stdout)))
    assert [(r["goal"], r["strategy"], r["lines"]) for r in table] == [(r["goal"], r["strategy"], str(r["lines"] or "")) for r in rows]


def test_a_unit_that_lists_an_input_twice_is_written_as_the_paper_wrote_it(answers, con):
    """Identity keeps each input once; the FOON writer prints each unit as first written, repeats
    included, so the paper-mode file has the paper tool's 472 lines (470 with repeats dropped)."""
    tree = by_goal(answers, "paper-h1")["macaroni and cheese"].tree
    assert tree.lines == 472
    repeated = con.execute(
        "select count(*) from (select unit_id from unit_written where side = 'input' "
        "group by unit_id having count(*) > count(distinct object_id))"
    ).fetchall()[0][0]
    assert repeated > 0
    distinct = con.execute(
        "select count(*) from unit_written w where side = 'input' "
        "and not exists (select 1 from unit_inputs i where i.unit_id = w.unit_id and i.object_id = w.object_id)"
    ).fetchall()[0][0]
    assert distinct == 0  # the same objects as unit_inputs, only as written
