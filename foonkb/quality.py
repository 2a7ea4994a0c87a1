"""Quality of adapted task trees, measured from the trees themselves (issue 21).

Replay says a tree runs; it does not say a cook would accept it. These measures read an
:class:`foonkb.adapt.Adaptation` the way a reviewer reads the file it writes, with the reference
dish's own tree beside it, and use nothing of how the adapter chose:

* **foreign food**: food in the tree (an object's label, or a name in its ingredients; utensils
  and containers are not food) that is neither a listed ingredient, nor what stands for one, nor
  in the reference dish's tree, nor a default ingredient of the knowledge base, nor the dish;
* **added steps**: for each object brought in for an ingredient, the steps of the tree marked
  ``added`` that it needs (its backward closure among them, each object from the first step
  that makes it): a detour is one of 5 or more;
* **substitutes**: each listed ingredient had under another label, with the label that stands
  for it and whether that label is a utensil;
* **added last**: whether an ingredient is added into the tree's last step (plating, slicing:
  rarely where a cook adds it);
* **replays** and **covers**, as the adapter's validator-backed verdict says.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass

from foonkb.adapt import ADDED, SUBSTITUTE, Adaptation, Adapter, foods
from foonkb.loader.model import ObjectKey
from foonkb.plan import Step

DETOUR_STEPS = 5  # an addition needing this many added steps or more is a detour


@dataclass(frozen=True)
class Quality:
    """What a reviewer would say of one adapted tree."""

    recipe: str
    foreign: tuple[str, ...]  # food in the tree from nowhere the recipe or its dish accounts for
    added_steps: dict[str, int]  # each addition's label -> the added steps it needs
    substitutes: tuple[tuple[str, str, bool], ...]  # (listed, standing in, stand-in is a utensil)
    replays: bool
    covers: bool
    added_last: bool = False  # an ingredient is added at the tree's last step (served, sliced)
    brought: int = 0  # listed ingredients the cook brings (foonkb.analogy): the kitchen lacks them

    @property
    def longest_addition(self) -> int:
        return max(self.added_steps.values(), default=0)

    @property
    def has_detour(self) -> bool:
        return self.longest_addition >= DETOUR_STEPS


def measure_all(adapter: Adapter, adaptations: Sequence[Adaptation]) -> list[Quality]:
    """The measures of adaptations made by ``adapter``, each beside its dish's tree as planned."""
    references = adapter.trees(a.dish.object_id for a in adaptations if a.dish is not None)
    return [
        measure(a, (references[a.dish.object_id] or ()) if a.dish else (), adapter.not_food, adapter.defaults, adapter.kitchen.keys)
        for a in adaptations
    ]


def measure(
    adaptation: Adaptation,
    reference: Sequence[Step],
    not_food: Collection[str],
    defaults: Collection[str],
    kitchen: Collection[ObjectKey] = frozenset(),
) -> Quality:
    """The measures of one adaptation; ``reference`` is its dish's tree, ``not_food`` the labels
    that are no food (queries/adapt/not_food.sql), ``defaults`` the default ingredients,
    ``kitchen`` the keys of the kitchen's objects (had without a step)."""
    steps = adaptation.steps
    in_tree = [o for s in steps for o in s.inputs + s.outputs]
    reference_objects = [o for s in reference for o in s.inputs + s.outputs]
    allowed = foods(reference_objects, not_food) | set(defaults)
    for m in adaptation.mappings:
        allowed.add(m.ingredient.object)
        if m.object is not None:
            allowed.add(m.object.label)
    if adaptation.goal is not None:
        allowed.add(adaptation.goal.label)
    foreign = tuple(sorted(foods(in_tree, not_food) - allowed))

    added_steps: dict[str, int] = {}
    # Each object is had from the kitchen, else from the first added step that makes it; a step
    # needs only what steps before it make (a knife a step hands back is no part of any making).
    made_by: dict[ObjectKey, int] = {}
    for n, step in enumerate(steps):
        if step.change == "added":
            for o in step.outputs:
                if o.key not in kitchen:
                    made_by.setdefault(o.key, n)
    for m in adaptation.mappings:
        if m.object is None or m.how not in (ADDED, SUBSTITUTE) or m.object.key not in made_by:
            continue
        needed, todo = set(), [(m.object.key, len(steps))]
        while todo:
            key, before = todo.pop()
            index = made_by.get(key)
            if index is None or index >= before or index in needed:
                continue
            needed.add(index)
            todo.extend((o.key, index) for o in steps[index].inputs)
        added_steps[m.object.label] = max(added_steps.get(m.object.label, 0), len(needed))

    substitutes = tuple(
        (m.ingredient.object, m.standing_label, m.standing_label in not_food)
        for m in adaptation.mappings
        if m.how == SUBSTITUTE and m.standing_label is not None and m.standing_label != m.ingredient.object
    )
    added_last = bool(steps) and any(change.startswith("added ") for change in steps[-1].changes)
    return Quality(
        adaptation.recipe.id, foreign, added_steps, substitutes, adaptation.replays, adaptation.covers, added_last,
        len(adaptation.brought),
    )
