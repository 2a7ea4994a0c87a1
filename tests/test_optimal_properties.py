"""Property test: the optimal strategies against brute force on random small FOONs.

For each random FOON (cycles, shared sub-trees, alternative producers, a utensil standing in for
the ingredient inside it, bare tools, an unrated motion, rates whose products tie exactly), every
subset of its units is tried: the subsets that some order runs from the kitchen and that make the
goal are the valid trees, and each objective's best tree (with its tie-breaks) is computed here
directly, in exact fractions. The solver's answer must be that very set of units, proven optimal,
and replay under the independent validator.
"""

from __future__ import annotations

import json
from fractions import Fraction
from itertools import combinations
from pathlib import Path
from unittest import mock

import duckdb
import pytest
from foonkb.loader import load
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_plan_properties import distinct_units

from foonkb.derive.derive import derive
from foonkb.plan import exact
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.plan.strategies import OPTIMAL_STRATEGIES
from foonkb.render.answer import CANNOT_BE_MADE, VALID, answer_many

# (label, state, ingredients, container); "bowl" is a utensil, "knife" a bare tool. The base
# objects are always in the kitchen; units make intermediates from anything, so most goals have
# several trees, some of them through cycles.
BASE = [("knife", "", (), None), ("onion", "whole", (), None), ("egg", "raw", (), None)]
INTERMEDIATES = [
    ("onion", "chopped", (), None),
    ("onion", "chopped", (), "bowl"),
    ("bowl", "", ("onion",), None),
    ("egg", "beaten", (), None),
    ("batter", "mixed", (), None),
    ("cake", "baked", (), None),
]
POOL = BASE + INTERMEDIATES
UTENSILS = ["bowl"]
# Rates with exact ties between products (0.5 * 0.5 == 0.25 * 1.0); "stir" is unrated (probability 0).
RATES = {"mix": "0.5", "pour": "0.25", "bake": "1.0", "beat": "0.9", "chop": "0.5"}
MOTIONS = sorted(RATES) + ["stir"]

units = st.lists(
    st.tuples(
        st.lists(st.sampled_from(POOL), min_size=1, max_size=3, unique=True),
        st.sampled_from(MOTIONS),
        st.lists(st.sampled_from(INTERMEDIATES), min_size=1, max_size=2, unique=True),
    ),
    min_size=2,
    max_size=11,
)


def is_bare(obj) -> bool:
    return obj[1] == "" and not obj[2] and obj[3] is None


def as_json(obj) -> dict[str, object]:
    label, state, ingredients, container = obj
    return {"label": label, "states": [state] if state else [], "ingredients": list(ingredients), "container": container}


def object_lines(obj) -> list[str]:
    label, state, ingredients, container = obj
    lines = [f"O\t{label}"] + ([f"S\t{state}"] if state else [])
    if ingredients:
        lines.append("S\tcontains\t{" + ",".join(ingredients) + "}")
    if container is not None:
        lines.append(f"S\tin\t[{container}]")
    return lines


def foon_text(foon: list) -> str:
    lines = ["//"]
    for inputs, motion, outputs in foon:
        for obj in inputs:
            lines += object_lines(obj)
        lines.append(f"M\t{motion}")
        for obj in outputs:
            lines += object_lines(obj)
        lines.append("//")
    return "\n".join(lines) + "\n"


def required(inputs) -> set:
    """The reference semantics' utensil rule: a utensil holding one ingredient that another input
    holds inside that utensil is stood for by it."""
    return {
        obj
        for obj in inputs
        if not (
            obj[0] in UTENSILS
            and len(obj[2]) == 1
            and any(other[0] == obj[2][0] and other[3] == obj[0] for other in inputs)
        )
    }


def valid_tree(foon: list, chosen: tuple[int, ...], kitchen: set, goal) -> bool:
    """Some order of the chosen units runs them all from the kitchen, and the goal is then there."""
    have, waiting = set(kitchen), list(chosen)
    while waiting:
        ready = [u for u in waiting if required(foon[u][0]) <= have]
        if not ready:
            return False
        for u in ready:
            have |= {o for o in foon[u][2] if not is_bare(o)}
        waiting = [u for u in waiting if u not in ready]
    return goal in have


def probability(foon: list, chosen) -> Fraction:
    p = Fraction(1)
    for u in chosen:
        p *= Fraction(RATES.get(foon[u][1], "0"))
    return p


def best_tree(foon: list, trees: list[tuple[int, ...]], strategy: str) -> tuple[int, ...]:
    """The objective's optimum with its tie-breaks; "ids": the tree that uses the lowest unit id
    where two trees differ."""

    def ids(tree):
        return tuple(0 if u in tree else 1 for u in range(len(foon)))

    def key(tree):
        p, n, inputs = probability(foon, tree), len(tree), sum(len(foon[u][0]) for u in tree)
        if strategy == "fewest-units":
            return (n, -p, ids(tree))
        if strategy == "most-reliable":
            return (-p, n, ids(tree))
        return (inputs, -p, ids(tree))

    return min(trees, key=key)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(units, st.sets(st.sampled_from(INTERMEDIATES), max_size=2), st.sampled_from([exact.SCALE, 3]))
