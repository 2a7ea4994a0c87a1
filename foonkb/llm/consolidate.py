"""Consolidate stage: one task tree for a recipe from several candidate trees (issue 43, item 2).

``foonkb consolidate RECIPE CANDIDATE... --db KB`` and ``kb.consolidate(...)``. A language model
writes several candidate trees for a recipe; none holds together alone. This stage:

1. **Loads** the candidates as ``check`` reads them (:func:`foonkb.llm.check.read_candidate`), each
   step keeping its provenance (which candidate, which step).
2. **Normalises** their labels (objects, ingredients, containers) to the knowledge base's or the
   recipe's names where they name the same thing (``queries/consolidate/merges.sql``: exact, then
   spelling apart from spaces and plurals, then a state word glued to a name), and a utensil said
   to be ``empty`` to the bare utensil; every merge with its reason, kept as the temporary table
   ``consolidate_merges``.
3. **Merges** them into one network: a unit is its motion and the normalised labels of its inputs
   and outputs, and its agreement is how many candidates have it.
4. **Retrieves** a tree, greedily (not proven best under any objective): each candidate in turn is
   the backbone, replayed forward from the kitchen and what the cook brings (a single food the
   recipe lists, as ``check`` allows); an input nothing made is first sought among the network's
   units (the one most candidates agree on, then the cheapest motion) whose inputs are at hand, else
   replaced by the object of its label at hand (a repair); an ingredient no input brings is added
   as an input when the recipe lists it, else dropped (a repair); a listed ingredient that never
   reaches the dish is put into it at the last step (a repair). ``check`` then judges the tree; a
   step whose state change the knowledge base never saw for that food, or whose motion it does not
   know, is dropped (the cook brings the listed food as it was to come out) or has the change
   undone, and the tree is rebuilt, until ``check`` passes or nothing more can be repaired. Of the
   backbones' trees, the one that passes and replays with the fewest repairs, the most steps from
   the candidates, the most agreement and the cheapest motions is kept.

On a derived knowledge base, an input no candidate makes is first bridged with the FOON's own
units: the planner's tree for that very object from the kitchen, when it has at most
``max_bridge_steps`` steps (``adapt``'s bound on the steps it adds), each step ``FOON unit N``.
"""

from __future__ import annotations

import json
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import duckdb

from foonkb.foon.model import FoonObject, ObjectKey, UnitOccurrence
from foonkb.foon.writers import object_json, unit_lines
from foonkb.llm.check import (
    Candidate,
    Check,
    CookBrings,
    _insert,
    check_candidates,
    kb_becomes,
    kb_object_ids,
    kb_transition_model,
    kitchen_forms,
    known_states,
    processed_states,
    read_candidate,
)
from foonkb.llm.order import (
    Instructions,
    best_line,
    find_instructions,
    in_instruction_order,
    step_words,
    words,
)
from foonkb.loader.recipes import Recipe, read_recipe
from foonkb.plan.replay import (
    Kitchen,
    Replay,
    kitchen_from_database,
    replay,
    required_inputs,
)
from foonkb.plan.strategies import (
    DEFAULT_MAX_ADDED_STEPS,  # the bound adapt puts on the steps it adds
)
from foonkb.runtime import comments
from foonkb.runtime.errors import FoonkbError, InputError
from foonkb.runtime.resources import query_text

ROUNDS = 6  # check, repair, rebuild: at most this many times per backbone
MERGE_COLUMNS = [("recipe", "VARCHAR"), ("label", "VARCHAR"), ("name", "VARCHAR"), ("state", "VARCHAR"), ("reason", "VARCHAR")]
METHOD = "greedy: each candidate as the backbone, repaired forward; not proven best"


# ---- what a consolidation is ---------------------------------------------------------------------


@dataclass(frozen=True)
class Merge:
    """A candidate's label read as a name of the knowledge base or the recipe, and why."""

    label: str  # as a candidate writes it
    name: str  # the name it is read as
    state: str | None  # a state word glued to the name (liquidwater: liquid)
    reason: str  # exact, spelling, state, split, empty, known state, unknown state ("(state)" labels)
    words: str | None = None  # split: the known words the label is glued from

    def describe(self) -> str:
        why = {
            "exact": "the same name",
            "spelling": "the same spelling apart from spaces and plurals",
            "state": f"a state word glued to the name (state {self.state})",
            "split": f"the words '{self.words}' glued together, whose last word(s) name {self.name}",
            "empty": "a utensil said to be empty is the bare utensil",
            "known state": "a state the knowledge base does not have, read as the known state it spells or ends with",
            "unknown state": ("a state no object of the knowledge base is in and the recipe does not list, "
                              "read as no state"),
        }[self.reason]
        return f"{self.label} -> {self.name}: {why}"


@dataclass(frozen=True)
class Origin:
    """Where a candidate step comes from: the candidate's number (from 1, as given) and its step."""

    candidate: int
    step: int


@dataclass(frozen=True)
class NetworkUnit:
    """A normalised candidate step; ``agreement`` is every candidate step with the same motion and
    the same labels in and out."""

    origin: Origin
    motion: str
    inputs: tuple[FoonObject, ...]
    outputs: tuple[FoonObject, ...]
    agreement: tuple[Origin, ...]

    @property
    def candidates(self) -> tuple[int, ...]:
        return tuple(sorted({o.candidate for o in self.agreement}))


@dataclass(frozen=True)
class ConsolidatedStep:
    """One step of the consolidated tree and where it comes from (``source``)."""

    motion: str
    inputs: tuple[FoonObject, ...]
    outputs: tuple[FoonObject, ...]
    origin: Origin | None  # the candidate step it is (None: added)
    candidates: tuple[int, ...]  # every candidate that has this step
    change: str  # 'candidates' (as a candidate wrote it, normalised), 'repaired', 'foon', 'added'
    changes: tuple[str, ...] = ()
    unit_id: int | None = None  # the FOON unit it is, for a step bridged from the FOON
    agreement: tuple[Origin, ...] = ()  # every candidate step it is (candidate, step)
    instruction: int | None = None  # the line of the recipe's instructions it carries out (from 1)

    @property
    def source(self) -> str:
        if self.unit_id is not None:
            return f"FOON unit {self.unit_id}"
        if not self.candidates:
            return "added"
        return ("candidate " if len(self.candidates) == 1 else "candidates ") + ", ".join(map(str, self.candidates))

    @property
    def from_candidates(self) -> bool:
        return bool(self.candidates)


@dataclass(frozen=True)
class Repair:
    """What was changed to make the tree hold together, and why (step None: the whole tree)."""

    step: int | None  # the step of the consolidated tree (from 1), or of the backbone when dropped
    what: str
    why: str

    def text(self) -> str:
        return (f"step {self.step}: " if self.step is not None else "") + f"{self.what}: {self.why}"


