"""Validate stage: replay a task tree from the kitchen, step by step — the independent check.

It shares nothing with the planner but the parsers (``foonkb.loader``): it reads the tree as a
FOON file, reads the kitchen itself, and applies the semantics of
``../shared/docs/reference-semantics.md`` on its own:

* an object is available when the kitchen has it (same label, states, ingredients and container)
  or an earlier step made it; a bare tool (no state, ingredient or container) is never made;
* a step can run when every input it requires is available, where a utensil holding exactly one
  ingredient is not required when another input is that ingredient inside that utensil (the
  ingredient stands for it).

The replay reports the first step that cannot run and what it lacks; whether some other order of
the same steps would replay (if none does, the steps feed each other in a cycle or need something
no step makes); and whether the goal, when given, is available at the end.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import duckdb

from foonkb.foon.model import FoonObject, ObjectKey, UnitOccurrence


class Kitchen:
    """What a replay starts from: the kitchen's objects and the utensil labels."""

    def __init__(self, objects: Iterable[FoonObject], utensils: Collection[str]) -> None:
        self.objects = tuple(objects)
        self.utensils = frozenset(utensils)
        self.keys = frozenset(obj.key for obj in self.objects)


@dataclass(frozen=True)
class StepFailure:
    """The first step that cannot run: its number (from 1), motion, where it was written, what it lacks."""

    step: int
    motion: str
    line: int
    lacking: tuple[FoonObject, ...]


@dataclass(frozen=True)
class Replay:
    """The outcome of replaying a tree."""

    steps: int
    failure: StepFailure | None  # None: every step ran in the order written
    any_order: bool  # some order of the same steps runs them all
    goal: FoonObject | None
    goal_reached: bool | None  # None when no goal was given

    @property
    def ok(self) -> bool:
        """Every step runs in the order written and the goal (if given) is available at the end."""
        return self.failure is None and self.goal_reached is not False


def required_inputs(inputs: Sequence[FoonObject], utensils: Collection[str]) -> list[FoonObject]:
    """The inputs a step needs: all of them but utensils stood for by the one ingredient inside."""
    needed = []
    for obj in inputs:
        stood_for = (
            obj.label in utensils
            and len(obj.ingredients) == 1
            and any(other.label == obj.ingredients[0] and other.container == obj.label for other in inputs)
        )
        if not stood_for:
            needed.append(obj)
    return needed


def replay(steps: Sequence[UnitOccurrence], kitchen: Kitchen, goal: FoonObject | None = None) -> Replay:
    """Run ``steps`` in order from ``kitchen``; see the module documentation for the semantics."""
    start = kitchen.keys
    needs = [required_inputs(step.inputs, kitchen.utensils) for step in steps]
    makes = [[obj.key for obj in step.outputs if not obj.is_bare_tool] for step in steps]

    available = set(start)
    failure = None
    for number, (step, need, made) in enumerate(zip(steps, needs, makes), start=1):
        lacking = tuple(dict.fromkeys(obj for obj in need if obj.key not in available))
        if lacking:
            failure = StepFailure(number, step.motion, step.line, lacking)
            break
        available.update(made)

    # What the steps make when they run, in the order written or, failing that, in any order.
    final = available if failure is None else _run_in_some_order(needs, makes, set(start))
    goal_reached = None if goal is None else final is not None and goal.key in final
    return Replay(len(steps), failure, final is not None, goal, goal_reached)


def _run_in_some_order(
    needs: list[list[FoonObject]], makes: list[list[ObjectKey]], available: set[ObjectKey]
) -> set[ObjectKey] | None:
    """Run whatever can run until every step has: what is then available, or None when some never can.

    Each step waits on the keys it lacks; a key made wakes the steps waiting on it, so the work is
    linear in the steps' inputs and outputs (the fixpoint is the same in whatever order they run)."""
    lacking: list[set[ObjectKey]] = []
    waiting_on: dict[ObjectKey, list[int]] = {}
    ready = []
    for i, need in enumerate(needs):
        missing = {obj.key for obj in need} - available
        lacking.append(missing)
        for key in missing:
            waiting_on.setdefault(key, []).append(i)
        if not missing:
            ready.append(i)
    ran = 0
    while ready:
        ran += 1
        for key in makes[ready.pop()]:
            if key not in available:
                available.add(key)
                for j in waiting_on.pop(key, ()):
                    lacking[j].discard(key)
                    if not lacking[j]:
                        ready.append(j)
    return available if ran == len(needs) else None


# ---- reading trees and kitchens ------------------------------------------------------------------


def read_tree(path: str | Path) -> tuple[list[UnitOccurrence], FoonObject | None]:
    """A task tree file: FOON text (the paper's output format) or JSON; the goal when the file names it."""
    from foonkb.foon.json_form import parse_task_tree_json
    from foonkb.foon.text_form import refuse_cr_only
    from foonkb.loader.read import read_foon_file
    from foonkb.runtime.textfile import read_text_file

    path = Path(path)
    if path.suffix.lower() == ".json":
        return parse_task_tree_json(path)
    text = read_text_file(path)
    refuse_cr_only(text, str(path))
    if not _NODE_LINE.search(text):  # only // (a goal in the kitchen), # and blank lines
        return [], None
    return list(read_foon_file(path).units), None


# A line of a FOON text that is neither a separator, a comment nor blank: the tree holds something.
_NODE_LINE = re.compile(r"^(?!//|#)[^\S\n]*\S", re.MULTILINE)


