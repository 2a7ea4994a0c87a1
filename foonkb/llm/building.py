"""Building a tree on a backbone (``consolidate``'s step 4, :mod:`foonkb.llm.consolidate`): the backbone's
steps replayed forward and repaired, the dish reached and served, the steps put in the instructions' order.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any

from foonkb.foon.model import FoonObject, ObjectKey
from foonkb.llm.cases import _Build, _Case
from foonkb.llm.check import CookBrings
from foonkb.llm.consolidation import (
    ConsolidatedStep,
    NetworkUnit,
    Origin,
    Repair,
    _out_of_order,
)
from foonkb.llm.order import (
    best_line,
    in_instruction_order,
    step_words,
    words,
)
from foonkb.plan.replay import required_inputs


class _Building:
    """The consolidator's building of a tree (a part of :class:`foonkb.llm.consolidate.Consolidator`)."""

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
            # a no-op (out what went in) by a motion the knowledge base knows (else check drops it for its motion)
            if made and made == {o.key for o in inputs if not o.is_bare_tool} and unit.motion in self.motions:
                del build.repairs[mark:]
                build.repairs.append(Repair(None, f"drops step {unit.origin.step} of candidate {unit.origin.candidate} ({unit.motion})",
                                            "it changes nothing: it makes what it takes in"))
                continue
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