@dataclass(frozen=True)
class Consolidation:
    """The consolidated tree of a recipe, how it was made, and the verdict."""

    recipe: Recipe
    candidates: tuple[str, ...]  # the candidate files, numbered from 1 as given
    refused: tuple[str, ...]  # candidates that could not be read (folder mode), with the reason
    merges: tuple[Merge, ...]
    network: int  # distinct units of the merged network
    backbone: int | None  # the candidate whose steps the tree follows
    steps: tuple[ConsolidatedStep, ...]
    goal: FoonObject | None
    brought: tuple[FoonObject, ...]
    repairs: tuple[Repair, ...]
    replay: Replay | None
    check: Check | None
    kitchen: Kitchen | None = field(default=None, repr=False, compare=False)
    seconds: float = 0.0
    candidates_passing: int = 0  # candidates that pass check as written (with the recipe)
    dropped_foods: tuple[str, ...] = ()  # foods of the candidates the recipe does not list, dropped
    backbone_steps: int = 0  # steps of the backbone candidate as written
    instructions: Instructions | None = None  # the recipe's instructions, which order the steps
    out_of_order_before: int = 0  # pairs of steps against the instructions' order before ordering

    @property
    def out_of_order(self) -> int:
        """Pairs of the tree's steps (each with an instruction line) where the later step carries
        out an earlier line: what the tree's needs forbid reordering."""
        return _out_of_order([s.instruction for s in self.steps])

    def _instruction_text(self, line: int | None) -> str | None:
        if line is None or self.instructions is None:
            return None
        return self.instructions.lines[line - 1]

    @property
    def replays(self) -> bool:
        """The steps run in order from the kitchen and what the cook brings, and end with a dish."""
        return self.replay is not None and self.replay.ok and bool(self.steps) and self.goal is not None

    @property
    def passes(self) -> bool:
        """``check`` finds no defect and the tree replays."""
        return self.replays and self.check is not None and self.check.ok

    @property
    def from_candidates(self) -> int:
        return sum(s.from_candidates for s in self.steps)

    @property
    def order(self) -> tuple[int, int]:
        """Pairs of the tree's steps that a candidate also has both of: how many it has in the
        tree's order, and how many the other way round (each pair counted once per candidate)."""
        kept = crossed = 0
        for i, first in enumerate(self.steps):
            for second in self.steps[i + 1:]:
                for candidate in set(first.candidates) & set(second.candidates):
                    a = min(o.step for o in first.agreement if o.candidate == candidate)
                    b = min(o.step for o in second.agreement if o.candidate == candidate)
                    if a < b:
                        kept += 1
                    elif a > b:
                        crossed += 1
        return kept, crossed

    @property
    def from_foon(self) -> int:
        return sum(s.unit_id is not None for s in self.steps)

    @property
    def dropped(self) -> int:
        """Steps of the backbone candidate left out (an unknown motion, an unseen state change)."""
        return sum(r.step is None and r.what.startswith("drops step") for r in self.repairs)

    @property
    def share_from_candidates(self) -> float:
        return self.from_candidates / len(self.steps) if self.steps else 0.0

    @property
    def lost(self) -> list[str]:
        """Listed ingredients that do not reach the dish (check's never-reaches)."""
        if self.check is None:
            return [i.object for i in self.recipe.distinct]
        return [d.detail or "" for d in self.check.defects if d.rule == "never-reaches"]

    @property
    def unlisted_foods(self) -> list[str]:
        """Foods of the tree the recipe does not list and no step mixes (a mixture, a dish,
        any object holding ingredients, is made from the listed ones)."""
        utensils = self.kitchen.utensils if self.kitchen is not None else frozenset()
        listed = {i.object for i in self.recipe.ingredients}
        mixtures = {o.label for s in self.steps for o in (*s.inputs, *s.outputs) if o.ingredients}
        foods = {label for s in self.steps for o in (*s.inputs, *s.outputs) for label in (o.label, *o.ingredients)}
        return sorted(foods - utensils - listed - mixtures)

    @property
    def given(self) -> list[FoonObject]:
        """Every object the tree takes as given: the kitchen's it uses and what the cook brings."""
        made: set[ObjectKey] = set()
        given: dict[ObjectKey, FoonObject] = {}
        utensils = self.kitchen.utensils if self.kitchen is not None else frozenset()
        for step in self.steps:
            for obj in required_inputs(step.inputs, utensils):
                if obj.key not in made:
                    given.setdefault(obj.key, obj)
            made.update(o.key for o in step.outputs if not o.is_bare_tool)
        return list(given.values())

    @property
    def verdict(self) -> str:
        if not self.steps:
            return "no tree"
        parts = ["replays" if self.replays else "does not replay"]
        parts.append("passes check" if self.check is not None and self.check.ok else
                     f"check finds {len(self.check.defects) if self.check else '?'} defect(s)")
        parts.append(f"{self.from_candidates} of {len(self.steps)} steps from the candidates")
        return ", ".join(parts)

    def header_lines(self) -> list[str]:
        lines = [f"recipe {self.recipe.id} ({self.recipe.type}), consolidated by foonkb from {len(self.candidates)} candidate(s)"]
        lines.extend(f"candidate {n}: {p}" for n, p in enumerate(self.candidates, start=1))
        lines.extend(f"refused: {r}" for r in self.refused)
        lines.append(f"retrieval: {METHOD}")
        if self.instructions is not None:
            lines.append(f"order: the recipe's instructions ({self.instructions.path}), where the steps allow")
        if self.backbone is not None:
            lines.append(f"backbone: candidate {self.backbone}; merged network: {self.network} unit(s)")
        lines.extend(f"merge {m.describe()}" for m in self.merges if m.label != m.name or m.state)
        if self.goal is not None:
            lines.append(f"dish: {self.goal.describe()}")
        if self.brought:
            lines.append("the cook brings: " + ", ".join(o.describe() for o in self.brought))
        lines.extend(f"repair {r.text()}" for r in self.repairs)
        if self.check is not None and not self.check.ok:
            lines.extend(f"defect {d.text()}" for d in self.check.defects)
        lines.append(f"verdict: {self.verdict}")
        return lines

    def text(self) -> str:
        """The tree as a FOON file, explained in # comments (each step's source)."""
        lines = [f"# {line}" for line in self.header_lines()]
        lines.append("//")
        for step in self.steps:
            said = f"; instruction {step.instruction}" if step.instruction is not None else ""
            lines.append(f"# {step.source}{said}" + (f" ({'; '.join(step.changes)})" if step.changes else ""))
            lines.extend(unit_lines(step.inputs, step.motion, step.outputs))
        return "\n".join(lines) + "\n"

    def written(self, output_format: str) -> str:
        if output_format == "html":
            return self.html_text()
        return self.text() if output_format == "foon" else json.dumps(self.to_json(), indent=2, ensure_ascii=False) + "\n"

    def html_text(self) -> str:
        from foonkb.render.view import ViewStep, tree_page

        steps = [
            ViewStep(None, s.motion, s.inputs, s.outputs, change="added" if not s.candidates else
                     ("adapted" if s.changes else "unchanged"), changes=(s.source, *s.changes))
            for s in self.steps
        ]
        title = f"recipe {self.recipe.id} ({self.recipe.type}) [consolidated]"
        return tree_page(title, self.header_lines(), steps, self.goal, self.kitchen, self.brought, name="consolidated")

    def _ingredient_json(self, ingredient: Any, lost: bool) -> dict[str, Any]:
        """A listed ingredient as ``adapt -f json`` has it: how the tree has it, the object that
        stands for it, and the merges that read a candidate's label as its name."""
        standing = _standing(ingredient.object, self.steps)
        merges = [m for m in self.merges if m.name == ingredient.object and m.label != m.name]
        brought = any(o.label == ingredient.object for o in self.brought)
        return {
            "object": ingredient.object,
            "state": ingredient.state,
            "how": "lost" if lost else ("brought by the cook" if brought else "in tree"),
            "match": merges[0].reason if merges else ("exact" if standing is not None else None),
            "score": None,
            "state_listed": ingredient.state is None or any(
                ingredient.state in o.states for s in self.steps for o in (*s.inputs, *s.outputs) if o.label == ingredient.object
            ),
            "stands_for_it": standing,
            "note": "",
            "reason": "; ".join(m.describe() for m in merges),
            "form": "",
        }

    def to_json(self) -> dict[str, Any]:
        failure = self.replay.failure if self.replay is not None else None
        reaching = set(self.lost)
        return {
            "recipe": self.recipe.id,
            "type": self.recipe.type,
            "path": self.recipe.path,
            "strategy": "consolidate",
            "method": METHOD,
            "optimal": False,
            "candidates": [{"candidate": n, "path": p} for n, p in enumerate(self.candidates, start=1)],
            "refused": list(self.refused),
            "instructions": None if self.instructions is None else self.instructions.path,
            "backbone": self.backbone,
            "network_units": self.network,
            "merges": [{"label": m.label, "name": m.name, "state": m.state, "reason": m.reason, "words": m.words}
                       for m in self.merges],
            "goal": None if self.goal is None else object_json(self.goal),
            "dish": None,  # no reference dish: the candidates' own
            "ingredients": [self._ingredient_json(i, i.object in reaching) for i in self.recipe.distinct],
            "dropped": list(self.dropped_foods),
            "kept": [],
            "reference_steps": self.backbone_steps,
            "brought": [object_json(o) for o in self.brought],
            "kitchen": [object_json(o) for o in self.given],
            "steps": [
                {
                    "step": n,
                    "unit_id": s.unit_id,
                    "source": s.source,
                    "candidates": list(s.candidates),
                    "candidate_step": None if s.origin is None else {"candidate": s.origin.candidate, "step": s.origin.step},
                    "agreement": [{"candidate": o.candidate, "step": o.step} for o in s.agreement],
                    "change": s.change,
                    "changes": list(s.changes),
                    "instruction": s.instruction,
                    "instruction_text": self._instruction_text(s.instruction),
                    "input_nodes": [object_json(o) for o in s.inputs],
                    "motion_node": s.motion,
                    "output_nodes": [object_json(o) for o in s.outputs],
                }
                for n, s in enumerate(self.steps, start=1)
            ],
            "repairs": [{"step": r.step, "what": r.what, "why": r.why} for r in self.repairs],
            "problem": "" if self.steps else "; ".join(self.refused) or "no step is left to consolidate",
            "verdict": {
                "replays": self.replays,
                "passes_check": self.check is not None and self.check.ok,
                "defects": [] if self.check is None else [d.text() for d in self.check.defects],
                "lost": self.lost,
                "steps_from_candidates": self.from_candidates,
                "steps": len(self.steps),
                "first_failing_step": None if failure is None else failure.step,
            },
        }


