"""Checking, repairing and choosing (``consolidate``, :mod:`foonkb.llm.consolidate`): the directives
for the next build from what check found, the greedy choice among the backbones' trees, and the
solver's proven choice of each needed object's producer (:mod:`foonkb.llm.optimise`).
"""

from __future__ import annotations

import json
import time
from dataclasses import replace

from foonkb.foon.model import FoonObject, ObjectKey, UnitOccurrence
from foonkb.llm.cases import _Build, _Case, _passes
from foonkb.llm.check import CookBrings
from foonkb.llm.consolidation import Consolidation, Repair
from foonkb.llm.merging import _signature
from foonkb.llm.optimise import (
    PoolStep,
    choose,
    facts_text,
)
from foonkb.plan.replay import (
    Kitchen,
    required_inputs,
)
from foonkb.runtime.errors import FoonkbError


class _Choosing:
    """The consolidator's checking and choosing (a part of :class:`foonkb.llm.consolidate.Consolidator`)."""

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

    def _best(self, builds: list[_Build]) -> _Build | None:
        """The greedy choice among the backbones' trees (see the module documentation)."""
        def score(b: _Build) -> tuple[object, ...]:
            share = sum(s.from_candidates for s in b.steps) / len(b.steps) if b.steps else 0.0
            agreement = sum(len(s.candidates) for s in b.steps)
            cost = sum(self.cost.get(s.motion, 1.0) for s in b.steps)
            return (not _passes(b), len(b.check.defects) if b.check else 99, len(b.repairs) + len(b.drop), -share, -agreement,
                    cost, b.backbone)

        return min(builds, key=score) if builds else None

    def _optimise(self, case: _Case, best: _Build, builds: list[_Build]) -> tuple[_Build | None, bool, str]:
        """The solver's choice (``foonkb/llm/optimise.py``): of the pool (the greedy tree's steps,
        then every step of the other trees built that check found no defect in), the step that
        makes each object the tree needs. Gives the new tree (None: the greedy tree is the
        solver's too), whether it is proven best, and what the solver said."""
        pool: list[PoolStep] = []
        where: list[tuple[_Build, int]] = []
        seen: set[tuple[object, ...]] = set()
        for build in [best, *(b for b in builds if b is not best and b.check is not None)]:
            flawed = {d.step for d in build.check.defects} if build.check is not None else set()
            for i, step in enumerate(build.steps):
                key = (step.motion, tuple(o.key for o in step.inputs), tuple(o.key for o in step.outputs))
                if key in seen or (i + 1) in flawed:
                    continue
                seen.add(key)
                pool.append(PoolStep(step.motion, step.inputs, step.outputs, step.candidates, build is best))
                where.append((build, i))
        cook = CookBrings.for_recipe(case.recipe, self._processed, self._forms, self._known)
        brought = {k for b in builds for k in b.brought}

        def given(obj: FoonObject) -> bool:
            return obj.key in self.kitchen.keys or obj.key in brought or cook.brings(obj)

        assert best.goal is not None
        listed = [i.object for i in case.recipe.ingredients if i.object]
        facts = facts_text(pool, best.goal, listed, given, self.kitchen.utensils, self.cost)
        try:
            choice = choose(facts, self.time_limit)
        except FoonkbError as error:  # clingo missing, or failing on the program: said, and the greedy tree kept
            return None, False, f"{error}: the greedy tree is kept, not proven best"
        if choice.steps is None:
            return None, False, f"{choice.note}: the greedy tree is kept, not proven best"
        if set(choice.steps) == {n for n, (b, _) in enumerate(where) if b is best}:
            return None, choice.proven, choice.note
        chosen = [(pool[n], *where[n]) for n in choice.steps]
        return self._rebuilt(case, best, chosen, choice.steps.index(choice.last)), choice.proven, choice.note

    def _rebuilt(self, case: _Case, best: _Build, chosen: list[tuple[PoolStep, _Build, int]], dish: int) -> _Build:
        """The tree of the solver's steps: in an order that runs (the greedy tree's steps first,
        the dish's step last), each step with the repairs its own build made for it, and a repair
        for every step the solver chose in place of the greedy tree's."""
        goal = best.goal
        made_by = {n: {o.key for o in p.outputs if not o.is_bare_tool} for n, (p, _, _) in enumerate(chosen)}
        needs = {n: {o.key for o in required_inputs(p.inputs, self.kitchen.utensils)} for n, (p, _, _) in enumerate(chosen)}
        rank = {n: (b is not best, b.backbone, i) for n, (_, b, i) in enumerate(chosen)}
        order: list[int] = []
        waiting = sorted(set(rank) - {dish}, key=rank.__getitem__)
        while waiting:  # the first (by rank) whose inputs no waiting step makes
            ready = next((n for n in waiting if not any(needs[n] & made_by[m] for m in waiting if m != n)), waiting[0])
            order.append(ready)
            waiting.remove(ready)
        order.append(dish)
        new = _Build(case, best.backbone, dict(best.drop), dict(best.undo), dropped=list(best.dropped), goal=goal)
        new.repairs = [r for r in best.repairs if r.step is None]
        kept = {i for _, b, i in chosen if b is best}
        for n, step in enumerate(best.steps):
            if n not in kept:
                makes = {o.key for o in step.outputs if not o.is_bare_tool}
                makers = ", ".join(dict.fromkeys(f"{b.steps[i].motion} ({b.steps[i].source})" for _, b, i in chosen
                                                 if makes & {o.key for o in b.steps[i].outputs}))
                new.repairs.append(Repair(None, f"leaves out step {n + 1} of the greedy tree ({step.motion}, {step.source})",
                                          f"what it made is made by {makers or 'no step, as nothing needs it'}, better "
                                          "under the objective"))
        for position, n in enumerate(order, start=1):
            _, build, i = chosen[n]
            step = build.steps[i]
            new.repairs.extend(replace(r, step=position) for r in build.repairs if r.step == i + 1)
            if build is not best:
                made = ", ".join(o.describe() for o in step.outputs if not o.is_bare_tool)
                new.repairs.append(Repair(position, f"chooses {step.motion} ({step.source}) to make {made}",
                                          f"a step of the tree built on candidate {build.backbone}; better under the objective "
                                          "than the greedy tree's choice"))
                step = replace(step, changes=(*step.changes, (f"chosen by the solver, from the tree built on candidate "
                                              f"{build.backbone}")))
            new.steps.append(step)
        made: set[ObjectKey] = set()
        for step in new.steps:
            for obj in required_inputs(step.inputs, self.kitchen.utensils):
                if obj.key not in made and obj.key not in self.kitchen.keys:
                    new.brought.setdefault(obj.key, obj)
            made.update(o.key for o in step.outputs if not o.is_bare_tool)
        self._order(new)
        return new

    def _choose(self, case: _Case, best: _Build | None, optimal: bool, proof: str) -> Consolidation:
        merges = tuple(sorted(case.merges.values(), key=lambda m: m.label))
        network = len({_signature(u.motion, u.inputs, u.outputs) for u in case.units})
        if best is None:
            return Consolidation(case.recipe, tuple(case.paths), tuple(case.refused), merges, network, None, (), None,
                                 (), (), None, None, self.kitchen, time.perf_counter() - case.started, case.passing,
                                 proof="no tree: nothing to prove")
        return Consolidation(
            case.recipe, tuple(case.paths), tuple(case.refused), merges, network, best.backbone, tuple(best.steps), best.goal,
            tuple(best.brought.values()), tuple(best.repairs), best.replay, best.check, self.kitchen,
            time.perf_counter() - case.started, case.passing, tuple(dict.fromkeys(best.dropped)),
            len(case.candidates[best.backbone].steps), case.instructions, best.out_of_order_before, optimal, proof,
        )
