"""Check stage: every defect of a task tree someone else wrote, against a knowledge base (issue 43).

``foonkb check TREE [--recipe RECIPE] --db KB`` and ``kb.check(...)``. Where ``validate`` replays
a tree and stops at the first step that cannot run, ``check`` reports every defect, one line each
with the step, the object and the rule broken. The tree is read as ``validate`` reads it
(:func:`foonkb.plan.replay.read_tree`: FOON JSON or FOON text), loaded as facts with provenance
(which tree, which step, which line) into temporary tables on the knowledge base's connection
(``queries/check/tables.sql``), and the checks are Datalog rules (``rules/check.dl``) evaluated by
the embedded engine there, as ``kb.datalog`` evaluates a user's program:

1. ``used-unmade``: a step uses an object that no earlier step made, that the kitchen does not
   hold (the same object, as ``validate`` decides it) and that the cook does not bring (a single
   food the recipe lists, in whatever state and container the tree first takes it);
2. ``not-brought``: an output holds an ingredient that no input of its step brought;
3. ``unseen-state-change``: a step turns a food from one state into another that no unit of the
   knowledge base does to a food of that label (the transition model, ``rules/transitions.dl``,
   evaluated on the knowledge base's units and on the tree's steps alike);
4. ``unknown-motion``: a motion no unit of the knowledge base does and its motions file does not rate;
5. ``never-reaches``: a listed ingredient that is neither the dish (what the last step makes) nor in
   it, however deep in its mixtures;
6. ``from-nothing``: a step outputs a single food that no input of the step carries (by its label,
   its ingredients, or what it held earlier) nor anything a unit of the knowledge base turns into it
   (``rules/transitions.dl``'s ``label_becomes``: egg into egg white);
7. ``unknown-state``: a step takes in an object no earlier step made and the kitchen does not hold,
   in a state that no object of the knowledge base's units or kitchen is in and the recipe does not
   list for its food (``smallpieces``); such an object is not one the cook brings.

The tree is reported as written: labels are not normalised (``cherrytomatoes`` is not ``cherry
tomato``; that is ``consolidate``'s work), but a defect whose label is spelled like a known one but
for spaces or a plural says "did you mean" (``queries/check/did_you_mean.sql``).
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import duckdb

from foonkb.foon.model import FoonObject, ObjectKey, UnitOccurrence
from foonkb.loader.recipes import Recipe, read_recipe
from foonkb.query import transpose, unnest_select
from foonkb.runtime import comments
from foonkb.runtime.errors import InputError
from foonkb.runtime.resources import query_text, rules_dir

if TYPE_CHECKING:
    from foonkb.plan.replay import Kitchen

RULES = ("used-unmade", "not-brought", "unseen-state-change", "unknown-motion", "never-reaches", "from-nothing", "unknown-state")
OUTPUTS = ("used_unmade", "not_brought", "unseen_change", "unknown_motion", "never_reaches", "from_nothing", "unknown_state")


@dataclass(frozen=True)
class Candidate:
    """A tree to check: where it was read from, its steps, and the recipe it was written for."""

    path: str
    steps: tuple[UnitOccurrence, ...]
    recipe: Recipe | None = None


@dataclass(frozen=True)
class Defect:
    """One rule a tree breaks: at a step (None: the dish), about an object (None: none)."""

    tree: str
    step: int | None
    line: int | None
    motion: str | None
    rule: str
    object: FoonObject | None
    detail: str | None  # the ingredient (not-brought, never-reaches), the motion, or the state change
    hint: str | None = None  # a name spelled alike, when the defect's label is likely misspelt
    recipe: bool = True  # a recipe came with the tree (what the cook brings)

    def text(self) -> str:
        """The defect as ``foonkb check`` prints it."""
        if self.step is None:
            head, body = f"{self.tree}: the dish", f"{self.detail}: listed in the recipe, never reaches the dish"
        else:
            head = f"{self.tree}:{self.line}: step {self.step} ({self.motion})"
            body = _body(self)
        hint = f"; did you mean {self.hint}?" if self.hint else ""
        return f"{head}: {body}{hint} [{self.rule}]"


def _body(defect: Defect) -> str:
    shown = defect.object.describe() if defect.object is not None else ""
    if defect.rule == "used-unmade":
        if not defect.recipe:
            return f"{shown}: used, but no earlier step makes it and the kitchen does not hold it (no recipe given)"
        if defect.detail == "listed":
            return (f"{shown}: used, but no earlier step makes it and the kitchen does not hold it; the recipe lists "
                    f"{defect.object.label if defect.object else ''}, and the cook brings it only as listed "
                    "(no processed state the recipe does not name, in no container)")
        return f"{shown}: used, but no earlier step makes it, the kitchen does not hold it and the recipe does not list it"
    if defect.rule == "not-brought":
        return f"{shown}: holds {defect.detail}, which no input of the step brings"
    if defect.rule == "unknown-state":
        label = defect.object.label if defect.object is not None else ""
        return (f"{shown}: in state {defect.detail!r}, which no object of the knowledge base is in and the recipe "
                f"does not list for {label}")
    if defect.rule == "from-nothing":
        label = defect.object.label if defect.object is not None else ""
        return (f"{shown}: made, but no input of the step carries {label} "
                "nor anything a unit of the knowledge base turns into it")
    if defect.rule == "unseen-state-change":
        change = json.loads(defect.detail or "{}")
        before, after = change.get("from") or "(no state)", change.get("to") or "(no state)"
        label = defect.object.label if defect.object is not None else ""
        return f"{shown}: turns {label} from {before} into {after}, which no unit of the knowledge base does to {label}"
    return f"motion {defect.detail!r}: no unit of the knowledge base does it"


@dataclass(frozen=True)
class Check:
    """What ``check`` found in one tree: its defects in order (none: the tree passes)."""

    tree: str
    recipe: str | None
    steps: int
    defects: tuple[Defect, ...]

    @property
    def ok(self) -> bool:
        return not self.defects

    def lines(self) -> list[str]:
        """One line per defect, then the verdict."""
        lines = [d.text() for d in self.defects]
        counted = f"{len(self.defects)} defect(s)" if self.defects else "no defect"
        lines.append(f"{self.tree}: {self.steps} step(s), {counted}")
        return lines

    def summary(self) -> str:
        return self.lines()[-1]

    __repr__ = summary


def read_candidate(tree: str | Path, recipe: str | Path | None = None) -> Candidate:
    """A tree and its recipe read as ``validate`` and ``adapt`` read them (errors name the file)."""
    from foonkb.plan.replay import read_tree

    steps, _ = read_tree(Path(tree))
    if not steps:
        raise InputError(tree, None, "holds no functional unit: there is nothing to check")
    return Candidate(str(tree), tuple(steps), None if recipe is None else read_recipe(recipe, purpose="check"))


def check_candidates(con: duckdb.DuckDBPyConnection, candidates: Sequence[Candidate], hints: bool = True,
                     same_kb: bool = False, kb_ids: dict[ObjectKey, int] | None = None) -> list[Check]:
    """Check every candidate in one evaluation of ``rules/check.dl`` on ``con``; the facts and the
    defects stay in ``con``'s temporary tables ``check_*`` (``queries/check/tables.sql``).
    ``hints``: say "did you mean" (False: no hint is looked for). ``same_kb``: the knowledge base
    has not changed since the last check on ``con``, whose transition model is reused. ``kb_ids``:
    :func:`kb_object_ids` of ``con``, when the caller has it."""
    from foonkb.plan.replay import kitchen_from_database

    names = [c.path for c in candidates]
    if len(set(names)) != len(names):
        raise InputError(next(n for n in names if names.count(n) > 1), None, "given twice: check each tree once")
    objects = _load_facts(con, candidates, kitchen_from_database(con), kb_object_ids(con) if kb_ids is None else kb_ids)
    if not same_kb:
        kb_transition_model(con)
    tree_changes = _run("transitions.dl", con, unit_input="check_inputs", unit_output="check_outputs",
                        object="check_objects", object_state="check_object_states")
    try:
        con.execute(f"create or replace temp table check_step_change as {tree_changes.named_select('state_change')}")
    finally:
        _drop(con, tree_changes)
    comments.apply(con, comments.rules_comments(_rules("transitions.dl"), ["state_change"], " (foonkb check: on the checked trees' steps)",
                                                {"state_change": "check_step_change"}))
    con.execute(query_text("check/kb_motion.sql"))
    comments.apply(con, comments.schema_comments(query_text("check/kb_motion.sql")))
    found = _run(
        "check.dl", con, step="check_steps", unit_input="check_inputs", unit_output="check_outputs",
        object="check_objects", object_state="check_object_states", object_ingredient="check_object_ingredients",
        listed="check_listed", listed_state="check_listed", kitchen="check_kitchen", kitchen_form="check_kitchen_forms",
        kb_motion="check_kb_motion", kb_state="check_kb_states",
        kb_transition="check_kb_transition", kb_becomes="check_kb_becomes", step_change="check_step_change",
    )
    try:
        for relation in OUTPUTS:
            con.execute(f"create or replace temp table check_{relation} as {found.named_select(relation)}")
    finally:
        _drop(con, found)
    comments.apply(con, comments.rules_comments(_rules("check.dl"), OUTPUTS, " (foonkb check)", {r: f"check_{r}" for r in OUTPUTS}))
    rows = con.execute(query_text("check/defects.sql")).fetchall()
    comments.apply(con, comments.schema_comments(query_text("check/defects.sql")))
    hints = _hints(con, rows, objects) if hints else {}
    by_tree: dict[str, list[Defect]] = {c.path: [] for c in candidates}
    with_recipe = {c.path for c in candidates if c.recipe is not None}
    for tree, step, line, motion, rule, object_id, detail in rows:
        obj = objects[object_id] if object_id is not None else None
        hint = hints.get((tree, rule, obj.label if obj is not None else detail))
        by_tree[tree].append(Defect(tree, step, line, motion, rule, obj, detail, hint, tree in with_recipe))
    return [
        Check(c.path, c.recipe.path if c.recipe else None, len(c.steps), tuple(by_tree[c.path])) for c in candidates
    ]


def kb_transition_model(con: duckdb.DuckDBPyConnection) -> None:
    """The knowledge base's own transition model (``rules/transitions.dl`` on its units), kept as
    the temporary tables ``check_kb_transition(label, from, to)`` and ``check_kb_becomes(from, to)``."""
    kb_transitions = _run("transitions.dl", con)
    try:
        con.execute(f"create or replace temp table check_kb_transition as {kb_transitions.named_select('state_transition')}")
        con.execute(f"create or replace temp table check_kb_becomes as {kb_transitions.named_select('label_becomes')}")
    finally:
        _drop(con, kb_transitions)
    comments.apply(con, comments.rules_comments(_rules("transitions.dl"), ["state_transition", "label_becomes"],
                                                " (foonkb check: on the knowledge base's units)",
                                                {"state_transition": "check_kb_transition", "label_becomes": "check_kb_becomes"}))


@dataclass(frozen=True)
class CookBrings:
    """What the cook brings to a recipe, as ``rules/check.dl``'s ``brought`` has it: a raw listed
    ingredient as the recipe lists it (a single food whose label the recipe lists, in no container,
    in no processed state the recipe does not name for it and the kitchen does not hold it in)."""

    listed: dict[str, frozenset[str]]  # label -> the states the recipe lists it in
    processed: frozenset[str]  # states some unit of the knowledge base makes from another state
    forms: frozenset[tuple[str, str]]  # (label, state): the kitchen holds the single food so
    known: frozenset[str] | None = None  # the states the knowledge base has (None: every state)

    @classmethod
    def of(cls, con: duckdb.DuckDBPyConnection, recipe: Recipe, kitchen: Kitchen) -> CookBrings:
        """From the transition model on ``con`` (:func:`kb_transition_model` made it)."""
        return cls.for_recipe(recipe, processed_states(con), kitchen_forms(kitchen), known_states(con, kitchen))

    @classmethod
    def for_recipe(cls, recipe: Recipe, processed: frozenset[str], forms: frozenset[tuple[str, str]],
                   known: frozenset[str] | None = None) -> CookBrings:
        listed: dict[str, set[str]] = {}
        for i in recipe.ingredients:
            listed.setdefault(i.object, set()).update([i.state] if i.state else [])
        return cls({k: frozenset(v) for k, v in listed.items()}, processed, forms, known)

    def raw_state(self, label: str, state: str) -> bool:
        return (state in self.listed.get(label, ()) or (label, state) in self.forms
                or (state not in self.processed and (self.known is None or state in self.known)))

    def brings(self, obj: FoonObject) -> bool:
        return (obj.label in self.listed and not obj.ingredients and obj.container is None
                and all(self.raw_state(obj.label, s) for s in obj.states))


def processed_states(con: duckdb.DuckDBPyConnection) -> frozenset[str]:
    """rules/check.dl's ``processed``: the states some unit of the knowledge base makes from another."""
    return frozenset(r[0] for r in con.execute(query_text("check/processed.sql")).fetchall())