def _standing(label: str, steps: Sequence[ConsolidatedStep]) -> dict[str, object] | None:
    """The first object of the tree that is the ingredient or holds it."""
    for step in steps:
        for obj in (*step.inputs, *step.outputs):
            if obj.label == label:
                return object_json(obj)
    for step in steps:
        for obj in (*step.inputs, *step.outputs):
            if label in obj.ingredients:
                return object_json(obj)
    return None


# ---- the consolidator ----------------------------------------------------------------------------


@dataclass
class _Case:
    """One recipe on its way: its candidates, merges, network and the trees built so far."""

    recipe: Recipe
    paths: list[str]
    refused: list[str]
    candidates: dict[int, Candidate]  # by number
    merges: dict[str, Merge] = field(default_factory=dict)
    units: list[NetworkUnit] = field(default_factory=list)
    started: float = 0.0
    passing: int = 0
    instructions: Instructions | None = None
    lines: dict[Origin, int] = field(default_factory=dict)  # each candidate step's instruction line


@dataclass
class _Build:
    """A tree built on one backbone, and the repairs the check asked for."""

    case: _Case
    backbone: int
    drop: dict[Origin, str] = field(default_factory=dict)  # candidate steps dropped, and why
    undo: dict[tuple[Origin, ObjectKey], tuple[str, str, str]] = field(default_factory=dict)  # change undone
    steps: list[ConsolidatedStep] = field(default_factory=list)
    dropped: list[str] = field(default_factory=list)  # unlisted foods dropped
    brought: dict[ObjectKey, FoonObject] = field(default_factory=dict)
    repairs: list[Repair] = field(default_factory=list)
    goal: FoonObject | None = None
    check: Check | None = None
    replay: Replay | None = None
    out_of_order_before: int = 0  # pairs of steps against the instructions' order, as built

    @property
    def name(self) -> str:
        return f"{self.case.recipe.path} (consolidated on candidate {self.backbone})"


