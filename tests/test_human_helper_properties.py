"""Property test: plans with a human helper against brute force on random small FOONs.

For each random FOON (the generator of ``test_optimal_properties``: cycles, shared sub-trees, a
utensil standing in for its ingredient, an unrated motion, rates whose products tie exactly),
every valid tree and every allocation of its steps to the robot or the human is tried, in exact
fractions: the robot at motion.txt's rates (an unrated motion is never the robot's), the human at
rates that are sometimes below the robot's and sometimes 0 (that motion is never the human's).
Thresholds are drawn among the plans' own products, so a plan that succeeds with exactly P is
there to meet it. The solver's plan must be the brute force's: the same units, the same steps by
the human, proven, replaying.
"""

from __future__ import annotations

from fractions import Fraction
from itertools import combinations, product
from pathlib import Path

import duckdb
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_optimal_properties import (
    BASE,
    INTERMEDIATES,
    RATES,
    derived_knowledge_base,
    units,
    valid_tree,
)
from test_plan_properties import distinct_units

from foonkb.plan.optimal import HumanHelper
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.render.answer import (
    BELOW_THRESHOLD,
    CANNOT_BE_MADE,
    NO_PLAN,
    VALID,
    answer_many,
)

MOTIONS = sorted(RATES) + ["stir"]
# The human's rates: below the robot's for some motions, 0 (never the human's) for one, and a rate
# for "stir", which the robot has none for.
HUMAN_RATES = st.fixed_dictionaries(
    {m: st.sampled_from(["0", "0.25", "0.5", "0.8", "1"]) for m in MOTIONS}
)


def robot_rate(motion: str) -> Fraction | None:
    rate = Fraction(RATES[motion]) if motion in RATES else None
    return rate if rate else None


def plans(distinct: list, trees: list[tuple[int, ...]], human: dict[str, Fraction]):
    """Every (tree, steps by the human, exact probability) with each step by one who may do it."""
    for tree in trees:
        choices = []
        for u in tree:
            motion = distinct[u][1]
            who = [a for a, r in (("robot", robot_rate(motion)), ("human", human[motion] or None)) if r is not None]
            choices.append(who)
        for allocation in product(*choices):
            p = Fraction(1)
            for u, actor in zip(tree, allocation):
                p *= robot_rate(distinct[u][1]) if actor == "robot" else human[distinct[u][1]]
            yield tree, tuple(u for u, a in zip(tree, allocation) if a == "human"), p


def order_key(n_units: int, tree, humans, p, first: str):
    """The order of plans: with-human (first="humans"): fewest human steps, then highest
    probability; most-reliable: highest probability, fewer units, then fewer human steps; both
    then the tree using the lowest unit id where two differ, then the allocation in which the
    robot does the lowest unit id where two differ."""
    ids = tuple(0 if u in tree else 1 for u in range(n_units))
    allocation = tuple(1 if u in humans else 0 for u in range(n_units))
    if first == "humans":
        return (len(humans), -p, len(tree), ids, allocation)
    return (-p, len(tree), len(humans), ids, allocation)


def brute_force(distinct, trees, human, threshold=None, cap=None):
    """The best plan (tree, humans, p) and whether it meets the threshold."""
    every = list(plans(distinct, trees, human))
    n = len(distinct)
    if not every:  # every tree has a step nobody may do
        return None, False
    if threshold is not None:
        meeting = [plan for plan in every if plan[2] >= threshold]
        if meeting:
            return min(meeting, key=lambda plan: order_key(n, *plan, "humans")), True
        return min(every, key=lambda plan: order_key(n, *plan, "reliable")), False
    allowed = [plan for plan in every if cap is None or len(plan[1]) <= cap]
    return (min(allowed, key=lambda plan: order_key(n, *plan, "reliable")) if allowed else None), True


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(
    units,
    st.sets(st.sampled_from(INTERMEDIATES), max_size=2),
    HUMAN_RATES,
    st.sampled_from(["0.1", "0.25", "0.5", "0.9", "1"]),
    st.integers(0, 3),
    st.data(),
)
def test_with_human_and_a_cap_on_human_steps_match_brute_force(tmp_path_factory, foon, extra, human_text, default, cap, data):
    # Some motions get a rate of their own, the others the default rate.
    own = {m: Fraction(r) for m, r in human_text.items() if data.draw(st.booleans(), label=f"own rate for {m}")}

    def threshold(products: list[Fraction]) -> Fraction:
        return data.draw(st.sampled_from(products), label="threshold") if products else Fraction(1, 2)

    check_against_brute_force(tmp_path_factory.mktemp("random-helper"), foon, set(BASE) | set(extra), default, own, threshold, cap)


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_mutant_that_picks_the_tree_first_fails_the_brute_force_check(tmp_path, monkeypatch):
    """Tree first (the fewest units), then the fewest human steps for it: the lab's retrieval.
    One step at 0.25 makes the cake, or two at 0.9 (0.81): for P = 0.5 the single step needs the
    human, the two steps do not. The check above must catch this mutant, and pass the solver."""
    from foonkb.plan import optimal

    egg, beaten, cake = ("egg", "raw", (), None), ("egg", "beaten", (), None), ("cake", "baked", (), None)
    foon = [([egg], "pour", [cake]), ([egg], "beat", [beaten]), ([beaten], "beat", [cake])]

    def halves(products: list[Fraction]) -> Fraction:
        return Fraction(1, 2)

    check_against_brute_force(tmp_path / "solver", foon, {egg}, "1", {}, halves, 0)

    def tree_first(goal, steps, helper, time_limit):  # the mutant
        smallest = optimal._solve(goal, steps, "fewest-units", time_limit)
        by_id = {s.unit_id: s for s in steps}
        chosen = sorted(smallest.unit_ids, key=lambda u: (by_id[u].rate or 0, u))
        humans = ()
        while optimal._Plan(smallest.unit_ids, humans).probability(by_id) < helper.success and len(humans) < len(chosen):
            humans = tuple(chosen[: len(humans) + 1])
        return optimal.Optimum("with-human", smallest.unit_ids, True, None, len(steps), 0.0, humans, helper)

    monkeypatch.setattr(optimal, "_solve_with_human", tree_first)
    with pytest.raises(AssertionError):
        check_against_brute_force(tmp_path / "mutant", foon, {egg}, "1", {}, halves, 0)