def check_replayable(steps: Sequence[UnitOccurrence], goal: FoonObject | None, kitchen: Kitchen, path: str | Path) -> None:
    """An empty tree replays only for a goal the kitchen has (what ``plan`` writes then: ``//``);
    otherwise it would "replay" trivially, so it is an error saying what it is."""
    from foonkb.runtime.errors import InputError

    if steps:
        return
    if goal is None:
        raise InputError(path, None, "holds no functional unit: there is nothing to replay (and no goal is given)")
    if goal.key not in kitchen.keys:
        raise InputError(path, None, f"holds no functional unit, and the kitchen has no {goal.describe()}: there is nothing to replay")


def kitchen_from_file(kitchen: str | Path, utensils: str | Path | None = None) -> Kitchen:
    """A kitchen file, and the utensils file given or lying beside it (``utensils.txt``)."""
    from foonkb.foon.json_form import read_object_list
    from foonkb.foon.sidecars import read_utensils

    kitchen = Path(kitchen)
    if utensils is None and (kitchen.parent / "utensils.txt").is_file():
        utensils = kitchen.parent / "utensils.txt"
    labels = set(read_utensils(Path(utensils))) if utensils is not None else set()
    return Kitchen((obj for obj, _ in read_object_list(kitchen, "kitchen")), labels)


def brought_objects(path: str | Path) -> list[FoonObject]:
    """What the cook brings (``validate --bring``): ``foonkb adapt -f json``'s output (its
    ``brought`` list) or a JSON list of objects; errors name the file and line."""
    from foonkb.foon.json_form import (
        ANSWER_IDS,
        json_kind,
        load_json,
        object_from_json,
    )
    from foonkb.runtime.errors import InputError

    path = Path(path)
    data = load_json(path)
    if isinstance(data, dict) and "brought" in data:
        data = data["brought"]
    if not isinstance(data, list):
        raise InputError(path, getattr(data, "line", 1), f"expected adapt's JSON or a list of objects, found {json_kind(data)}")
    return [object_from_json(item, path, getattr(data, "line", 1), ANSWER_IDS) for item in data]


def kitchen_from_database(con: duckdb.DuckDBPyConnection) -> Kitchen:
    """The kitchen and utensils a knowledge base was loaded with (its base tables only)."""
    from foonkb.runtime.resources import query_text

    kitchen = [
        FoonObject(label, tuple(states), tuple(ingredients), container)
        for label, states, ingredients, container in con.execute(query_text("validate/kitchen.sql")).fetchall()
    ]
    utensils = {label for (label,) in con.execute(query_text("validate/utensils.sql")).fetchall()}
    return Kitchen(kitchen, utensils)


def goal_from_text(text: str, con: duckdb.DuckDBPyConnection | None) -> FoonObject:
    """``--goal``: a JSON object, or a label of the knowledge base's goals file."""
    from foonkb.foon.json_form import parse_object_text
    from foonkb.runtime.errors import FoonkbError
    from foonkb.runtime.resources import query_text

    if text.lstrip().startswith("{"):
        return parse_object_text(text, "--goal")
    if con is None:
        raise FoonkbError("--goal: without --db, give the goal as a JSON object")
    label = text.strip().lower()
    rows = con.execute(query_text("validate/goal.sql"), {"label": label}).fetchall()
    if len(rows) != 1:
        found = "no goal" if not rows else f"{len(rows)} goals"
        raise FoonkbError(f"--goal: {found} labelled {label!r}; give the goal as a JSON object")
    label, states, ingredients, container = rows[0]
    return FoonObject(label, tuple(states), tuple(ingredients), container)


def report_json(result: Replay, tree: str) -> dict[str, object]:
    """What ``foonkb validate --format json`` prints for a replay."""
    from foonkb.foon.writers import object_json

    failure = result.failure
    return {
        "tree": tree,
        "steps": result.steps,
        "replays": result.ok,
        "failure": None
        if failure is None
        else {
            "step": failure.step,
            "motion": failure.motion,
            "line": failure.line,
            "lacking": [object_json(o) for o in failure.lacking],
        },
        "any_order": result.any_order,
        "goal": None if result.goal is None else object_json(result.goal),
        "goal_reached": result.goal_reached,
    }


def report(result: Replay, tree: str) -> list[str]:
    """What ``foonkb validate`` prints for a replay."""
    lines = []
    failure = result.failure
    if failure is None:
        lines.append(f"{tree}: all {result.steps} steps run in order from the kitchen")
    else:
        lines.append(
            f"{tree}:{failure.line}: step {failure.step} of {result.steps} ({failure.motion}) cannot run: "
            "it needs what neither the kitchen nor an earlier step provides:"
        )
        lines.extend(f"  {obj.describe()}" for obj in failure.lacking)
        lines.append(
            "  another order of the same steps would run them all"
            if result.any_order
            else "  no order of these steps runs them all (they feed each other in a cycle, or need what no step makes)"
        )
    if result.goal is None:
        lines.append("no goal given (use --goal, or a JSON tree that names one)")
    elif result.goal_reached and failure is not None:
        lines.append(f"goal reached only in another order: {result.goal.describe()}")
    elif result.goal_reached:
        lines.append(f"goal reached: {result.goal.describe()}")
    else:
        lines.append(f"goal NOT reached: {result.goal.describe()}")
    lines.append("replays" if result.ok else "does not replay")
    return lines