class Consolidator:
    """Consolidates candidate trees against one knowledge base (its connection may be read-only)."""

    def __init__(self, con: duckdb.DuckDBPyConnection, motion_cost: str | Path | None = None,
                 max_bridge_steps: int = DEFAULT_MAX_ADDED_STEPS) -> None:
        from foonkb.plan.planner import Planner

        self.con = con
        self.max_bridge_steps = max_bridge_steps
        try:  # bridging plans with the FOON's units: only on a derived knowledge base
            self.planner: Planner | None = Planner(con) if max_bridge_steps > 0 else None
        except FoonkbError:
            self.planner = None
        self._bridges: dict[ObjectKey, tuple[Any, ...] | None] = {}
        self._known_words: frozenset[str] | None = None  # the words a glued label may be split into
        self._kb_objects: dict[ObjectKey, int] = {}
        self._kb_ids = kb_object_ids(con)  # for check's facts, and the objects a bridge may be planned for
        if self.planner is not None:
            self._kb_objects = self._kb_ids
        self.kitchen = kitchen_from_database(con)
        self.motions = {m: rate for m, rate in con.execute(query_text("consolidate/motions.sql")).fetchall()}
        self.cost = self._costs(motion_cost)
        kb_transition_model(con)  # what the cook brings, and check's unseen state changes
        self._processed, self._forms = processed_states(con), kitchen_forms(self.kitchen)
        self._becomes = kb_becomes(con)
        self._known = known_states(con, self.kitchen)
        con.execute(query_text("adapt/setup.sql"))
        con.execute(query_text("consolidate/tables.sql"))
        comments.apply(con, comments.schema_comments(query_text("consolidate/tables.sql")))
        con.execute(query_text("consolidate/names.sql"))
        comments.apply(con, comments.schema_comments(query_text("consolidate/names.sql")))
        self.kitchen_by_label: dict[str, list[FoonObject]] = {}
        for obj in self.kitchen.objects:
            self.kitchen_by_label.setdefault(obj.label, []).append(obj)
        for found in self.kitchen_by_label.values():  # the plainest first: a bare container, not one holding salt
            found.sort(key=lambda o: (len(o.ingredients), o.container is not None, len(o.states)))

    def _costs(self, path: str | Path | None) -> dict[str, float]:
        """A motion's cost: ``motion_cost.json`` when given (the lab's), else 1 - the KB's success rate."""
        if path is None:
            return {m: 1.0 - (rate if rate is not None else 0.5) for m, rate in self.motions.items()}
        from foonkb.foon.json_form import load_json

        data = load_json(Path(path))
        if not isinstance(data, dict) or not all(isinstance(v, (int, float)) for v in data.values()):
            raise InputError(path, 1, "expected an object of motion: cost")
        return {str(k): float(v) for k, v in data.items()}

    # ---- the whole run ----------------------------------------------------------------------

    def consolidate_many(self, jobs: Sequence[tuple[str | Path, Sequence[str | Path]]], skip_unreadable: bool = False) -> list[Consolidation]:
        """Each (recipe, candidates) consolidated; the checks of all the trees in one evaluation per round."""
        cases = [self._read(recipe, paths, skip_unreadable) for recipe, paths in jobs]
        self._normalise(cases)
        # the candidates as written are checked with the first round's trees, in the same evaluation
        raw = [(case, c) for case in cases for c in case.candidates.values()]
        builds: list[_Build] = [
            _Build(case, number) for case in cases for number in sorted(case.candidates)
        ]
        pending = list(builds)
        for round_number in range(ROUNDS):
            if not pending:
                break
            for build in pending:
                self._build(build)
            given = [c for _, c in raw] if round_number == 0 else []
            checks = check_candidates(
                self.con, given + [Candidate(b.name, tuple(self._occurrences(b)), b.case.recipe) for b in pending],
                hints=False, same_kb=True, kb_ids=self._kb_ids,  # the knowledge base's transition model, made when the consolidator was
            )
            for (case, _), result in zip(raw, checks[:len(given)]):
                case.passing += result.ok
            checks = checks[len(given):]
            again = []
            for build, result in zip(pending, checks):
                build.check = result
                if not result.ok and self._ask_repairs(build):
                    again.append(build)
            pending = again
        for build in builds:
            kitchen = self._kitchen(build)
            build.replay = replay(self._occurrences(build), kitchen, build.goal) if build.steps else None
        return [self._choose(case, [b for b in builds if b.case is case]) for case in cases]

    def _read(self, recipe: str | Path, paths: Sequence[str | Path], skip_unreadable: bool) -> _Case:
        started = time.perf_counter()
        read = read_recipe(recipe, purpose="consolidate")
        if not paths:
            raise InputError(recipe, None, "no candidate tree given: there is nothing to consolidate")
        candidates: dict[int, Candidate] = {}
        refused = []
        for number, path in enumerate(paths, start=1):
            try:
                candidates[number] = read_candidate(path, recipe)
            except FoonkbError as error:
                if not skip_unreadable:
                    raise
                refused.append(str(error))
        if not candidates and not skip_unreadable:
            raise InputError(recipe, None, "none of its candidate trees reads as FOON: there is nothing to consolidate")
        return _Case(read, [str(p) for p in paths], refused, candidates, started=started,
                     instructions=find_instructions(read.id, paths))

    # ---- normalising and merging ------------------------------------------------------------

    def _normalise(self, cases: Sequence[_Case]) -> None:
        for case in cases:
            asked, states = set(), set()
            for candidate in case.candidates.values():
                for step in candidate.steps:
                    for obj in (*step.inputs, *step.outputs):
                        asked.add(obj.label)
                        asked.update(obj.ingredients)
                        if obj.container:
                            asked.add(obj.container)
                        states.update(obj.states)
            listed = sorted({i.object for i in case.recipe.ingredients if i.object})
            rows = self.con.execute(query_text("consolidate/merges.sql"),
                                    {"asked": sorted(asked), "listed": listed, "states": sorted(states)}).fetchall()
            case.merges = {label: Merge(label, name, state, reason) for label, name, state, reason in rows}
            for label, merge in self._split_merges(sorted(asked - set(case.merges)), listed).items():
                case.merges[label] = merge
            units: list[tuple[Origin, str, tuple[FoonObject, ...], tuple[FoonObject, ...]]] = []
            for number, candidate in sorted(case.candidates.items()):
                for n, step in enumerate(candidate.steps, start=1):
                    units.append((Origin(number, n), step.motion, self._objects(case, step.inputs), self._objects(case, step.outputs)))
            agreement: dict[tuple[object, ...], list[Origin]] = {}
            for origin, motion, inputs, outputs in units:
                agreement.setdefault(_signature(motion, inputs, outputs), []).append(origin)
            case.units = [NetworkUnit(o, m, i, out, tuple(agreement[_signature(m, i, out)])) for o, m, i, out in units]
            if case.instructions is not None:  # each candidate step's line: the candidates follow the lines
                lines = case.instructions.words()
                previous: dict[int, int | None] = {}
                for unit in case.units:
                    line = best_line(step_words(unit.motion, unit.inputs, unit.outputs), lines,
                                     previous.get(unit.origin.candidate))
                    line = line if line is not None else previous.get(unit.origin.candidate)
                    previous[unit.origin.candidate] = line
                    if line is not None:
                        case.lines[unit.origin] = line
            self.con.execute(query_text("consolidate/forget.sql"), {"recipe": case.recipe.path})
            _insert(self.con, "consolidate_merges", MERGE_COLUMNS,
                    [(case.recipe.path, m.label, m.name, m.state, m.reason) for m in case.merges.values()])

    def _split_merges(self, labels: Sequence[str], listed: Sequence[str]) -> dict[str, Merge]:
        """Glued labels no other way reads (``butterthemixtosauce``): split into the fewest known
        words (a noun of the lexicon, a word of a knowledge base's name, or a short word such as
        ``the``, ``to``; ``queries/consolidate/known_words.sql``), and read as the name that the
        longest run of words ending with the last spells, the head of the compound
        (``queries/consolidate/split_names.sql``: the recipe's names first): ``butter the mix to
        sauce`` is ``sauce``; ``strawberry milkshake``, whose last word names nothing known, stays."""
        glued = [label for label in labels if GLUED.fullmatch(label)]
        if not glued:
            return {}
        if self._known_words is None:  # read once per run
            from foonkb.adapt.lexicon import wordnet_folder

            found = self.con.execute(query_text("consolidate/known_words.sql"), {"folder": str(wordnet_folder())}).fetchall()
            self._known_words = frozenset(w for (w,) in found) | frozenset(SHORT_WORDS)
        known = self._known_words
        splits = {g: words for g in glued if len(words := _split_words(g, known)) > 1}
        runs = sorted({" ".join(w[i:j]) for w in splits.values() for i in range(len(w)) for j in range(i + 1, len(w) + 1)})
        if not runs:
            return {}
        names = {run: (name, source) for run, name, source in
                 self.con.execute(query_text("consolidate/split_names.sql"), {"runs": runs, "listed": list(listed)}).fetchall()}
        merges = {}
        for label, words in splits.items():
            best: tuple[tuple[int, int, int], str] | None = None
            for i in range(len(words)):  # the runs ending with the last word: the head of the compound
                named = names.get(" ".join(words[i:]))
                if named is not None and words[i] not in SHORT_WORDS:
                    rank = (len(words) - i, -named[1], 0)
                    if best is None or rank > best[0]:
                        best = (rank, named[0])
            if best is not None:
                merges[label] = Merge(label, best[1], None, "split", " ".join(words))
        return merges

    def _objects(self, case: _Case, objects: Sequence[FoonObject]) -> tuple[FoonObject, ...]:
        return tuple(dict.fromkeys(self._object(case, o) for o in objects))

    def _object(self, case: _Case, obj: FoonObject) -> FoonObject:
        def name(label: str) -> str:
            merge = case.merges.get(label)
            return merge.name if merge is not None else label

        merge = case.merges.get(obj.label)
        states = list(obj.states)
        if merge is not None and merge.state and merge.state not in states:
            states.insert(0, merge.state)
        label = name(obj.label)
        if label in self.kitchen.utensils and states == ["empty"] and not obj.ingredients and not obj.container:
            case.merges.setdefault(f"{obj.label} (empty)", Merge(f"{obj.label} (empty)", label, None, "empty"))
            states = []
        states = [s for s in states if s != label]  # grinder (grinder)
        states = [t for t in (self._state(case, label, x) for x in states) if t]
        ingredients = tuple(dict.fromkeys(name(x) for x in obj.ingredients))
        return FoonObject(label, tuple(dict.fromkeys(states)), ingredients, name(obj.container) if obj.container else None)

    def _state(self, case: _Case, label: str, state: str) -> str | None:
        """A state the knowledge base has, as written; an unknown one (check's ``unknown-state``)
        read as the known state it spells but for case and spaces (``Liquid``) or ends with
        (``roughlychopped``: chopped), else as no state; each reading a merge ``(state)``."""
        listed = {i.state for i in case.recipe.ingredients if i.object == label and i.state}
        if state in self._known or state in listed:
            return state
        squashed = state.lower().replace(" ", "")
        found = sorted((k for k in self._known if k.replace(" ", "") == squashed), key=len) or sorted(
            (k for k in self._known if len(k) >= 4 and squashed.endswith(k.replace(" ", ""))), key=lambda k: (-len(k), k))
        name = found[0] if found else None
        reason = "known state" if name else "unknown state"
        case.merges.setdefault(f"({state})", Merge(f"({state})", f"({name})" if name else "(no state)", None, reason))
        return name

    # ---- building a tree on a backbone -------------------------------------------------------

    def _build(self, build: _Build) -> None:
        """The backbone's steps replayed forward and repaired (see the module documentation)."""
        case = build.case
        listed = {i.object: i for i in case.recipe.ingredients if i.object}
        available: set[ObjectKey] = set(self.kitchen.keys)
        latest: dict[str, FoonObject] = {}  # label -> the last object of it at hand
        compositions: dict[str, set[str]] = {}  # mixture label -> what it held (check's composition)
        build.steps, build.brought, build.repairs, build.dropped = [], {}, [], []
        utensils = self.kitchen.utensils

        def number() -> int:
            return len(build.steps) + 1

        def at_hand(obj: FoonObject) -> bool:
            return obj.key in available

        def bring(obj: FoonObject) -> None:
            build.brought.setdefault(obj.key, obj)
            available.add(obj.key)
            latest.setdefault(obj.label, obj)

        cook = CookBrings.for_recipe(case.recipe, self._processed, self._forms, self._known)

        def broughtable(obj: FoonObject) -> bool:
            return cook.brings(obj)

        def supply(obj: FoonObject, consumer: Origin) -> FoonObject | None:
            """What stands for an input: itself (at hand, brought, or made by a unit inserted
            now), else an object of its label at hand (a repair), else None (dropped)."""
            if at_hand(obj):
                return obj
            if broughtable(obj):
                bring(obj)
                return obj
            unit = self._producer(case, obj, consumer, available, cook, build)
            if unit is not None:
                for x in required_inputs(unit.inputs, utensils):
                    if not at_hand(x):
                        bring(x)  # _producer took only units whose other inputs the cook brings
                inserted = (f"inserted from candidate {unit.origin.candidate}, step {unit.origin.step}: it makes {obj.describe()}",)
                record(ConsolidatedStep(unit.motion, unit.inputs, unit.outputs, unit.origin, unit.candidates, "candidates",
                                        inserted, agreement=unit.agreement))
                return obj
            bridge = self._bridge(obj)
            if bridge is not None:
                for step in bridge:
                    record(ConsolidatedStep(step.motion, step.inputs, step.outputs, None, (), "foon",
                                            (f"bridged from the FOON: it makes {obj.describe()}",), step.unit_id))
                return obj
            if obj.label in listed and not obj.ingredients:  # a listed food nothing makes so: as the cook brings it
                raw = replace(obj, states=tuple(s for s in obj.states if cook.raw_state(obj.label, s)) or
                              ((listed[obj.label].state,) if listed[obj.label].state else ()), container=None)
                if cook.brings(raw):
                    if not at_hand(raw):
                        bring(raw)
                    build.repairs.append(Repair(number(), f"takes {raw.describe()} for {obj.describe()}",
                                                "no step makes the latter, and the cook brings a listed food only raw, "
                                                "as the recipe lists it, in no container"))
                    return raw
            unlisted_food = obj.label not in utensils and not obj.ingredients
            stand = latest.get(obj.label) or next(iter(self.kitchen_by_label.get(obj.label, ())), None)
            if unlisted_food and stand is not None and stand.key in self.kitchen.keys:
                stand = None  # a food the recipe does not list is not fetched from the kitchen for it
            if stand is not None and stand.key in available:
                build.repairs.append(Repair(number(), f"takes {stand.describe()} for {obj.describe()}",
                                            "no step makes the latter and nothing else has it"))
                return stand
            build.repairs.append(Repair(number(), f"drops the input {obj.describe()}",
                                        "no step makes it, the kitchen does not hold it and the recipe does not list it"))
            if obj.label not in utensils:
                build.dropped.append(obj.label)
            return None

        def brings_of(inputs: Sequence[FoonObject], outputs: Sequence[FoonObject]) -> set[str]:
            carried = set()
            for x in inputs:
                carried.add(x.label)
                carried.update(x.ingredients)
            more = True
            while more:
                more = False
                for label in list(carried):
                    extra = compositions.get(label, set()) - carried
                    if extra:
                        carried |= extra
                        more = True
            return carried | {o.label for o in outputs}

        def record(step: ConsolidatedStep) -> None:
            build.steps.append(step)
            for obj in (*step.inputs, *step.outputs):
                if obj.label not in utensils and obj.ingredients:
                    compositions.setdefault(obj.label, set()).update(obj.ingredients)
            for obj in step.outputs:
                if not obj.is_bare_tool:
                    available.add(obj.key)
                    latest[obj.label] = obj

        backbone = [u for u in case.units if u.origin.candidate == build.backbone]
        last = backbone[-1] if backbone else None
        for unit in backbone:
            if unit.origin in build.drop:
                build.repairs.append(Repair(None, f"drops step {unit.origin.step} of candidate {unit.origin.candidate} ({unit.motion})",
                                            build.drop[unit.origin]))
                continue
            changes: list[str] = []
            inputs: list[FoonObject] = []
            mark = len(build.repairs)  # the repairs of this step (a step inserted for it comes before it)
            needed = {o.key for o in required_inputs(unit.inputs, utensils)}
            for obj in unit.inputs:
                got = supply(obj, unit.origin) if obj.key in needed else obj
                if got is not None:
                    if got is not obj:
                        changes.append(f"{got.describe()} for {obj.describe()}")
                    inputs.append(got)
            for obj in required_inputs(inputs, utensils):  # what substitutes no longer stand for
                if obj.key not in available:
                    got = supply(obj, unit.origin)
                    inputs = [got if x is obj else x for x in inputs if got is not None or x is not obj]
                    if got is not None and got is not obj:
                        changes.append(f"{got.describe()} for {obj.describe()}")
            if not inputs:
                build.repairs.append(Repair(None, f"drops step {unit.origin.step} of candidate {unit.origin.candidate} ({unit.motion})",
                                            "nothing it takes in is at hand"))
                continue
            outputs: list[FoonObject] = []
            for obj in unit.outputs:
                undone = build.undo.get((unit.origin, obj.key))
                if undone is not None:
                    before, after, why = undone
                    states = [s for s in obj.states if s != after] + ([before] if before and before not in obj.states else [])
                    new = replace(obj, states=tuple(dict.fromkeys(states)))
                    build.repairs.append(Repair(number(), f"makes {new.describe()}, not {obj.describe()}", why))
                    changes.append(f"{new.describe()} for {obj.describe()}")
                    obj = new
                outputs.append(obj)
            carried = brings_of(inputs, [])
            for k, obj in enumerate(outputs):  # check's from-nothing: a food no input carries nor becomes
                if obj.label in utensils or obj.ingredients or obj.label in carried or any(
                        obj.label in self._becomes.get(a, ()) for a in carried):
                    continue
                if obj.label in listed:
                    extra = latest.get(obj.label) if latest.get(obj.label) is not None and latest[obj.label].key in available else None
                    if extra is None:
                        extra = FoonObject(obj.label, (listed[obj.label].state,) if listed[obj.label].state else ())
                        bring(extra)
                    inputs.append(extra)
                    carried |= brings_of([extra], [])
                    build.repairs.append(Repair(number(), f"adds {extra.describe()} as an input",
                                                f"the step makes {obj.describe()}, and no input carries {obj.label}"))
                    changes.append(f"added input {extra.describe()}")
                else:
                    build.repairs.append(Repair(number(), f"drops the output {obj.describe()}",
                                                f"no input of the step carries {obj.label} nor anything the knowledge base "
                                                "turns into it, and the recipe does not list it"))
                    changes.append(f"dropped output {obj.describe()}")
                    build.dropped.append(obj.label)
                    outputs[k] = None  # type: ignore[call-overload]
            outputs = [o for o in outputs if o is not None]
            brings = brings_of(inputs, outputs)
            for k, obj in enumerate(outputs):
                keep = []
                for x in obj.ingredients:
                    if x in brings:
                        keep.append(x)
                    elif x in listed:
                        extra = latest.get(x) if latest.get(x) is not None and latest[x].key in available else None
                        if extra is None:
                            extra = FoonObject(x, (listed[x].state,) if listed[x].state else ())
                            bring(extra)
                        inputs.append(extra)
                        brings |= brings_of([extra], [])
                        keep.append(x)
                        build.repairs.append(Repair(number(), f"adds {extra.describe()} as an input",
                                                    f"{obj.describe()} holds {x}, which no input brought"))
                        changes.append(f"added input {extra.describe()}")
                    else:
                        build.repairs.append(Repair(number(), f"drops {x} from {obj.describe()}",
                                                    "no input of the step brings it and the recipe does not list it"))
                        changes.append(f"dropped {x}")
                        build.dropped.append(x)
                if len(keep) != len(obj.ingredients):
                    outputs[k] = replace(obj, ingredients=tuple(keep))
            inputs = list(dict.fromkeys(inputs))
            outputs = list(dict.fromkeys(outputs))
            made = {o.key for o in outputs if not o.is_bare_tool}
            repeated = next((n for n, s in enumerate(build.steps, start=1) if s.motion == unit.motion and made and
                             made == {o.key for o in s.outputs if not o.is_bare_tool}), None)
            if repeated is not None and (unit is not last or repeated == len(build.steps)):
                del build.repairs[mark:]  # what was done for it is undone with it (steps inserted for it stay)
                build.repairs.append(Repair(None, f"drops step {unit.origin.step} of candidate {unit.origin.candidate} ({unit.motion})",
                                            f"it repeats step {repeated}: the same motion making the same objects"))
                continue
            record(ConsolidatedStep(unit.motion, tuple(inputs), tuple(outputs), unit.origin, unit.candidates,
                                    "repaired" if changes else "candidates", tuple(changes), agreement=unit.agreement))
            build.repairs[mark:] = [replace(r, step=len(build.steps)) if r.step is not None else r for r in build.repairs[mark:]]
        self._reach_dish(build, listed, latest, available, bring)
        self._serve(build)
        self._order(build)

    def _serve(self, build: _Build) -> None:
        """The dish into the vessel it is served in, when a candidate's dish is in it and the
        recipe's instructions name it in a later line than the dish's own vessel (a smoothie
        poured from the blender into a glass): a last step, by that
        candidate's last motion, from the dish to it. The vessel is taken in when the kitchen
        holds it; when it does not, the step takes none in, and the repair says so."""
        case, goal, utensils = build.case, build.goal, self.kitchen.utensils
        if case.instructions is None or goal is None or not build.steps:
            return
        lines = case.instructions.words()
        here = goal.label if goal.label in utensils and goal.ingredients else goal.container
        offered: dict[str, list[NetworkUnit]] = {}
        for number in sorted(case.candidates):
            units = [u for u in case.units if u.origin.candidate == number]
            for obj in (units[-1].outputs if units else ()):
                vessel = obj.label if obj.label in utensils and obj.ingredients else obj.container
                if vessel and vessel != here and vessel in utensils:
                    offered.setdefault(vessel, []).append(units[-1])
        def last_line(vessel: str | None) -> int:  # the last instruction naming the vessel (0: none)
            return max((n for n, line in enumerate(lines, start=1) if vessel and words(vessel) <= line), default=0)

        named = {v: last_line(v) for v in offered}
        named = {v: n for v, n in named.items() if n > last_line(here)}  # named after the dish's own vessel
        if not named:
            return
        vessel = max(named, key=lambda v: (named[v], len(offered[v]), v))
        unit = offered[vessel][0]
        bare = FoonObject(vessel)
        held = bare.key in self.kitchen.keys
        served = FoonObject(vessel, (), goal.ingredients) if goal.label in utensils else replace(goal, container=vessel)
        who = ", ".join(dict.fromkeys(str(u.origin.candidate) for u in offered[vessel]))
        said = f"the dish of candidate(s) {who} is in {vessel}, and instruction {named[vessel]} says so"
        already = [n for n, s in enumerate(build.steps) if served.key in {o.key for o in s.outputs}]
        if already:  # a step already serves the dish so: it is made the last step, and none is added
            k = already[-1]
            if any(served.key in {o.key for o in s.inputs} for s in build.steps[k + 1:]):
                return  # a later step takes the served dish in: the tree goes on from it
            if k != len(build.steps) - 1:
                build.steps.append(build.steps.pop(k))
                moved = {k + 1: len(build.steps)} | {n: n - 1 for n in range(k + 2, len(build.steps) + 1)}
                build.repairs = [replace(r, step=moved.get(r.step, r.step)) if r.step is not None else r for r in build.repairs]
                build.repairs.append(Repair(len(build.steps), f"makes the step serving {served.describe()} the last",
                                            f"{said}; the step already serves the dish into {vessel}, so none is added"))
            build.goal = served
            return
        why = said + ("" if held else f"; the knowledge base's kitchen holds no {vessel}, so the step takes none in")
        build.steps.append(ConsolidatedStep(unit.motion, (goal, bare) if held else (goal,), (served,), None,
                                            tuple(sorted({u.origin.candidate for u in offered[vessel]})), "added",
                                            (f"serves the dish into {vessel}",), agreement=tuple(u.origin for u in offered[vessel])))
        build.repairs.append(Repair(len(build.steps), f"serves {goal.describe()} into {vessel}: {served.describe()}", why))
        build.goal = served

    def _order(self, build: _Build) -> None:
        """The steps in a topological order of the tree that prefers the lowest instruction line
        (``foonkb/llm/order.py``), each step given its line; the dish's step stays last,
        and the repairs' step numbers follow their steps."""
        case, steps = build.case, build.steps
        if case.instructions is None or not steps:
            return
        lines = case.instructions.words()
        numbered = [case.lines.get(s.origin) if s.origin is not None else
                    best_line(step_words(s.motion, s.inputs, s.outputs), lines, None) for s in steps]
        made = [{o.key for o in s.outputs if not o.is_bare_tool} for s in steps]
        used = [{o.key for o in s.inputs} for s in steps]

        def needs(j: int, i: int) -> bool:  # j takes in an object i makes (availability only grows)
            return bool(used[j] & made[i])

        order = in_instruction_order(numbered, needs, len(steps) - 1 if build.goal is not None else -1)
        build.out_of_order_before = _out_of_order(numbered)
        position = {old: new for new, old in enumerate(order)}
        build.steps = [replace(steps[i], instruction=numbered[i]) for i in order]
        build.repairs = [replace(r, step=position[r.step - 1] + 1) if r.step is not None and r.step - 1 in position else r
                         for r in build.repairs]

    def _reach_dish(self, build: _Build, listed, latest, available, bring) -> None:  # type: ignore[no-untyped-def]
        """Every listed ingredient into the dish: one that never reaches it goes in at the last step."""
        if not build.steps:
            build.goal = None
            return
        last = build.steps[-1]
        dishes = [o for o in last.outputs if not o.is_bare_tool]
        if not dishes:
            build.goal = None
            return
        dish = max(dishes, key=lambda o: len(o.ingredients))
        reached = {dish.label, *dish.ingredients}
        made = {o.label: o for s in build.steps for o in s.outputs}
        grew = True
        while grew:
            grew = False
            for label in list(reached):
                obj = made.get(label)
                if obj is not None and not set(obj.ingredients) <= reached:
                    reached |= set(obj.ingredients)
                    grew = True
        lacking = [x for x in listed if x not in reached]
        if lacking:
            inputs = list(last.inputs)
            for x in lacking:
                obj = latest.get(x) if latest.get(x) is not None and latest[x].key in available else None
                if obj is None:
                    obj = FoonObject(x, (listed[x].state,) if listed[x].state else ())
                    bring(obj)
                inputs.append(obj)
            new = replace(dish, ingredients=tuple(dict.fromkeys((*dish.ingredients, *lacking))))
            outputs = tuple(new if o == dish else o for o in last.outputs)
            build.steps[-1] = replace(last, inputs=tuple(dict.fromkeys(inputs)), outputs=outputs, change="repaired",
                                      changes=(*last.changes, f"put {', '.join(lacking)} into the dish"))
            build.repairs.append(Repair(len(build.steps), f"puts {', '.join(lacking)} into {new.describe()}",
                                        "listed in the recipe, and no step of the candidate puts it into the dish"))
            dish = new
        build.goal = dish

    def _producer(self, case: _Case, obj: FoonObject, consumer: Origin, available: set[ObjectKey],
                  cook: CookBrings, build: _Build) -> NetworkUnit | None:
        """A unit of the merged network (not the backbone's own) that makes ``obj`` from what is at
        hand or brought: the one most candidates agree on, then the cheapest motion."""
        found = []
        for unit in case.units:
            if unit.origin.candidate == consumer.candidate or unit.origin in build.drop:
                continue
            if obj.key not in {o.key for o in unit.outputs} or unit.motion not in self.motions:
                continue
            needed = required_inputs(unit.inputs, self.kitchen.utensils)
            if all(x.key in available or cook.brings(x) for x in needed):
                found.append(unit)
        if not found:
            return None
        return min(found, key=lambda u: (-len(u.candidates), self.cost.get(u.motion, 1.0), u.origin.candidate, u.origin.step))

    def _bridge(self, obj: FoonObject) -> tuple[Any, ...] | None:
        """The FOON's own tree for the very object, from the kitchen, when the knowledge base is
        derived and the tree has at most ``max_bridge_steps`` steps (planned once per object)."""
        if self.planner is None or obj.key not in self._kb_objects:
            return None
        if obj.key not in self._bridges:
            from foonkb.plan.planner import Goal

            steps = None
            tree = self.planner.plan(Goal(self._kb_objects[obj.key], obj), "fewest-units")
            if tree.reachable and tree.steps and len(tree.steps) <= self.max_bridge_steps:
                steps = tree.steps
            self._bridges[obj.key] = steps
        return self._bridges[obj.key]

    # ---- checking, repairing, choosing ----------------------------------------------------------

    def _occurrences(self, build: _Build) -> list[UnitOccurrence]:
        return [UnitOccurrence(s.inputs, s.motion, s.outputs, build.name, n) for n, s in enumerate(build.steps, start=1)]

    def _kitchen(self, build: _Build) -> Kitchen:
        from foonkb.adapt.analogy import brought_kitchen

        return brought_kitchen(self.kitchen, build.brought.values())

    def _ask_repairs(self, build: _Build) -> bool:
        """Directives for the next build from what check found; False when there is none new."""
        asked = False
        listed = {i.object for i in build.case.recipe.ingredients}
        for defect in build.check.defects if build.check else ():
            if defect.step is None:
                continue
            step = build.steps[defect.step - 1]
            if step.origin is None or step.origin in build.drop:
                continue
            if defect.rule == "unknown-motion":
                build.drop[step.origin] = f"the knowledge base knows no motion {step.motion!r}"
                asked = True
            elif defect.rule == "unseen-state-change" and defect.object is not None:
                change = json.loads(defect.detail or "{}")
                before, after = change.get("from", ""), change.get("to", "")
                label = defect.object.label
                why = (f"the knowledge base has never seen {label} turned from {before or '(no state)'} into "
                       f"{after or '(no state)'}")
                foods = [o for o in step.outputs if not o.is_bare_tool and o.label not in self.kitchen.utensils]
                if all(not o.ingredients and o.label in listed for o in foods):
                    build.drop[step.origin] = why + f"; what it makes of {label} is taken as the cook brings it"
                    asked = True
                elif (step.origin, defect.object.key) not in build.undo:
                    build.undo[(step.origin, defect.object.key)] = (before, after, why)
                    asked = True
        return asked

    def _choose(self, case: _Case, builds: list[_Build]) -> Consolidation:
        def score(b: _Build) -> tuple[object, ...]:
            ok = b.replay is not None and b.replay.ok and b.goal is not None and b.check is not None and b.check.ok
            share = sum(s.from_candidates for s in b.steps) / len(b.steps) if b.steps else 0.0
            agreement = sum(len(s.candidates) for s in b.steps)
            cost = sum(self.cost.get(s.motion, 1.0) for s in b.steps)
            return (not ok, len(b.check.defects) if b.check else 99, len(b.repairs) + len(b.drop), -share, -agreement, cost, b.backbone)

        merges = tuple(sorted(case.merges.values(), key=lambda m: m.label))
        network = len({_signature(u.motion, u.inputs, u.outputs) for u in case.units})
        if not builds:
            return Consolidation(case.recipe, tuple(case.paths), tuple(case.refused), merges, network, None, (), None,
                                 (), (), None, None, self.kitchen, time.perf_counter() - case.started, case.passing)
        best = min(builds, key=score)
        return Consolidation(
            case.recipe, tuple(case.paths), tuple(case.refused), merges, network, best.backbone, tuple(best.steps), best.goal,
            tuple(best.brought.values()), tuple(best.repairs), best.replay, best.check, self.kitchen,
            time.perf_counter() - case.started, case.passing, tuple(dict.fromkeys(best.dropped)),
            len(case.candidates[best.backbone].steps), case.instructions, best.out_of_order_before,
        )


