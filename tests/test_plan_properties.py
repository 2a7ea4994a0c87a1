"""Property tests: the SQL planner against a plain-Python reading of the reference semantics.

On random small FOONs, every paper strategy must choose the same units in the same order as the
queue search of ../shared/docs/reference-semantics.md written out directly below, and every
default-family tree must exist exactly for the goals a Python fixpoint says are reachable, and
replay.
"""

from __future__ import annotations

import json
from itertools import combinations
from pathlib import Path

import duckdb
from foonkb.loader import load
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from foonkb.derive.derive import derive
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.plan.strategies import DEFAULT_STRATEGIES, PAPER_STRATEGIES
from foonkb.render.answer import VALID, answer_many

LABELS = ["dough", "egg", "flour", "milk", "batter", "pan", "cake"]
MOTIONS = {"mix": 0.9, "pour": 0.5, "bake": 0.7, "beat": 0.5}

objects = st.tuples(st.sampled_from(LABELS), st.sampled_from(["", "raw", "mixed"]))
units = st.lists(
    st.tuples(
        st.lists(objects, min_size=1, max_size=3, unique=True),
        st.sampled_from(sorted(MOTIONS)),
        st.lists(objects, min_size=1, max_size=2, unique=True),
    ),
    min_size=1,
    max_size=9,
)


def as_json(obj: tuple[str, str]) -> dict[str, object]:
    label, state = obj
    return {"label": label, "states": [state] if state else [], "ingredients": [], "container": None}


def foon_text(foon: list) -> str:
    lines = ["//"]
    for inputs, motion, outputs in foon:
        for label, state in inputs:
            lines += [f"O\t{label}"] + ([f"S\t{state}"] if state else [])
        lines.append(f"M\t{motion}")
        for label, state in outputs:
            lines += [f"O\t{label}"] + ([f"S\t{state}"] if state else [])
        lines.append("//")
    return "\n".join(lines) + "\n"


def distinct_units(foon: list) -> list:
    """Units in file order, duplicates (same motion, same input and output sets) dropped."""
    seen, kept = set(), []
    for inputs, motion, outputs in foon:
        key = (motion, frozenset(inputs), frozenset(outputs))
        if key not in seen:
            seen.add(key)
            kept.append((inputs, motion, outputs))
    return kept


def reference_search(foon: list, kitchen: set, goal, strategy: str) -> list[int]:
    """The paper's queue search, as reference-semantics.md states it; unit indexes in printed order."""
    bare = lambda o: o[1] == ""
    candidates: dict = {}
    for index, (_, _, outputs) in enumerate(foon):
        for out in outputs:
            if not bare(out):
                candidates.setdefault(out, []).append(index)
    queue, searched, chosen = [goal], set(), []
    while queue:
        obj = queue.pop(0)
        if obj in searched:
            continue
        searched.add(obj)
        if obj in kitchen or obj not in candidates:
            continue
        options = candidates[obj]
        if strategy == "paper-h1":
            unit = max(options, key=lambda u: (MOTIONS[foon[u][1]], -u))
        elif strategy == "paper-h2":
            unit = min(options, key=lambda u: (len(foon[u][0]), u))
        else:
            unit = options[0]
        if unit in chosen:
            continue
        chosen.append(unit)
        for item in foon[unit][0]:
            if item not in queue:
                queue.append(item)
    return chosen[::-1]


def reachable_objects(foon: list, kitchen: set) -> set:
    have = set(kitchen)
    changed = True
    while changed:
        changed = False
        for inputs, _, outputs in foon:
            if set(inputs) <= have:
                new = {o for o in outputs if o[1] != ""} - have
                if new:
                    have |= new
                    changed = True
    return have


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(units, st.sets(objects, max_size=5))
# Found by hypothesis: a cycle (the last unit makes 'dough raw', which leads back to it) reaches
# 'flour raw' again by the path [0, 0, 0, 1], lexicographically before its first path [1]; the
# search pops it first by [1], so the unit making it is chosen third, not fourth.
@example(
    foon=[
        ([("dough", "")], "bake", [("flour", "raw")]),
        ([("dough", "raw")], "bake", [("dough", "mixed")]),
        ([("dough", "mixed")], "bake", [("egg", "raw")]),
        ([("egg", "raw"), ("flour", "raw")], "bake", [("dough", "raw"), ("egg", "mixed")]),
    ],
    kitchen=set(),
)
def test_planner_matches_the_reference_search(tmp_path_factory, foon, kitchen):
    folder: Path = tmp_path_factory.mktemp("random")
    every_object = sorted({o for inputs, _, outputs in foon for o in inputs + outputs})
    (folder / "FOON.txt").write_text(foon_text(foon))
    (folder / "kitchen.json").write_text(json.dumps([as_json(o) for o in sorted(kitchen)]))
    (folder / "goal_nodes.json").write_text(json.dumps([as_json(o) for o in every_object]))
    (folder / "motion.txt").write_text("".join(f"{m}\t{r}\n" for m, r in MOTIONS.items()))
    db = folder / "random.duckdb"
    load([folder], db)
    derive(db, engine="duckdb")

    units_in_order = distinct_units(foon)
    reachable = reachable_objects(units_in_order, kitchen)
    con = duckdb.connect(str(db), read_only=True)
    planner = Planner(con)
    start = kitchen_from_database(con)
    goals = planner.goals()
    assert [(g.label, g.obj.states[0] if g.obj.states else "") for g in goals] == every_object
    for strategy in PAPER_STRATEGIES:
        for goal, answer in zip(every_object, answer_many(planner, goals, strategy, start, explain=False)):
            expected = [units_in_order[i] for i in reference_search(units_in_order, kitchen, goal, strategy)]
            got = [
                (
                    [(o.label, o.states[0] if o.states else "") for o in s.inputs],
                    s.motion,
                    [(o.label, o.states[0] if o.states else "") for o in s.outputs],
                )
                for s in answer.tree.steps
            ]
            assert got == [(list(i), m, list(o)) for i, m, o in expected], (strategy, goal)
    for strategy in DEFAULT_STRATEGIES:
        for goal, answer in zip(every_object, answer_many(planner, goals, strategy, start, explain=False)):
            assert answer.tree.reachable == (goal in reachable), (strategy, goal)
            if goal in reachable and goal not in kitchen:
                assert answer.status == VALID, (strategy, goal, answer.summary())
    # The fewest kitchen additions, checked by brute force over every unreachable object.
    for goal, answer in zip(every_object, answer_many(planner, goals, "idfs", start)):
        if goal in reachable:
            continue
        unreachable = [o for o in every_object if o not in reachable and o != goal]
        found = [frozenset((o.label, o.states[0] if o.states else "") for o in group) for group in answer.additions]

        def makes_goal(added: set, goal=goal) -> bool:
            return goal in reachable_objects(units_in_order, kitchen | added)

        assert all(makes_goal(group) for group in found), goal
        smallest = next(
            (n for n in range(len(unreachable) + 1) if any(makes_goal(set(c)) for c in combinations(unreachable, n))),
            None,
        )
        if smallest is None:
            assert not found
        else:
            assert {len(group) for group in found} == {smallest}, goal
            assert set(found) == {frozenset(c) for c in combinations(unreachable, smallest) if makes_goal(set(c))}
    con.close()