def check_against_brute_force(folder: Path, foon, kitchen, default: str, own: dict, threshold_of, cap: int) -> None:
    """Load ``foon``, plan every goal under with-human (the threshold ``threshold_of`` picks among
    the plans' products) and most-reliable with at most ``cap`` human steps, and compare."""
    db, _ = derived_knowledge_base(folder, foon, kitchen)
    human = {m: own.get(m, Fraction(default)) for m in MOTIONS}
    distinct = distinct_units(foon)
    index = {(m, frozenset(i), frozenset(o)): n for n, (i, m, o) in enumerate(distinct)}
    con = duckdb.connect(str(db), read_only=True)
    planner = Planner(con)
    start = kitchen_from_database(con)
    goals = [g for g in planner.goals() if as_tuple(g.obj) not in kitchen]

    def trees_of(goal):
        return [
            chosen
            for size in range(1, len(distinct) + 1)
            for chosen in combinations(range(len(distinct)), size)
            if valid_tree(distinct, chosen, kitchen, goal)
        ]

    def got(answer):
        steps = answer.tree.steps
        key = [index[(s.motion, frozenset(map(as_tuple, s.inputs)), frozenset(map(as_tuple, s.outputs)))] for s in steps]
        return tuple(sorted(key)), tuple(sorted(k for k, s in zip(key, steps) if s.by == "human"))

    try:
        for goal_node in goals:
            goal = as_tuple(goal_node.obj)
            trees = trees_of(goal)
            # Thresholds among the plans' own products: a plan that succeeds with exactly P meets it.
            threshold = threshold_of(sorted({p for _, _, p in plans(distinct, trees, human) if p > 0}))
            with_human = HumanHelper(Fraction(default), own, threshold)
            capped = HumanHelper(Fraction(default), own, max_steps=cap)
            for strategy, helper in (("with-human", with_human), ("most-reliable", capped)):
                (answer,) = answer_many(planner, [goal_node], strategy, start, explain=False, helper=helper)
                if not trees:
                    assert answer.status == CANNOT_BE_MADE, (strategy, goal, answer.summary())
                    continue
                if strategy == "with-human":
                    expected, meets = brute_force(distinct, trees, human, threshold=threshold)
                else:
                    expected, meets = brute_force(distinct, trees, human, cap=cap)
                if expected is None:  # no plan (so few human steps, or someone for every step): proven
                    assert answer.status == NO_PLAN and not answer.tree.steps, answer.summary()
                    assert answer.tree.optimum is not None and answer.tree.optimum.proven
                    continue
                tree, humans, p = expected
                assert got(answer) == (tree, humans), (strategy, goal, threshold, got(answer), expected)
                assert answer.status == (VALID if meets else BELOW_THRESHOLD), answer.summary()
                assert answer.tree.optimum is not None and answer.tree.optimum.proven
                assert answer.tree.success_probability == float(p)
                if strategy == "with-human" and meets:
                    assert answer.tree.success_probability >= float(threshold)
    finally:
        con.close()


def as_tuple(o):
    return (o.label, o.states[0] if o.states else "", o.ingredients, o.container)
