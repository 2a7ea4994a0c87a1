"""Plans with a human helper on the universal FOON: proven, replaying, meeting P exactly, never
worse than the lab's tree-first baseline; and how they are written (FOON text, JSON, DOT, API).

The products are recomputed here from motion.txt's own text, in exact fractions, and the greedy
baseline (the most reliable tree, then its least reliable steps to the human until P is met) is
computed here too, independently of foonkb.report.paper_table's.
"""

from __future__ import annotations

import json
import re
from fractions import Fraction

import pytest
from conftest import FOON

import foonkb
from foonkb.plan.optimal import HumanHelper
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.render.answer import BELOW_THRESHOLD, CANNOT_BE_MADE, VALID, answer_many

pytestmark = pytest.mark.slow

UNREACHABLE = {"whipped cream", "fried rice"}
THRESHOLDS = (Fraction(1, 2), Fraction(9, 10))


def motion_rates() -> dict[str, Fraction]:
    rates = {}
    for line in (FOON / "universal" / "motion.txt").read_text().splitlines():
        if line.strip():
            motion, rate = line.split("\t")[:2]
            rates.setdefault(motion.strip().lower(), Fraction(rate.strip()))
    return rates


@pytest.fixture(scope="module")
def planned(universal_con):
    planner = Planner(universal_con)
    kitchen = kitchen_from_database(universal_con)
    goals = planner.goals()
    helped = {
        p: {a.tree.goal.label: a for a in answer_many(planner, goals, "with-human", kitchen, explain=False, helper=HumanHelper(success=p))}
        for p in THRESHOLDS
    }
    reliable = {a.tree.goal.label: a for a in answer_many(planner, goals, "most-reliable", kitchen, explain=False)}
    return helped, reliable


def exact(steps, rates) -> Fraction:
    product = Fraction(1)
    for step in steps:
        product *= Fraction(1) if step.by == "human" else rates.get(step.motion, Fraction(0))
    return product


def greedy(tree, threshold, rates) -> int | None:
    order = sorted(tree.steps, key=lambda s: (rates.get(s.motion, Fraction(0)), s.unit_id))
    for handed in range(len(order) + 1):
        product = Fraction(1)
        for step in order[handed:]:
            product *= rates.get(step.motion, Fraction(0))
        if product >= threshold:
            return handed
    return None


def test_every_reachable_goal_meets_each_threshold_exactly_with_no_more_human_steps_than_greedy(planned):
    helped, reliable = planned
    rates = motion_rates()
    fewer = {}
    for threshold in THRESHOLDS:
        reachable = {g: a for g, a in helped[threshold].items() if g not in UNREACHABLE}
        assert len(reachable) == 23
        for goal, answer in reachable.items():
            assert answer.status == VALID, (threshold, goal, answer.summary())
            assert answer.tree.optimum is not None and answer.tree.optimum.proven, (threshold, goal)
            product = exact(answer.tree.steps, rates)
            assert product >= threshold, (threshold, goal, product)
            assert answer.tree.success_probability == float(product)
            baseline = greedy(reliable[goal].tree, threshold, rates)
            assert baseline is not None and answer.tree.human_steps <= baseline, (threshold, goal, baseline)
            if answer.tree.human_steps < baseline:
                fewer[(threshold, goal)] = (answer.tree.human_steps, baseline)
    # Choosing the tree with the allocation beats handing over steps of the most reliable tree:
    # macaroni and cheese at both thresholds, macaroni at 0.9 (docs/planning.md's figures).
    assert fewer == {
        (Fraction(1, 2), "macaroni and cheese"): (13, 14),
        (Fraction(9, 10), "macaroni and cheese"): (18, 19),
        (Fraction(9, 10), "macaroni"): (4, 5),
    }
    for goal in UNREACHABLE:
        assert all(helped[p][goal].status == CANNOT_BE_MADE for p in THRESHOLDS)