def test_optimal_strategies_match_brute_force(tmp_path_factory, foon, extra, scale):
    """``scale`` 3 rounds the log weights so coarsely (0.9 and 1.0 both weigh 0, 0.5 weighs 2 and
    0.25 weighs 4) that only the exact re-check of the probabilities can give the optimum."""
    with mock.patch.object(exact, "SCALE", scale):
        check_against_brute_force(tmp_path_factory, foon, set(BASE) | set(extra))


def derived_knowledge_base(folder: Path, foon: list, kitchen: set) -> tuple[Path, list]:
    """``foon`` with ``kitchen``, every object a goal, RATES and UTENSILS, loaded and derived in
    ``folder``: the database and every object of the FOON."""
    folder.mkdir(parents=True, exist_ok=True)
    every_object = sorted({o for inputs, _, outputs in foon for o in inputs + outputs}, key=repr)
    (folder / "FOON.txt").write_text(foon_text(foon))
    (folder / "kitchen.json").write_text(json.dumps([as_json(o) for o in sorted(kitchen, key=repr)]))
    (folder / "goal_nodes.json").write_text(json.dumps([as_json(o) for o in every_object]))
    (folder / "motion.txt").write_text("".join(f"{m}\t{r}\n" for m, r in RATES.items()))
    (folder / "utensils.txt").write_text("\n".join(UTENSILS) + "\n")
    db = folder / "random.duckdb"
    load([folder], db)
    derive(db, engine="duckdb")
    return db, every_object


def check_against_brute_force(tmp_path_factory, foon: list, kitchen: set) -> None:
    db, every_object = derived_knowledge_base(tmp_path_factory.mktemp("random-optimal"), foon, kitchen)

    distinct = distinct_units(foon)
    index = {(m, frozenset(i), frozenset(o)): n for n, (i, m, o) in enumerate(distinct)}
    con = duckdb.connect(str(db), read_only=True)
    planner = Planner(con)
    start = kitchen_from_database(con)
    goals = planner.goals()
    assert len(goals) == len(every_object)

    def as_tuple(o):
        return (o.label, o.states[0] if o.states else "", o.ingredients, o.container)

    trees_of = {}
    for goal in every_object:
        if goal in kitchen:
            continue
        trees_of[goal] = [
            chosen
            for size in range(1, len(distinct) + 1)
            for chosen in combinations(range(len(distinct)), size)
            if valid_tree(distinct, chosen, kitchen, goal)
        ]
    for strategy in OPTIMAL_STRATEGIES:
        for goal_node, answer in zip(goals, answer_many(planner, goals, strategy, start, explain=False)):
            goal = as_tuple(goal_node.obj)
            if goal in kitchen:
                assert not answer.tree.steps
                continue
            trees = trees_of[goal]
            if not trees:
                assert answer.status == CANNOT_BE_MADE, (strategy, goal, answer.summary())
                continue
            got = tuple(
                sorted(
                    index[(s.motion, frozenset(map(as_tuple, s.inputs)), frozenset(map(as_tuple, s.outputs)))]
                    for s in answer.tree.steps
                )
            )
            expected = best_tree(distinct, trees, strategy)
            assert got == expected, (strategy, goal, got, expected)
            assert answer.status == VALID, (strategy, goal, answer.summary())
            assert answer.tree.optimum is not None and answer.tree.optimum.proven
            assert answer.tree.success_probability == float(probability(distinct, got))
    con.close()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_rounding_cannot_change_the_reported_optimum(tmp_path):
    """One step at 0.5 against two at 0.70710679: the two succeed with 0.5000000126, exactly better,
    but their rounded weights (2 x 346574) exceed the one's (693147). Only the exact re-check gives
    the better tree; without it the solver's answer would be the single step."""
    egg, beaten, cake = ("egg", "raw", (), None), ("egg", "beaten", (), None), ("cake", "baked", (), None)
    foon = [([egg], "bake", [cake]), ([egg], "beat", [beaten]), ([beaten], "mix", [cake])]
    (tmp_path / "FOON.txt").write_text(foon_text(foon))
    (tmp_path / "kitchen.json").write_text(json.dumps([as_json(egg)]))
    (tmp_path / "goal_nodes.json").write_text(json.dumps([as_json(cake)]))
    (tmp_path / "motion.txt").write_text("bake\t0.5\nbeat\t0.70710679\nmix\t0.70710679\n")
    db = tmp_path / "rounding.duckdb"
    load([tmp_path], db)
    derive(db, engine="duckdb")
    assert 2 * exact.log_weight(Fraction("0.70710679")) > exact.log_weight(Fraction("0.5"))
    assert Fraction("0.70710679") ** 2 > Fraction("0.5")
    con = duckdb.connect(str(db), read_only=True)
    planner = Planner(con)
    (goal,) = planner.goals()
    reliable = planner.plan(goal, "most-reliable")
    assert [s.motion for s in reliable.steps] == ["beat", "mix"] and reliable.optimum.proven
    # Fewest units is one step, whatever the probabilities.
    assert [s.motion for s in planner.plan(goal, "fewest-units").steps] == ["bake"]
    con.close()
