"""What a consolidation is (``foonkb consolidate``, :mod:`foonkb.llm.consolidate`): the merges, the
network's units, the consolidated tree's steps and repairs, and the result with its outputs.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from foonkb.foon.model import FoonObject, ObjectKey
from foonkb.foon.writers import object_json, unit_lines
from foonkb.llm.check import Check
from foonkb.llm.optimise import OBJECTIVE
from foonkb.llm.order import Instructions
from foonkb.loader.recipes import Recipe
from foonkb.plan.replay import (
    Kitchen,
    Replay,
    required_inputs,
)

METHOD = ("greedy: each candidate as the backbone, repaired forward; then the solver chooses, of every step the "
          "trees built have without a defect, the one that makes each needed object (rules/consolidate_optimal.lp)")


# ---- what a consolidation is ---------------------------------------------------------------------


@dataclass(frozen=True)
class Merge:
    """A candidate's label read as a name of the knowledge base or the recipe, and why."""

    label: str  # as a candidate writes it
    name: str  # the name it is read as
    state: str | None  # a state word glued to the name (liquidwater: liquid)
    reason: str  # exact, spelling, state, split, no split, empty, known state, unknown state ("(state)" labels)
    words: str | None = None  # split: the known words the label is glued from
    other: str | None = None  # no split: the other listed food the words name

    def describe(self) -> str:
        why = {
            "exact": "the same name",
            "spelling": "the same spelling apart from spaces and plurals",
            "state": f"a state word glued to the name (state {self.state})",
            "split": f"the words '{self.words}' glued together, whose last word(s) name {self.name}",
            "no split": (f"the words '{self.words}' glued together, but {self.other} names another food the recipe "
                         "lists, so reading it as the last one would lose that food: left as written" if self.other else
                         f"the words '{self.words}' glued together, but no run of them ending with the last is a name "
                         "of the recipe or the knowledge base: left as written"),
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
    optimal: bool = False  # the solver proved the tree best under OBJECTIVE
    proof: str = ""  # what the solver did: proven optimal, out of time, or why the greedy tree is kept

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
        lines.append(f"objective: {OBJECTIVE}")
        lines.append(f"optimal: {'yes' if self.optimal else 'no'}: {self.proof}")
        if self.instructions is not None:
            lines.append(f"order: the recipe's instructions ({self.instructions.path}), where the steps allow")
        if self.backbone is not None:
            lines.append(f"backbone: candidate {self.backbone}; merged network: {self.network} unit(s)")
        lines.extend(f"merge {m.describe()}" for m in self.merges if m.label != m.name or m.state or m.reason == "no split")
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
            "optimal": self.optimal,
            "objective": OBJECTIVE,
            "proof": self.proof,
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


def _out_of_order(lines: Sequence[int | None]) -> int:
    """Pairs of steps (each with a line) where the later step carries out an earlier line."""
    known = [x for x in lines if x is not None]
    return sum(a > b for i, a in enumerate(known) for b in known[i + 1:])