def known_states(con: duckdb.DuckDBPyConnection, kitchen: Kitchen) -> frozenset[str]:
    """rules/check.dl's ``kb_state``: every state an object of the knowledge base's units or kitchen is in."""
    return frozenset(r[0] for r in con.execute(query_text("check/kb_states.sql")).fetchall()) | frozenset(
        s for o in kitchen.objects for s in o.states)


def kb_becomes(con: duckdb.DuckDBPyConnection) -> dict[str, frozenset[str]]:
    """rules/check.dl's ``kb_becomes``: from -> the foods some unit of the knowledge base turns it into."""
    found: dict[str, set[str]] = {}
    for a, b in con.execute(query_text("check/becomes.sql")).fetchall():
        found.setdefault(a, set()).add(b)
    return {a: frozenset(b) for a, b in found.items()}


def kitchen_forms(kitchen: Kitchen) -> frozenset[tuple[str, str]]:
    """(label, state): the kitchen holds a single food ``label`` (no ingredients) in that state."""
    return frozenset((o.label, s) for o in kitchen.objects if not o.ingredients and o.label not in kitchen.utensils
                     for s in o.states)


def _rules(program: str) -> str:
    return rules_dir().joinpath(program).read_text(encoding="utf-8")


def kb_object_ids(con: duckdb.DuckDBPyConnection) -> dict[ObjectKey, int]:
    """Every object of the knowledge base by its identity (label, states, ingredients, container)."""
    ids: dict[ObjectKey, int] = {}
    for object_id, label, states, ingredients, container in con.execute(query_text("consolidate/objects.sql")).fetchall():
        ids.setdefault(FoonObject(label, tuple(states), tuple(ingredients), container).key, object_id)
    return ids


