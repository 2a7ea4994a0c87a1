"""Quality of adapted task trees, measured from the trees themselves (issue 21).

Replay says a tree runs; it does not say a cook would accept it. These measures read an
:class:`foonkb.adapt.model.Adaptation` the way a reviewer reads the file it writes, with the reference
dish's own tree beside it, and use nothing of how the adapter chose:

* **foreign food**: food in the tree (an object's label, or a name in its ingredients; utensils
  and containers are not food) that is neither a listed ingredient, nor what stands for one, nor
  in the reference dish's tree, nor a default ingredient of the knowledge base, nor the dish,
  nor what a step preparing a listed ingredient makes of it (an egg cracked into ``egg white and yolk``),
  nor the pantry food the tree declares (``Adaptation.pantry``, issue 44: the pantry's oil a
  composed fried dish takes, the water a staple boils in);
* **added steps**: for each object brought in for an ingredient, the steps of the tree marked
  ``added`` that it needs (its backward closure among them, each object from the first step
  that makes it): a detour is one of 5 or more;
* **substitutes**: each listed ingredient had under another label, with the label that stands
  for it and whether that label is a utensil;
* **added last**: whether an ingredient is added into the tree's last step (plating, slicing:
  rarely where a cook adds it);
* **empty-handed steps**: steps a dropped ingredient left doing nothing to food, every food they
  give back taken in as it is (pouring an empty bowl into an empty processor, or from the pot into
  a spoon of nothing): a cook skips them;
* **added at the heat**: ingredients added at a step that heats without mixing (its motion has a
  ``heating`` word of rules/cook_term.facts (:func:`foonkb.adapt.model.motion_words`) and it does not mix (:func:`foonkb.adapt.model.mixes`): ``bake``, ``boil``, ``fry``,
  not ``cook and stir``) that no unit of the FOON with that motion takes in
  (``queries/adapt/motion_inputs.sql``): raw flour and yeast put onto the baking tray at
  ``bake``, where the FOON's recipes put in only what was made before;
* **replays** and **covers**, as the adapter's validator-backed verdict says.

And for a lab recipe held out of the FOON and adapted back from its raw ingredients
(:func:`held_out`): the :func:`ingredient_recall` of its ingredients in the adapted tree and the
:func:`motion_jaccard` of the two trees' motions.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import duckdb

from foonkb.adapt.adapt import Adapter
from foonkb.adapt.model import (
    ADDED,
    LEFT_OUT,
    SUBSTITUTE,
    Adaptation,
    appears,
    foods,
    mixes,
    motion_words,
    passes_food_through,
)
from foonkb.foon.model import FoonObject, ObjectKey, UnitOccurrence
from foonkb.loader.recipes import Recipe
from foonkb.plan.planner import Step
from foonkb.runtime.resources import query_text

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
    brought: int = 0  # listed ingredients the cook brings (foonkb.adapt.analogy): the kitchen lacks them
    empty_handed: int = 0  # steps a drop left doing nothing to food (what food they give back, they took in)
    added_at_heat: tuple[tuple[str, str], ...] = ()  # (label, motion): added where it heats, as no FOON unit does

    @property
    def longest_addition(self) -> int:
        return max(self.added_steps.values(), default=0)

    @property
    def has_detour(self) -> bool:
        return self.longest_addition >= DETOUR_STEPS


def measure_all(adapter: Adapter, adaptations: Sequence[Adaptation]) -> list[Quality]:
    """The measures of adaptations made by ``adapter``, each beside its dish's tree as planned."""
    references = adapter.trees(a.dish.object_id for a in adaptations if a.dish is not None)
    taken_in = motion_inputs(adapter.con)
    return [
        measure(
            a, (references[a.dish.object_id] or ()) if a.dish else (), adapter.not_food, adapter.defaults,
            adapter.kitchen.keys, taken_in,
        )
        for a in adaptations
    ]


def motion_inputs(con: duckdb.DuckDBPyConnection) -> frozenset[tuple[str, str]]:
    """Every (label, motion) of the knowledge base: a unit of that motion takes that label in."""
    return frozenset((label, motion) for label, motion in con.execute(query_text("adapt/motion_inputs.sql")).fetchall())


def heats_without_mixing(motion: str) -> bool:
    """Whether a step of ``motion`` heats (bake, boil, fry, ...) and mixes nothing (not cook and stir)."""
    return bool(set(motion.split()) & motion_words("heating")) and not mixes(motion)