GLUED = re.compile(r"[a-z]{7,}")  # a label that may be words glued together
SHORT_WORDS = ("the", "to", "of", "in", "and", "with", "into", "on", "for", "a")


def _split_words(label: str, known: set[str]) -> list[str]:
    """``label`` as the fewest known words, glued (the longer last word on a tie); [] if none."""
    n = len(label)
    best: list[list[str] | None] = [None] * (n + 1)
    best[n] = []
    for i in range(n - 1, -1, -1):
        for j in range(n, i, -1):  # the longer word first
            rest = best[j]
            if rest is not None and label[i:j] in known and (best[i] is None or len(rest) + 1 < len(best[i] or [])):
                best[i] = [label[i:j], *rest]
    return best[0] or []


def _out_of_order(lines: Sequence[int | None]) -> int:
    """Pairs of steps (each with a line) where the later step carries out an earlier line."""
    known = [x for x in lines if x is not None]
    return sum(a > b for i, a in enumerate(known) for b in known[i + 1:])


def _signature(motion: str, inputs: Sequence[FoonObject], outputs: Sequence[FoonObject]) -> tuple[object, ...]:
    """A unit as the candidates agree on it: the motion and the labels in and out."""
    return (motion, tuple(sorted({o.label for o in inputs})), tuple(sorted({o.label for o in outputs})))