def _run(program: str, con: duckdb.DuckDBPyConnection, **inputs: str):  # type: ignore[no-untyped-def]
    """``rules/PROGRAM`` evaluated by the embedded engine on ``con``, its ``.input`` relations read
    from the tables named in ``inputs`` (else from the knowledge base, as ``kb.datalog`` reads them)."""
    from foonkb.derive.kb_datalog import compile_program, evaluate

    checked, _ = compile_program(Path(str(rules_dir().joinpath(program))))
    return evaluate(con, checked, engine="duckdb", inputs=inputs)


def _drop(con: duckdb.DuckDBPyConnection, run) -> None:  # type: ignore[no-untyped-def]
    """The temporary tables an evaluation left its outputs in (copied where they are wanted)."""
    with contextlib.suppress(duckdb.Error):
        con.execute(";\n".join(f"drop table if exists {name}" for name in run.results.values()))


def _insert(con: duckdb.DuckDBPyConnection, table: str, columns: Sequence[tuple[str, str]], rows: Sequence[Sequence[object]]) -> None:
    if rows:
        con.execute(f"insert into {table} select {unnest_select(columns)}", transpose(rows, len(columns)))


def _load_facts(con: duckdb.DuckDBPyConnection, candidates: Sequence[Candidate], kitchen: Kitchen,
                kb_ids: dict[ObjectKey, int]) -> dict[int, FoonObject]:
    """Fill the check_* tables with the candidates; the objects by the ids given them."""
    con.execute(query_text("check/tables.sql"))
    comments.apply(con, comments.schema_comments(query_text("check/tables.sql")))
    ids: dict[ObjectKey, int] = {}
    objects: dict[int, FoonObject] = {}
    trees, steps, inputs, outputs, listed = [], [], [], [], []
    unit_id = 0

    def number(obj: FoonObject) -> int:
        if obj.key not in ids:
            ids[obj.key] = len(ids) + 1
            objects[ids[obj.key]] = obj
        return ids[obj.key]

    for candidate in candidates:
        recipe = candidate.recipe
        trees.append((candidate.path, candidate.path, recipe.path if recipe else None))
        for n, step in enumerate(candidate.steps, start=1):
            unit_id += 1
            steps.append((unit_id, candidate.path, n, step.motion, step.line))
            for side, rows in ((step.inputs, inputs), (step.outputs, outputs)):
                for position, object_id in enumerate(dict.fromkeys(number(obj) for obj in side)):
                    rows.append((unit_id, position, object_id))
        if recipe is not None:
            listed.extend((candidate.path, i.object, i.state or "", i.line) for i in recipe.ingredients)
    held = set(kitchen.keys)
    forms = sorted(kitchen_forms(kitchen))
    _insert(con, "check_trees", [("tree", "VARCHAR"), ("path", "VARCHAR"), ("recipe", "VARCHAR")], trees)
    _insert(con, "check_steps", [("unit_id", "INTEGER"), ("tree", "VARCHAR"), ("number", "INTEGER"),
                                 ("motion", "VARCHAR"), ("line", "INTEGER")], steps)
    for table, rows in (("check_inputs", inputs), ("check_outputs", outputs)):
        _insert(con, table, [("unit_id", "INTEGER"), ("position", "INTEGER"), ("object_id", "INTEGER")], rows)
    _insert(con, "check_objects", [("object_id", "INTEGER"), ("label", "VARCHAR"), ("container", "VARCHAR"), ("text", "VARCHAR"),
                                   ("kb_object_id", "INTEGER")],
            [(i, o.label, o.container or "", o.describe(), kb_ids.get(o.key)) for i, o in objects.items()])
    _insert(con, "check_object_states", [("object_id", "INTEGER"), ("state", "VARCHAR")],
            [(i, s) for i, o in objects.items() for s in dict.fromkeys(o.states)])
    _insert(con, "check_object_ingredients", [("object_id", "INTEGER"), ("position", "INTEGER"), ("ingredient", "VARCHAR")],
            [(i, p, x) for i, o in objects.items() for p, x in enumerate(o.ingredients)])
    _insert(con, "check_listed", [("tree", "VARCHAR"), ("label", "VARCHAR"), ("state", "VARCHAR"), ("line", "INTEGER")], listed)
    _insert(con, "check_kitchen", [("object_id", "INTEGER")], [(i,) for i, o in objects.items() if o.key in held])
    _insert(con, "check_kitchen_forms", [("label", "VARCHAR"), ("state", "VARCHAR")], forms)
    _insert(con, "check_kb_states", [("state", "VARCHAR")], [(x,) for x in sorted(known_states(con, kitchen))])
    return objects