def measure(
    adaptation: Adaptation,
    reference: Sequence[Step],
    not_food: Collection[str],
    defaults: Collection[str],
    kitchen: Collection[ObjectKey] = frozenset(),
    taken_in: Collection[tuple[str, str]] = frozenset(),
) -> Quality:
    """The measures of one adaptation; ``reference`` is its dish's tree, ``not_food`` the labels
    that are no food (queries/adapt/not_food.sql), ``defaults`` the default ingredients,
    ``kitchen`` the keys of the kitchen's objects (had without a step), ``taken_in`` the (label,
    motion) pairs of the FOON's units (:func:`motion_inputs`)."""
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
    allowed |= set(adaptation.pantry)  # declared with the tree (rules/cook_term.facts' pantry)
    for step in steps:  # what a listed ingredient's preparation makes of it: the egg cracked
        if step.prepares:
            allowed |= foods(step.outputs, not_food)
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
    empty_handed = sum(
        1
        for s in steps
        if any(c.endswith("(dropped)") for c in s.changes) and passes_food_through(s.inputs, s.outputs, not_food)
    )
    # What a step took in as an addition, it says: "added <the object as described>".
    added_at_heat = tuple(
        (given.label, s.motion)
        for s in steps
        if s.change != "added" and heats_without_mixing(s.motion)
        for given in s.inputs
        if f"added {given.describe()}" in s.changes and (given.label, s.motion) not in taken_in
    )
    return Quality(
        adaptation.recipe.id, foreign, added_steps, substitutes, adaptation.replays, adaptation.covers, added_last,
        len(adaptation.brought), empty_handed, added_at_heat,
    )


# ---- leave-one-out reconstruction (issue 21, item 6) -------------------------------------------


@dataclass(frozen=True)
class HeldOut:
    """A lab recipe held out of the FOON: its true tree, the dish it makes, its raw ingredients."""

    recipe: Recipe  # the dish's type and the raw ingredients, as adapt takes them
    steps: tuple[UnitOccurrence, ...]  # the true tree
    dish: FoonObject


def held_out(
    path: str | Path, utensils: Collection[str], categories: Sequence[tuple[Sequence[str], Sequence[str]]]
) -> HeldOut | None:
    """The recipe a lab subgraph is, as Recipe1M would give it: its dish (of the objects made and
    never taken in, not utensils, the one holding the most ingredients, the latest on a tie), the
    dish's type (``categories`` as (names, dish labels), the first name of the first category
    whose dishes include the dish's label, else whose names include it, its last word, or that
    word's singular), and its raw ingredients (the food among inputs no unit makes, each label
    once, with its first state). None when no category names the dish."""
    from foonkb.loader.recipes import Ingredient
    from foonkb.plan.replay import read_tree

    steps, _ = read_tree(path)
    made = {o.key for s in steps for o in s.outputs}
    taken = {o.key for s in steps for o in s.inputs}
    ends = [
        (len(o.ingredients), n, o) for n, s in enumerate(steps) for o in s.outputs
        if o.key not in taken and o.label not in utensils
    ]
    if not ends:
        return None
    dish = max(ends, key=lambda e: (e[0], e[1]))[2]
    last_word = dish.label.split()[-1]
    words = {dish.label, last_word, last_word.removesuffix("s")}
    kind = next((names[0] for names, labels in categories if dish.label in labels), None)
    kind = kind or next((names[0] for names, _ in categories if words & set(names)), None)
    if kind is None:
        return None
    raw: dict[str, str | None] = {}
    for step in steps:
        for obj in step.inputs:
            if obj.key not in made and obj.label not in utensils and not obj.is_bare_tool:
                raw.setdefault(obj.label, obj.states[0] if obj.states else None)
    ingredients = tuple(Ingredient(label, state, n) for n, (label, state) in enumerate(raw.items(), 1))
    return HeldOut(Recipe(Path(path).stem, kind, ingredients, str(path)), tuple(steps), dish)


def motion_jaccard(a: Iterable[str], b: Iterable[str]) -> float:
    """Jaccard similarity of two multisets of motions: shared counts over combined counts."""
    first, second = Counter(a), Counter(b)
    union = sum((first | second).values())
    return sum((first & second).values()) / union if union else 1.0


def motion_ceiling(true_motions: Iterable[str], others: Iterable[Iterable[str]]) -> float:
    """The best motion-multiset Jaccard any one of ``others`` (whole trees' motions) reaches with
    ``true_motions``, chosen knowing the true tree: what adapting a single other recipe could reach
    at most, were its motions kept as they are."""
    truth = list(true_motions)
    return max((motion_jaccard(other, truth) for other in others), default=0.0)


def ingredient_recall(ingredients: Iterable[str], objects: Iterable[FoonObject], not_food: Collection[str]) -> float:
    """The share of ``ingredients`` (labels) that are food of ``objects`` under their own label."""
    wanted = set(ingredients)
    return len(wanted & foods(objects, not_food)) / len(wanted) if wanted else 1.0


def covered_share(adaptation: Adaptation) -> float:
    """The share of the recipe's named ingredients that appear in the tree under their own label,
    a justified substitute or what the cook brings (the adapter's mapping, checked on the steps)."""
    wanted = [m for m in adaptation.mappings if m.how not in LEFT_OUT]
    return sum(appears(m, adaptation.steps) for m in wanted) / len(wanted) if wanted else 1.0
