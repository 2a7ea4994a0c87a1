"""Optimal task trees on the universal FOON: proven, replaying, and never worse than a greedy tree."""

from __future__ import annotations

import json
from unittest import mock

import pytest

from foonkb.plan import optimal
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.plan.strategies import (
    DEFAULT_STRATEGIES,
    OPTIMAL_STRATEGIES,
    PAPER_STRATEGIES,
)
from foonkb.render.answer import CANNOT_BE_MADE, VALID, answer_many

pytestmark = pytest.mark.slow

UNREACHABLE = {"whipped cream", "fried rice"}


@pytest.fixture(scope="module")
def con(universal_con):
    return universal_con


@pytest.fixture(scope="module")
def answers(con):
    planner = Planner(con)
    kitchen = kitchen_from_database(con)
    goals = planner.goals()
    return {
        strategy: {a.tree.goal.label: a for a in answer_many(planner, goals, strategy, kitchen, explain=False)}
        for strategy in DEFAULT_STRATEGIES + OPTIMAL_STRATEGIES + PAPER_STRATEGIES
    }


def test_every_optimal_tree_is_proven_and_replays(answers):
    for strategy in OPTIMAL_STRATEGIES:
        reachable = {g: a for g, a in answers[strategy].items() if g not in UNREACHABLE}
        assert len(reachable) == 23
        for goal, answer in reachable.items():
            assert answer.status == VALID, (strategy, goal, answer.summary())
            assert answer.tree.optimum is not None and answer.tree.optimum.proven, (strategy, goal)


def test_unreachable_goals_are_answered_as_before(answers):
    for strategy in OPTIMAL_STRATEGIES:
        for goal in UNREACHABLE:
            answer = answers[strategy][goal]
            assert answer.status == CANNOT_BE_MADE
            assert len(answer.tree.blocked) == len(answers["idfs"][goal].tree.blocked) == {"whipped cream": 10, "fried rice": 25}[goal]


def greedy_trees(answers, goal):
    """The greedy trees of a goal that replay: the default family always, paper ones when they do."""
    return [
        answers[s][goal].tree
        for s in DEFAULT_STRATEGIES + PAPER_STRATEGIES
        if answers[s][goal].status == VALID
    ]


def test_no_greedy_tree_is_smaller_more_reliable_or_leaner(answers):
    for goal in answers["idfs"]:
        if goal in UNREACHABLE:
            continue
        trees = greedy_trees(answers, goal)
        assert len(trees) >= 3
        assert all(len(answers["fewest-units"][goal].tree.steps) <= len(t.steps) for t in trees), goal
        assert all(answers["most-reliable"][goal].tree.success_probability >= t.success_probability for t in trees), goal
        assert all(answers["fewest-inputs"][goal].tree.total_inputs <= t.total_inputs for t in trees), goal


def test_the_figures_docs_planning_states(answers):
    def units(strategy, goal):
        return len(answers[strategy][goal].tree.steps)

    assert (units("idfs", "greek salad"), units("fewest-units", "greek salad")) == (30, 25)
    assert (units("idfs", "raman"), units("fewest-units", "raman")) == (37, 25)
    h1 = answers["h1"]["greek salad"].tree.success_probability
    best = answers["most-reliable"]["greek salad"].tree.success_probability
    assert (f"{h1:.3g}", f"{best:.3g}") == ("1.11e-12", "1.83e-10")
    reachable = [g for g in answers["idfs"] if g not in UNREACHABLE]
    smaller = sum(
        units("fewest-units", g) < min(len(answers[s][g].tree.steps) for s in DEFAULT_STRATEGIES) for g in reachable
    )
    likelier = sum(
        answers["most-reliable"][g].tree.success_probability
        > max(answers[s][g].tree.success_probability for s in DEFAULT_STRATEGIES)
        for g in reachable
    )
    assert (smaller, likelier) == (9, 11)
    assert sum(units("idfs", g) for g in reachable) == 464
    assert sum(units("fewest-units", g) for g in reachable) == 433
    # "at most 229 units": the largest backward closure the solver gets (beef stroganoff).
    assert max(answers["fewest-units"][g].tree.optimum.candidates for g in reachable) == 229


