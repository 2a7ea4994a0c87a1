"""Analogy stage of adapt: a recipe ingredient the kitchen cannot have, brought by the cook and
prepared the way the FOON prepares its closest known sibling (issue 21, item 3; FOON expansion,
Paulius et al. 2018).

1. **Sibling** (``queries/adapt/analogy.sql``): the FOON's own label when it has one (anchovy,
   known only inside a dressing), else the label whose WordNet food sense is nearest (leek:
   onion, both vegetables). An ingredient neither knows stays missing: nothing is invented.
2. **Cloned units** (``rules/analogy.dl``, evaluated by the embedded engine in the session's
   connection): the sibling's preparations (units whose only food is the sibling and default
   ingredients), the kitchen objects that hold the sibling alone, and the units with no food at
   all (heating a pan) a preparation may need.
3. **Form** (:meth:`Analogies.form`): the cook brings the ingredient the way the kitchen holds its
   sibling (``onion (whole)``: ``leek (whole)``), else as a raw form of it that no unit makes (a
   whole truffle, which the FOON shaves); when the recipe lists a state, the cloned units
   that make it, at most ``max_steps`` of them, found by a forward search from the kitchen; when
   none makes it, the cook brings it as listed. Every object brought is reported: the tree
   assumes the kitchen plus what the cook brings.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass

import duckdb

from foonkb.datalog import Evaluator, compile_file
from foonkb.datalog.sql import table
from foonkb.foon.model import FoonObject, ObjectKey
from foonkb.loader.facts import fact_query
from foonkb.plan.planner import Planner, Step
from foonkb.plan.replay import Kitchen, required_inputs
from foonkb.runtime.resources import query_text, rules_dir

RULES_FILE = "analogy.dl"
BASE_INPUTS = ("unit_input", "unit_output", "object", "object_ingredient", "kitchen")


@dataclass(frozen=True)
class Sibling:
    """How an ingredient is handled: as ``known`` (its own label, a synonym's or a sibling's)."""

    new: str
    known: str
    relation: str  # 'own', 'synonym' or 'sibling'
    reason: str
    forms: tuple[FoonObject, ...]  # the kitchen's objects holding the sibling alone, then its raw forms, renamed
    units: tuple[Step, ...]  # the sibling's preparations (as written, not renamed)


@dataclass(frozen=True)
class Form:
    """What stands for the ingredient: the object, the cloned steps that make it, what the cook brings."""

    sibling: Sibling
    object: FoonObject
    steps: tuple[Step, ...]  # cloned, renamed for the new ingredient, in an order that runs
    brought: tuple[FoonObject, ...]
    state_listed: bool

    def describe(self) -> str:
        brought = ", ".join(o.describe() for o in self.brought)
        if self.steps:
            return f"the cook brings {brought}; made in {len(self.steps)} step(s) as the FOON makes {self.sibling.known}"
        return f"the cook brings {brought}"


def _detail(obj: FoonObject) -> int:
    return len(obj.states) + len(obj.ingredients) + (obj.container is not None)


def rename(obj: FoonObject, known: str, new: str) -> FoonObject:
    """The object with ``new`` in the place of ``known``, as its label and among its ingredients."""
    if known == new:
        return obj
    label = new if obj.label == known else obj.label
    ingredients = tuple(new if x == known else x for x in obj.ingredients)
    if label == obj.label and ingredients == obj.ingredients:
        return obj
    return FoonObject(label, obj.states, ingredients, obj.container)


def clone(step: Step, known: str, new: str) -> Step:
    """A derived unit: ``step`` with ``new`` in the place of ``known`` (its unit id is its provenance)."""
    inputs = tuple(rename(o, known, new) for o in step.inputs)
    outputs = tuple(rename(o, known, new) for o in step.outputs)
    return Step(
        step.unit_id,
        step.motion,
        inputs,
        outputs,
        step.depth,
        step.success_rate,
        step.n_inputs,
        input_ids=_kept_ids(step.inputs, inputs, step.input_ids),
        output_ids=_kept_ids(step.outputs, outputs, step.output_ids),
    )


def _kept_ids(
    before: tuple[FoonObject, ...], after: tuple[FoonObject, ...], ids: tuple[int | None, ...]
) -> tuple[int | None, ...]:
    """The ids of objects a clone kept as they were; None for a renamed one (not in the knowledge base)."""
    if not ids:
        return ()
    return tuple(i if a is b else None for a, b, i in zip(before, after, ids))


class Analogies:
    """The siblings of the labels asked for, with their cloned units, on one derived knowledge base."""

    def __init__(
        self,
        con: duckdb.DuckDBPyConnection,
        planner: Planner,
        kitchen: Kitchen,
        labels: Sequence[str],
        not_food: Collection[str],
        defaults: Collection[str],
    ) -> None:
        self.kitchen = kitchen
        self.siblings: dict[str, Sibling] = {}
        self._food_free: tuple[Step, ...] = ()
        if not labels:
            return
        con.execute(query_text("adapt/analogy.sql"), {"wanted": list(labels), "not_food": sorted(not_food)})
        rows = con.execute("select wanted, known, relation, reason from analogy order by wanted").fetchall()
        if not rows:
            return
        evaluator = Evaluator(compile_file(str(rules_dir().joinpath(RULES_FILE))), con=con)
        for relation in BASE_INPUTS:
            evaluator.load_query(relation, fact_query(relation))
        evaluator.load_rows("analogy", [(new, known) for new, known, _, _ in rows])
        evaluator.load_rows("not_food", [(label,) for label in sorted(not_food)])
        evaluator.load_rows("default_ingredient", [(label,) for label in sorted(defaults)])
        evaluator.run()
        units = con.execute(f"select c0, c1 from {table('cloned_unit')}").fetchall()
        forms = con.execute(
            f"select c0, c1, true from {table('kitchen_form')} union all select c0, c1, false from {table('raw_form')} order by 2"
        ).fetchall()
        food_free = [u for (u,) in con.execute(f"select c0 from {table('food_free_unit')} order by c0").fetchall()]
        steps = planner.steps([u for _, u in units] + food_free)
        objects = planner.objects(o for _, o, _ in forms)
        self._food_free = tuple(steps[u] for u in food_free)
        for new, known, relation, reason in rows:
            # The form the sibling is had in: the kitchen's before the raw ones, its own label
            # before a container holding it, the fewest states first (onion (whole) before onion
            # (whole) in [cutting board]).
            held = [
                objects[o]
                for o, in_kitchen in sorted(
                    ((o, k) for n, o, k in forms if n == new),
                    key=lambda f: (not f[1], objects[f[0]].label != known, _detail(objects[f[0]]), f[0]),
                )
            ]
            self.siblings[new] = Sibling(
                new,
                known,
                relation,
                reason,
                tuple(rename(o, known, new) for o in held),
                tuple(sorted((steps[u] for n, u in units if n == new), key=lambda s: s.unit_id)),
            )

    def form(self, label: str, state: str | None, max_steps: int) -> Form | None:
        """How the cook's ``label`` comes into the tree in ``state`` (None: any); None without a sibling."""
        sibling = self.siblings.get(label)
        if sibling is None:
            return None
        chosen = next((o for o in sibling.forms if state is None or (o.label == label and state in o.states)), None)
        if chosen is not None:
            return Form(sibling, chosen, (), (chosen,), True)
        made = self._prepare(sibling, state, max_steps) if state is not None else None
        if made is not None:
            return made
        listed = FoonObject(label, (state,) if state else ())
        return Form(sibling, listed, (), (listed,), True)

    def _prepare(self, sibling: Sibling, state: str, max_steps: int) -> Form | None:
        """The fewest cloned steps, by rounds from the kitchen and the sibling's forms, that make
        the new ingredient in ``state``: None when more than ``max_steps`` (or none) would."""
        new = sibling.new
        units = [clone(s, sibling.known, new) for s in sibling.units] + list(self._food_free)
        start = set(self.kitchen.keys) | {o.key for o in sibling.forms}
        available = set(start)
        maker: dict[ObjectKey, tuple[int, Step]] = {}  # what a step made first, with its round
        used: set[int] = set()
        target: FoonObject | None = None
        for round_number in range(1, max_steps + 1):
            runnable = [
                (n, s) for n, s in enumerate(units)
                if n not in used and all(o.key in available for o in required_inputs(s.inputs, self.kitchen.utensils))
            ]
            if not runnable:
                break
            for n, step in runnable:
                used.add(n)
                for out in step.outputs:
                    if out.key not in available and not out.is_bare_tool:
                        maker[out.key] = (round_number, step)
            available.update(maker)
            target = next(
                (o for _, s in sorted(maker.values(), key=lambda x: (x[0], x[1].unit_id)) for o in s.outputs
                 if o.label == new and state in o.states),
                None,
            )
            if target is not None:
                break
        if target is None:
            return None
        chain: dict[int, tuple[int, Step]] = {}
        wanted = [target]
        while wanted:
            obj = wanted.pop()
            if obj.key in start or obj.key not in maker:
                continue
            round_number, step = maker[obj.key]
            if id(step) not in chain:
                chain[id(step)] = (round_number, step)
                wanted.extend(required_inputs(step.inputs, self.kitchen.utensils))
        steps = tuple(s for _, s in sorted(chain.values(), key=lambda x: (x[0], x[1].unit_id)))
        if len(steps) > max_steps:
            return None
        needed = {o.key for s in steps for o in s.inputs}
        brought = tuple(o for o in sibling.forms if o.key in needed and o.key not in self.kitchen.keys)
        return Form(sibling, target, steps, brought, True)


def brought_kitchen(kitchen: Kitchen, brought: Iterable[FoonObject]) -> Kitchen:
    """The kitchen a tree assumes: the knowledge base's and what the cook brings."""
    extra = [o for o in dict.fromkeys(brought) if o.key not in kitchen.keys]
    return Kitchen(kitchen.objects + tuple(extra), kitchen.utensils) if extra else kitchen