def _hints(con: duckdb.DuckDBPyConnection, rows: Sequence[tuple], objects: dict[int, FoonObject]) -> dict[tuple[str, str, str], str]:  # type: ignore[type-arg]
    """(tree, rule, label) -> a name spelled alike (queries/check/did_you_mean.sql): for an
    ingredient that never reaches the dish, one of the tree's names; for a motion, one of the
    knowledge base's; for an object, one the knowledge base or the recipe has."""
    asked: dict[tuple[str, str, str], str] = {}
    for tree, _, _, _, rule, object_id, detail in rows:
        label = objects[object_id].label if object_id is not None else detail
        if rule not in ("not-brought", "from-nothing", "unknown-state") and label:
            asked[(tree, rule, label)] = label
    if not asked:
        return {}
    con.execute(query_text("adapt/setup.sql"))
    found = con.execute(query_text("check/did_you_mean.sql"), {"asked": sorted(set(asked.values()))}).fetchall()
    hints: dict[tuple[str, str, str], str] = {}
    for tree, rule, label in asked:
        names = [(name, source, in_tree) for a, name, source, in_tree in found if a == label]
        if rule == "never-reaches":
            wanted = [n for n, source, t in names if source == "tree" and t == tree]
        elif rule == "unknown-motion":
            wanted = [n for n, source, _ in names if source == "motion"]
        else:
            wanted = [n for n, source, t in names if source == "kb" or (source == "recipe" and t == tree)]
        if wanted:
            hints[(tree, rule, label)] = " or ".join(dict.fromkeys(wanted))
    return hints