SUMMARY_COLUMNS = ("recipe", "type", "candidates", "readable", "candidates passing check", "consolidated passes",
                   "steps", "from candidates", "from the FOON", "added", "repairs", "lost")


def summary_rows(results: Sequence[Consolidation]) -> list[list[object]]:
    """One row per recipe: the folder's summary table."""
    return [
        [r.recipe.id, r.recipe.type, len(r.candidates), len(r.candidates) - len(r.refused), r.candidates_passing,
         "yes" if r.passes else "no", len(r.steps), r.from_candidates, r.from_foon, len(r.steps) - r.from_candidates - r.from_foon,
         len(r.repairs), ", ".join(r.lost)]
        for r in results
    ]


def folder_jobs(folder: str | Path, recipes: str | Path) -> tuple[list[tuple[Path, list[Path]]], list[str]]:
    """A folder laid out as ``K/ID.json`` (candidate K of recipe ID): each recipe (found as
    ``RECIPES/TYPE/ID.json`` or ``RECIPES/ID.json``) with its candidates in the order of K; the
    trees whose recipe is not found, and the recipes that cannot be read, as one line each."""
    folder, recipes = Path(folder), Path(recipes)
    if not recipes.is_dir():
        raise FoonkbError(f"--recipes {recipes}: not a folder")
    trees = sorted(folder.glob("*/*.json"), key=lambda p: (p.stem, _order(p.parent.name)))
    if not trees:
        raise FoonkbError(f"{folder}: holds no K/ID.json candidate tree")
    found = {p.stem: p for p in sorted(recipes.glob("*.json")) + sorted(recipes.glob("*/*.json"))}
    jobs: dict[str, tuple[Path, list[Path]]] = {}
    missing = []
    unreadable: dict[Path, str] = {}
    for tree in trees:
        if tree.stem not in found:
            missing.append(f"{tree}: no recipe {tree.stem}.json under {recipes}")
            continue
        recipe = found[tree.stem]
        if recipe not in unreadable and tree.stem not in jobs:
            try:
                read_recipe(recipe, purpose="consolidate")
            except InputError as error:  # told once, its candidates left out with it
                unreadable[recipe] = str(error)
                missing.append(str(error))
        if recipe not in unreadable:
            jobs.setdefault(tree.stem, (recipe, []))[1].append(tree)
    return list(jobs.values()), missing


def _order(name: str) -> tuple[int, str]:
    return (int(name), "") if name.isdigit() else (1 << 30, name)


def consolidate(con: duckdb.DuckDBPyConnection, recipe: str | Path, candidates: Sequence[str | Path],
                motion_cost: str | Path | None = None) -> Consolidation:
    """One recipe's candidates consolidated (errors name the file)."""
    return Consolidator(con, motion_cost).consolidate_many([(recipe, candidates)])[0]