def test_macaroni_needs_a_larger_tree_than_the_smallest_for_the_fewest_human_steps(planned, universal_con):
    """The issue's example: at P = 0.5 the best plan is a 6-unit tree with 3 human steps; planning
    the 5-unit tree first (the fewest units) needs 4."""
    helped, _ = planned
    answer = helped[Fraction(1, 2)]["macaroni"]
    assert (len(answer.tree.steps), answer.tree.human_steps) == (6, 3)
    smallest = Planner(universal_con).plan(Planner(universal_con).find_goal("macaroni"), "fewest-units")
    assert len(smallest.steps) == 5 and greedy(smallest, Fraction(1, 2), motion_rates()) == 4


def test_a_product_equal_to_the_threshold_meets_it(planned):
    """With motion.txt's rates, P = 0.9 is met exactly by one step at 0.90 and the rest by the human."""
    helped, _ = planned
    answer = helped[Fraction(9, 10)]["greek salad"]
    assert exact(answer.tree.steps, motion_rates()) == Fraction(9, 10)
    assert (answer.tree.human_steps, len(answer.tree.steps)) == (24, 25)


def test_the_plan_as_text_json_and_drawing(run, universal_derived_db, tmp_path):
    db = universal_derived_db
    result = run("plan", "greek salad", "--db", db, "-s", "with-human", "-o", tmp_path / "tree.txt")
    assert result.exit_code == 0, result.output
    summary = result.output.splitlines()[0]
    assert summary == (
        "greek salad [with-human]: 25 units, 19 of 25 steps by the human; success 0.531 "
        "(robot alone: at best 1.83e-10); optimal (proven); replays from the kitchen (checked)"
    )
    text = (tmp_path / "tree.txt").read_text()
    marks = [line for line in text.splitlines() if line.startswith("#")]
    assert len(marks) == 25 and sum("by the human" in m for m in marks) == 19
    assert marks[0].startswith("# step 1: by the ")
    # The FOON text, comments and all, is a tree validate replays.
    assert run("validate", tmp_path / "tree.txt", "--db", db, "--goal", "greek salad").exit_code == 0

    document = json.loads(run("plan", "greek salad", "--db", db, "-s", "with-human", "-f", "json").stdout)
    assert (document["human_steps"], document["success_threshold"], document["meets_threshold"]) == (19, 0.5, True)
    assert [s["by"] for s in document["steps"]].count("human") == 19
    assert all(s["success_rate"] == 1.0 for s in document["steps"] if s["by"] == "human")
    assert f"{document['success_probability']:.6f}" == "0.531441"
    assert f"{document['robot_alone_success_probability']:.3g}" == "1.83e-10"

    dot = run("plan", "greek salad", "--db", db, "-s", "with-human", "-f", "dot").stdout
    steps = [line for line in dot.splitlines() if re.match(r"    s\d+ \[", line)]
    assert len(steps) == 25
    helped = [line for line in steps if 'fillcolor="#9ecae1"' in line]  # the human's steps in blue
    assert len(helped) == 19 and all("\\n1.00 human" in line for line in helped)


def test_a_threshold_no_plan_meets_is_the_best_achievable_and_exit_1(run, universal_derived_db, tmp_path):
    """A human who succeeds half the time: macaroni cannot reach 0.9 whoever does each step."""
    result = run("plan", "macaroni", "--db", universal_derived_db, "-s", "with-human", "--human-rate", "0.5", "--success", "0.9")
    assert result.exit_code == 1
    assert result.stderr.startswith(
        "macaroni [with-human]: no plan succeeds with probability 0.9 or more, whoever does each step; the most reliable: "
    )
    assert "success 0.0911" in result.stderr