def test_plan_json_reports_objective_optimality_probability_and_inputs(run, universal_derived_db):
    result = run("plan", "greek salad", "--db", universal_derived_db, "-s", "most-reliable", "-f", "json")
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    assert (document["objective"], document["optimal"], document["units"]) == ("most-reliable", True, 25)
    assert f"{document['success_probability']:.3g}" == "1.83e-10"
    assert document["total_inputs"] == sum(len(step["input_nodes"]) for step in document["steps"])
    greedy = json.loads(run("plan", "greek salad", "--db", universal_derived_db, "-s", "h1", "-f", "json").stdout)
    assert (greedy["objective"], greedy["optimal"]) == (None, False)
    assert f"{greedy['success_probability']:.3g}" == "1.11e-12"
    assert greedy["total_inputs"] == sum(len(step["input_nodes"]) for step in greedy["steps"])
    assert "optimal (proven)" in result.stderr


def test_plan_all_optimal_files_replay_under_validate(run, universal_derived_db, tmp_path):
    plans = tmp_path / "plans"
    result = run("plan", "--all", "--db", universal_derived_db, "-s", "fewest-units", "-s", "most-reliable",
                 "-s", "fewest-inputs", "-o", plans)
    assert result.exit_code == 0, result.output
    files = sorted(plans.iterdir())
    assert len(files) == 3 * 23
    for path in files:
        goal = path.name.split(".")[0].replace("_", " ")
        checked = run("validate", path, "--db", universal_derived_db, "--goal", goal)
        assert checked.exit_code == 0 and checked.output.endswith("replays\n"), (path.name, checked.output)


def test_a_search_stopped_early_says_it_is_not_proven(run, universal_derived_db):
    # Stop at the first tree found: the answer is that tree, labelled as not proven.
    with mock.patch.object(optimal._Solver, "out_of_time", lambda self: True):
        result = run("plan", "beef stroganoff", "--db", universal_derived_db, "-s", "fewest-units", "-f", "json")
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    assert document["optimal"] is False and document["status"] == "valid"
    assert "best found, not proven optimal" in result.stderr
    assert "bound" in document


def test_no_tree_found_in_time_is_one_line_and_exit_1(run, universal_derived_db):
    result = run("plan", "raman", "--db", universal_derived_db, "-s", "fewest-units", "--time-limit", "1e-9")
    assert result.exit_code == 1
    assert result.output == "raman [fewest-units]: no tree found within the time limit (the solver gave no bound); raise --time-limit\n"


@pytest.mark.parametrize("value", ["0", "-1", "abc", "nan", "inf"])
def test_a_bad_time_limit_is_one_line(run, universal_derived_db, value):
    result = run("plan", "raman", "--db", universal_derived_db, "-s", "fewest-units", "--time-limit", value)
    assert result.exit_code == 1
    assert result.output.count("\n") == 1 and result.output.startswith("foonkb: --time-limit: ")


def test_an_unknown_strategy_lists_the_valid_ones(run, universal_derived_db):
    result = run("plan", "raman", "--db", universal_derived_db, "-s", "fastest")
    assert result.exit_code == 2
    assert all(s in result.output for s in DEFAULT_STRATEGIES + OPTIMAL_STRATEGIES + PAPER_STRATEGIES)


def test_clingo_missing_is_one_line(run, universal_derived_db):
    with mock.patch.dict("sys.modules", {"clingo": None}):
        result = run("plan", "raman", "--db", universal_derived_db, "-s", "fewest-units")
    assert result.exit_code == 1
    assert result.output.startswith("foonkb: the optimal strategies need the clingo solver")
    assert result.output.count("\n") == 1


def test_clingo_failing_is_one_line_naming_it(run, sample_derived_db):
    with mock.patch.object(optimal, "_program_text", lambda: "use(U) :- .\n"):
        result = run("plan", "tea", "--db", sample_derived_db, "-s", "fewest-units")
    assert result.exit_code == 1
    assert result.output.startswith("foonkb: clingo failed on rules/optimal_tree.lp: <block>:1:1-12: error: unsafe variables")
    assert result.output.count("\n") == 1