def test_human_rates_per_motion_and_the_most_reliable_plan_with_at_most_n_human_steps(run, universal_derived_db, tmp_path):
    # The human cannot cook: the macaroni must then be cooked by the robot (0.10).
    rates = tmp_path / "human.txt"
    rates.write_text("cook\t0\n")
    document = json.loads(
        run("plan", "macaroni", "--db", universal_derived_db, "-s", "with-human", "--human-motions", rates, "--success", "0.05", "-f", "json").stdout
    )
    assert all(s["by"] == "robot" for s in document["steps"] if s["motion_node"] == "cook")
    assert document["human_motion_rates"] == {"cook": 0.0}
    # The dual: more human steps allowed never lower the success; with none, the robot alone.
    previous = 0.0
    for n in range(4):
        capped = json.loads(
            run("plan", "macaroni", "--db", universal_derived_db, "-s", "most-reliable", "--human-steps", str(n), "-f", "json").stdout
        )
        assert capped["human_steps"] <= n and capped["max_human_steps"] == n
        assert capped["success_probability"] >= previous
        previous = capped["success_probability"]
    alone = json.loads(run("plan", "macaroni", "--db", universal_derived_db, "-s", "most-reliable", "-f", "json").stdout)
    none = json.loads(
        run("plan", "macaroni", "--db", universal_derived_db, "-s", "most-reliable", "--human-steps", "0", "-f", "json").stdout
    )
    assert none["success_probability"] == alone["success_probability"]
    assert [s["unit_id"] for s in none["steps"]] == [s["unit_id"] for s in alone["steps"]]


def test_options_that_no_strategy_uses_are_refused(run, universal_derived_db):
    for args, words in (
        (["-s", "idfs", "--success", "0.5"], "--success is for -s with-human"),
        (["-s", "with-human", "--human-steps", "2"], "--human-steps is for -s most-reliable"),
        (["-s", "fewest-units", "--human-rate", "0.5"], "--human-rate and --human-motions are for"),
        (["-s", "with-human", "--success", "0"], "give a probability above 0 and at most 1, not 0"),
        (["-s", "with-human", "--human-rate", "x"], "'x' is not a number"),
    ):
        result = run("plan", "macaroni", "--db", universal_derived_db, *args)
        assert result.exit_code in (1, 2) and words in result.output, (args, result.output)


def test_the_api_plans_with_a_helper(universal_derived_db):
    with foonkb.connect(str(universal_derived_db), read_only=True) as kb:
        answer = kb.plan("macaroni", strategy="with-human", success=0.9)
        assert [s.by for s in answer.steps].count("human") == answer.tree.human_steps == 4
        assert answer.tree.success_probability >= 0.9
        assert answer.to_arrow().column("by").to_pylist().count("human") == 4
        capped = kb.plan("macaroni", strategy="most-reliable", human_steps=1)
        assert capped.tree.human_steps <= 1
        with pytest.raises(foonkb.FoonkbError, match="a threshold is for the with-human strategy"):
            kb.plan("macaroni", strategy="h1", success=0.5)
        short = kb.plan("macaroni", strategy="with-human", success="0.9", human_rate=0.5)
        assert short.status == BELOW_THRESHOLD


def test_plan_all_with_a_helper_writes_a_file_per_goal(run, universal_derived_db, tmp_path):
    result = run("plan", "--all", "--db", universal_derived_db, "-s", "with-human", "--success", "0.9", "-o", tmp_path / "plans")
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in (tmp_path / "plans").iterdir())
    assert len(files) == 23 and all(f.endswith(".with-human.txt") for f in files)
    assert result.output.rstrip().endswith(f"wrote 23 file(s) to {tmp_path / 'plans'}/")


def test_a_search_stopped_early_says_it_is_not_proven(run, universal_derived_db):
    from unittest import mock

    from foonkb.plan import optimal

    # Stop at the first plan found: it is written, labelled as not proven.
    with mock.patch.object(optimal._Solver, "out_of_time", lambda self: True):
        result = run("plan", "beef stroganoff", "--db", universal_derived_db, "-s", "with-human", "-f", "json")
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    assert document["optimal"] is False and document["status"] == "valid" and "bound" in document
    assert "best found, not proven optimal" in result.stderr


def test_no_plan_found_in_time_is_one_line_and_exit_1(run, universal_derived_db):
    result = run("plan", "raman", "--db", universal_derived_db, "-s", "with-human", "--time-limit", "1e-9")
    assert result.exit_code == 1
    assert result.output == "raman [with-human]: no tree found within the time limit (the solver gave no bound); raise --time-limit\n"
