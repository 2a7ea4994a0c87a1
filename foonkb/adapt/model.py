"""What an adaptation is, shared by both designs of the adapt stage (the edit design of
:mod:`foonkb.adapt.adapt`, the composed one of :mod:`foonkb.adapt.compose`) and by the cook's measures
(:mod:`foonkb.adapt.measures`): the records (:class:`Transfer`, :class:`DishChoice`,
:class:`Mapping`, :class:`AdaptedStep`, :class:`Adaptation` with its verdict and renderings, and
:class:`Work`, one recipe on its way through :meth:`foonkb.adapt.adapt.Adapter.adapt_many`), the ways an
ingredient is had (``IN_TREE``, ``SUBSTITUTE``, ``ADDED``, ``MISSING``, ...), the cook's vocabulary
of rules/cook_term.facts (:func:`cook_terms`, :func:`cook_states`, :func:`motion_words`,
:func:`places`, :func:`mixes`, :func:`in_shell`) and the pure helpers that read a tree (the dish's
line, what the dish holds, a step's vessel, pruning). It imports no other adapt module.
"""

from __future__ import annotations

import functools
import json
from collections import Counter
from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import duckdb

from foonkb.foon.model import FoonObject, ObjectKey, TreeStep
from foonkb.foon.writers import node_json, unit_lines
from foonkb.loader.recipes import Ingredient, Recipe
from foonkb.plan.planner import Planner, Step
from foonkb.plan.replay import Kitchen, Replay
from foonkb.plan.strategies import LEVELS

# How a recipe ingredient is had in the adapted tree.
IN_TREE = "in tree"  # the dish's tree has it in the listed state
SUBSTITUTE = "substitute"  # the tree has it under another label, or in another state (named)
ADDED = "added"  # a FOON object for it was added to the dish, with the steps that make it
MISSING = "missing"  # nothing the kitchen can reach stands for it
NOT_AN_INGREDIENT = "utensil"  # a utensil listed among the ingredients: not adapted
UNNAMED = "unnamed"  # listed with an empty label (Recipe1M has three): nothing to look for
LEFT_OUT = (NOT_AN_INGREDIENT, UNNAMED)  # listed, but not ingredients coverage can ask for
BROUGHT = "brought by the cook"  # the form of an ingredient the kitchen cannot have (foonkb.adapt.analogy)
# Label matches that find the ingredient under its own name (queries/adapt/setup.sql), not a
# substitute: the same text, its plural, object and state read as one label (fish, sauce: fish
# sauce), a fixed mapping of the knowledge base's ingredient_mapping, or one food by the
# hand-listed pairs of rules/cook_term.facts (same food: green onion, scallion).
OWN_NAME = ("exact", "plural", "compound", "fixed", "same")
# A label of the ingredient's own name and a form word (cocoa powder for cocoa; kinship.sql): a
# substitute, still preferred to the reference tree's food of another kind.
NAMED = "named"


# ---- what an adaptation is -----------------------------------------------------------------------


@dataclass(frozen=True)
class Transfer:
    """How the FOON's units move a food, in given states, into a container unchanged (``queries/adapt/transfers.sql``)."""

    motion: str  # the motion most of them use
    units: int  # how many units use it
    unit_id: int  # the lowest of them, named as the step's source
    destination: str  # where that unit puts it


@dataclass(frozen=True)
class DishChoice:
    """The reference dish and why: the recipe ingredients its ingredients match, and how."""

    object_id: int
    dish: FoonObject
    matched: int
    matches: tuple[dict[str, Any], ...]  # {ingredient, dish_ingredient, kind, score}
    reachable: bool
    candidates: int  # dishes of the type that were scored
    other_type: bool = False  # none of the type's dishes can be made: the best of any type
    title_match: str | None = None  # how the recipe's title names the dish (exact, plural, word), None: it does not
    # The better-ranked dishes refused as references, each "label (object N): why" (rules/cook_term.facts'
    # vessel classes, queries/adapt/reference_refusals.sql).
    refused: tuple[str, ...] = ()


@dataclass(frozen=True)
class Mapping:
    """How one recipe ingredient is had in the adapted tree."""

    ingredient: Ingredient
    how: str  # IN_TREE, SUBSTITUTE, ADDED, MISSING, NOT_AN_INGREDIENT
    object: FoonObject | None  # the object that stands for it (None: missing, or a utensil)
    match: str | None  # label match: exact, plural, word, similar, or 'fixed' (ingredient_mapping)
    score: float | None  # Jaro-Winkler similarity of the labels
    state_listed: bool  # the object is in the listed state
    note: str = ""
    reason: str = ""  # why a substitute is one: WordNet's kinship (queries/adapt/kinship.sql)
    form: str = ""  # for an added object: 'kitchen', or 'made in N steps' (its preparation)
    named: str = ""  # the label that stands for it, when the object only holds it (a dressing of {oil})

    @property
    def standing_label(self) -> str | None:
        """The label that stands for the ingredient: the object's, or the one inside it."""
        return self.named or (self.object.label if self.object is not None else None)

    def describe(self) -> str:
        listed = self.ingredient.object + (f" ({self.ingredient.state})" if self.ingredient.state else "")
        listed = listed if self.ingredient.object else f"(no label){listed}"
        if self.object is None:
            return f"{listed}: {self.how}" + (f": {self.note}" if self.note else "")
        how = f"{self.how}, {BROUGHT}" if self.match == "brought" else f"{self.how}, {self.match} label"
        how += "" if self.state_listed else ", another state"
        notes = "; ".join(x for x in (self.note, self.reason) if x)
        return f"{listed}: {how}: {self.object.describe()}" + (f" ({notes})" if notes else "")


@dataclass(frozen=True)
class AdaptedStep(TreeStep):
    """One step of an adapted tree (a :class:`TreeStep`): a FOON unit, unchanged or with its objects rewritten."""

    unit_id: int  # the FOON unit it is, or was adapted from
    change: str  # 'unchanged', 'adapted', or 'added' (a FOON unit brought in for an ingredient)
    changes: tuple[str, ...] = ()  # what was changed, for 'adapted'
    prepares: str = ""  # the label of the food this added step prepares before it enters (an egg cracked)
    enters: str = ""  # the label of the listed ingredient this step puts onto the dish's line (--design skeleton)
    takes: tuple[str, ...] = ()  # listed ingredients in the dish's vessel already that this step takes in (water in the pot)


@dataclass(frozen=True)
class Adaptation:
    """A recipe's adapted tree, the dish it came from, the mapping of its ingredients, the verdict."""

    recipe: Recipe
    strategy: str
    dish: DishChoice | None
    reference_steps: int  # steps of the dish's tree before adaptation
    steps: tuple[AdaptedStep, ...]
    goal: FoonObject | None  # the adapted dish
    mappings: tuple[Mapping, ...]
    dropped: tuple[str, ...]  # dish ingredients the recipe does not list, dropped
    replay: Replay | None
    problem: str = ""  # why there is no tree, when there is none
    kept: tuple[str, ...] = ()  # dish ingredients the recipe does not list, kept: the tree needs them
    level: int = 1  # FOON's level of detail the ingredients must be matched at to cover (adapt --level)
    brought: tuple[FoonObject, ...] = ()  # listed ingredients the cook brings: the tree assumes the kitchen and these
    kitchen: Kitchen | None = field(default=None, repr=False, compare=False)  # the knowledge base's (for the view)
    # The knowledge base's object_id of each node the knowledge base holds, by key (Planner.ids_of);
    # a new object (an ingredient renamed into a step, an adapted dish) has none: null in the JSON.
    object_ids: dict[ObjectKey, int] = field(default_factory=dict, repr=False, compare=False)
    # Labels standing for listed ingredients that never reach the dish (adapt.dish_holds): the tree does not cover.
    unreached: tuple[str, ...] = ()
    design: str = "edit"  # how the tree was made: the reference's tree edited forward, or composed (foonkb.adapt.compose)
    skeleton: tuple[dict[str, Any], ...] = ()  # composed: the vessel line's steps (combine, heat), and where each came from
    pantry: tuple[str, ...] = ()  # composed: the pantry food (rules/cook_term.facts) the tree uses

    def nodes(self) -> Iterable[FoonObject]:
        """Every object the JSON shows: the dish, the goal, what stands for each ingredient, what
        the cook brings, and each step's inputs and outputs."""
        if self.dish is not None:
            yield self.dish.dish
        if self.goal is not None:
            yield self.goal
        yield from (m.object for m in self.mappings if m.object is not None)
        yield from self.brought
        for step in self.steps:
            yield from step.inputs
            yield from step.outputs

    def _node(self, obj: FoonObject) -> dict[str, object]:
        return node_json(obj, self.object_ids.get(obj.key))

    @property
    def replays(self) -> bool:
        """The steps run in order from the kitchen and end with the adapted dish."""
        return self.replay is not None and self.replay.ok and bool(self.steps)

    @property
    def missing(self) -> list[Mapping]:
        return [m for m in self.mappings if m.how == MISSING]

    @property
    def covers(self) -> bool:
        """Every listed ingredient appears in the tree, matched at the level of detail asked
        (``level``; at 1, in the listed state or as a named substitute): an ingredient listed
        without a name cannot be shown to appear, so such a recipe does not cover."""
        return self.detail >= self.level

    @property
    def detail(self) -> int:
        """FOON's most detailed level at which every listed ingredient appears in the tree (0: not
        at any): 1 by its label or a justified substitute, in some state; 2 in the listed state
        too; 3 as itself (its own label, or brought by the cook), in the listed state, an object
        of its own rather than only inside another. An ingredient that never reaches the dish
        (``unreached``) covers at no level."""
        if (
            self.replay is None
            or self.missing
            or any(m.how == UNNAMED for m in self.mappings)
            or not all(appears(m, self.steps) for m in self.mappings)
            or self.unreached
        ):
            return 0
        wanted = [m for m in self.mappings if m.how not in LEFT_OUT]
        if not all(m.state_listed for m in wanted):
            return 1
        if not all(m.match in OWN_NAME + ("brought",) and not m.named for m in wanted):
            return 2
        return 3

    @property
    def covers_as_listed(self) -> bool:
        """Every listed ingredient appears under its own label (or plural) in the listed state."""
        return self.covers and all(
            m.how in LEFT_OUT or (m.state_listed and m.match in OWN_NAME)
            for m in self.mappings
        )


    @property
    def verdict(self) -> str:
        if not self.steps:
            return "no tree"
        if self.covers:
            coverage = f"covers at level {self.detail} ({LEVELS[self.detail]})"
        else:
            coverage = "does not cover" + (f" at level {self.level} (covers at level {self.detail})" if self.detail else "")
        return ", ".join(
            ["replays" if self.replays else "does not replay", coverage]
            + ([f"missing {len(self.missing)}"] if self.missing else [])
            + ([f"not reaching the dish: {', '.join(self.unreached)}"] if self.unreached else [])
        )

    # ---- output -------------------------------------------------------------------------

    def header_lines(self) -> list[str]:
        """What the adaptation is: recipe, reference dish, each ingredient's mapping, what was
        dropped or kept, what the cook brings, the verdict (the FOON file's # header)."""
        lines = [f"recipe {self.recipe.id} ({self.recipe.type}), adapted by foonkb ({self.strategy})"]
        if self.dish is not None:
            named = (f"; the title {self.recipe.title!r} names "
                     f"{'its category' if self.dish.title_match == 'dish type' else 'it'} ({self.dish.title_match})"
                     if self.recipe.title and self.dish.title_match else "")
            lines.append(f"reference dish: {self.dish.dish.describe()} (object {self.dish.object_id}{named})")
            lines.extend(f"refused as the reference: {why}" for why in self.dish.refused)
            if self.dish.other_type:
                lines.append(f"(the kitchen can make no dish of type {self.recipe.type}: the dish of any type matching the most ingredients)")
        if self.goal is not None:
            lines.append(f"adapted dish: {self.goal.describe()}")
        lines.extend(f"ingredient {m.describe()}" for m in self.mappings)
        if self.dropped:
            lines.append(f"dropped (not in the recipe): {', '.join(self.dropped)}")
        if self.kept:
            lines.append(f"kept though not in the recipe (the tree does not replay without): {', '.join(self.kept)}")
        if self.brought:
            lines.append(
                "the cook brings (listed, and not to be had from the kitchen): "
                + ", ".join(o.describe() for o in self.brought)
            )
            lines.append("the tree assumes the knowledge base's kitchen and what the cook brings")
        if self.skeleton:
            lines.append("composed on a dish skeleton (--design skeleton): " + "; ".join(
                f"step {x['step']} {x['role']}, {x['motion']} in [{x['vessel']}] ({x['from']})" for x in self.skeleton
            ))
        if self.pantry:
            lines.append(f"pantry food in the tree (rules/cook_term.facts): {', '.join(self.pantry)}")
        lines.append(f"verdict: {self.verdict}" + (f" ({self.problem})" if self.problem else ""))
        return lines

    def text(self) -> str:
        """The adapted tree as a FOON file (``load --append`` reads it), explained in # comments."""
        lines = [f"# {line}" for line in self.header_lines()]
        lines.append("//")
        for step in self.steps:
            mark = f"unit {step.unit_id}, {step.change}" + (f": {'; '.join(step.changes)}" if step.changes else "")
            lines.append(f"# {mark}")
            lines.extend(unit_lines(step.inputs, step.motion, step.outputs))
        return "\n".join(lines) + "\n"

    def written(self, output_format: str) -> str:
        """The file ``foonkb adapt`` writes: ``foon`` (:meth:`text`), ``json`` (:meth:`to_json`)
        or ``html`` (:meth:`html_text`)."""
        if output_format == "html":
            return self.html_text()
        return self.text() if output_format == "foon" else json.dumps(self.to_json(), indent=2, ensure_ascii=False) + "\n"

    def html_text(self) -> str:
        """The adapted tree as an interactive page (:mod:`foonkb.render.view`): adapted and added steps
        marked, with what was changed; what the cook brings told apart from the kitchen's."""
        from foonkb.render.view import ViewStep, tree_page

        steps = [ViewStep(s.unit_id, s.motion, s.inputs, s.outputs, change=s.change, changes=s.changes) for s in self.steps]
        title = f"recipe {self.recipe.id} ({self.recipe.type}) [{self.strategy}]"
        return tree_page(title, self.header_lines(), steps, self.goal, self.kitchen, self.brought, name=self.strategy)

    def to_json(self) -> dict[str, Any]:
        failure = self.replay.failure if self.replay is not None else None
        return {
            "recipe": self.recipe.id,
            "type": self.recipe.type,
            "title": self.recipe.title,
            "path": self.recipe.path,
            "strategy": self.strategy,
            "dish": None
            if self.dish is None
            else {
                "object_id": self.dish.object_id,
                "object": self._node(self.dish.dish),
                "matched": self.dish.matched,
                "matches": list(self.dish.matches),
                "reachable": self.dish.reachable,
                "candidates": self.dish.candidates,
                "other_type": self.dish.other_type,
                "title_match": self.dish.title_match,
                "refused": list(self.dish.refused),
            },
            "goal": None if self.goal is None else self._node(self.goal),
            "ingredients": [
                {
                    "object": m.ingredient.object,
                    "state": m.ingredient.state,
                    "how": m.how,
                    "match": m.match,
                    "score": m.score,
                    "state_listed": m.state_listed,
                    "stands_for_it": None if m.object is None else self._node(m.object),
                    "note": m.note,
                    "reason": m.reason,
                    "form": m.form,
                    # The steps (1-based) that prepare it before it enters: the egg cracked.
                    "preparation": [n for n, s in enumerate(self.steps, 1) if s.prepares and s.prepares == m.standing_label],
                    # The step (1-based) that puts it onto the dish's line (composed trees; null otherwise).
                    "entry": next((n for n, s in enumerate(self.steps, 1)
                                   if m.standing_label and m.standing_label in (s.enters, *s.takes)), None),
                }
                for m in self.mappings
            ],
            "dropped": list(self.dropped),
            "kept": list(self.kept),
            "brought": [self._node(o) for o in self.brought],
            "reference_steps": self.reference_steps,
            "steps": [
                {
                    "unit_id": s.unit_id,
                    "change": s.change,
                    "changes": list(s.changes),
                    "input_nodes": [self._node(o) for o in s.inputs],
                    "motion_node": s.motion,
                    "output_nodes": [self._node(o) for o in s.outputs],
                }
                for s in self.steps
            ],
            "verdict": {
                "replays": self.replays,
                "covers": self.covers,
                "covers_as_listed": self.covers_as_listed,
                "level": self.detail,
                "level_asked": self.level,
                "missing": [m.ingredient.object + (f" ({m.ingredient.state})" if m.ingredient.state else "") for m in self.missing],
                "not_reaching_the_dish": list(self.unreached),
                "first_failing_step": None if failure is None else failure.step,
            },
            "problem": self.problem,
            "design": self.design,
            "skeleton": list(self.skeleton),
            "pantry": list(self.pantry),
        }

@dataclass
class Work:
    """One recipe on its way through :meth:`Adapter.adapt_many`."""

    recipe: Recipe
    wanted: list[Ingredient]  # named ingredients that are not utensils
    named: dict[int, tuple[str, str | None]]  # id(ingredient) -> (label, state) after ingredient_mapping
    dish: DishChoice | None = None
    tree_objects: list[FoonObject] = field(default_factory=list)  # the dish's tree's, utensils left out
    in_tree: dict[str, tuple[str, str, float, str]] = field(default_factory=dict)  # known, kind, score, reason
    lacking: list[tuple[Ingredient, str, str | None]] = field(default_factory=list)
    # id(ingredient) -> the tree's object of another kind that stands in if the ingredient itself
    # cannot be had (from the kitchen or made in at most max_added_steps steps).
    fallback: dict[int, Mapping] = field(default_factory=dict)
    mappings: list[Mapping] = field(default_factory=list)



@functools.cache
def cook_terms() -> tuple[tuple[str, str, str], ...]:
    """The hand-listed kitchen knowledge of rules/cook_term.facts: (kind, term, class) rows
    (rules/cook.dl says what each kind means)."""
    from foonkb.runtime.resources import rules_dir

    text = rules_dir().joinpath("cook_term.facts").read_text(encoding="utf-8")
    return tuple(tuple(line.split("\t")) for line in text.splitlines() if line.strip())  # type: ignore[misc]


def cook_states(kind: str) -> set[str]:
    """The states of one class of rules/cook_term.facts (cut, reduced, cooked, intact)."""
    return {t for k, t, c in cook_terms() if k == "state" and c == kind}


def in_shell(obj: FoonObject) -> bool:
    """Whether ``obj`` is food in its shell, still whole (an uncracked egg): a food of the role
    ``in shell`` by its label or last word, in an ``intact`` state (rules/cook_term.facts)."""
    terms = cook_terms()
    shelled = {t for kind, t, c in terms if kind == "food" and c == "in shell"}
    intact = {t for kind, t, c in terms if kind == "state" and c == "intact"}
    words = obj.label.split()
    return bool(words) and (obj.label in shelled or words[-1] in shelled) and bool(intact & set(obj.states))


def reaching_labels(mappings: Iterable[Mapping], steps: Sequence[AdaptedStep], goal: FoonObject, not_food: Collection[str]) -> set[str]:
    """The labels standing for listed ingredients that the dish holds (:func:`dish_holds`)."""
    holds = dish_holds(steps, goal, not_food)
    return {label for m in mappings if (label := m.standing_label) is not None and label in holds}


def foods(objects: Iterable[FoonObject], not_food: Collection[str]) -> set[str]:
    """The food names among ``objects``: their labels and ingredient names that are no utensil."""
    found = set()
    for obj in objects:
        if obj.label not in not_food:
            found.add(obj.label)
        found.update(name for name in obj.ingredients if name not in not_food)
    return found


def passes_food_through(inputs: Sequence[FoonObject], outputs: Sequence[FoonObject], not_food: Collection[str]) -> bool:
    """Whether a step does nothing to food: every food it gives back, it took in as it is (an
    empty bowl poured into an empty processor, a pot poured from into an empty spoon)."""
    taken = {i.key for i in inputs}
    return all(o.key in taken for o in outputs if foods([o], not_food))


def appears(mapping: Mapping, steps: Sequence[AdaptedStep]) -> bool:
    """Whether what stands for a listed ingredient is in some step (its label, at least its states)."""
    if mapping.how in LEFT_OUT:
        return True
    wanted = mapping.object
    if wanted is None:
        return False
    return any(
        obj.label == wanted.label and set(wanted.states) <= set(obj.states)
        for step in steps
        for obj in step.inputs + step.outputs
    )

@functools.cache
def motion_words(motion_class: str) -> frozenset[str]:
    """The words of motions of one class of rules/cook_term.facts (heating, mixing, cutting,
    transfer, cracking): a motion is of the class when a word of it is (rules/cook.dl's motion_class)."""
    return frozenset(t for kind, t, c in cook_terms() if kind == "motion" and c == motion_class)


@functools.cache
def places(place_class: str) -> frozenset[str]:
    """The containers of one class of rules/cook_term.facts: ``vessel`` (bowl, pot, pan) or
    ``non-vessel`` (the stove: the pot on it is meant)."""
    return frozenset(t for kind, t, c in cook_terms() if kind == "place" and c == place_class)


def mixes(motion: str) -> bool:
    """Whether a motion puts ingredients together: a word of it is a ``mixing`` motion of
    rules/cook_term.facts (cook and stir, pour and mix). An added ingredient goes into the last step
    on the dish's line whose motion mixes (the reference method's choice, ``mix``, widened to its
    synonyms in the FOON); on a line with none, into its first step, never into the last one (milk
    poured on at ``slice``)."""
    return bool(set(motion.split()) & motion_words("mixing"))


def _carries(output: FoonObject, given: FoonObject, utensils: frozenset[str]) -> bool:
    """Whether a step's output carries one of its inputs on: holds all of its ingredients (a
    mixture poured on), or is the same non-utensil thing in another state (batter, then baked batter)."""
    if given.ingredients:
        return _holds_all(output.ingredients, given.ingredients)
    return given.label == output.label and given.label not in utensils and not given.is_bare_tool


def carried_inputs(output: FoonObject, inputs: Sequence[FoonObject], utensils: frozenset[str]) -> list[FoonObject]:
    """The inputs a step's output carries on (:func:`_carries`); when it carries none, the food
    inputs in the vessel it is in: what it was made from there (cake batter in the baking tray,
    baked into apple cake in the baking tray: the cake holds the egg mixture's butter and sugar,
    not the egg mixture, so it holds not all the batter's ingredients)."""
    carried = [given for given in inputs if _carries(output, given, utensils)]
    if carried or output.container is None or output.label in utensils:
        return carried
    return [
        given
        for given in inputs
        if given.container == output.container and given.label not in utensils and not given.is_bare_tool
        and (given.ingredients or given.states)
    ]


@functools.lru_cache(maxsize=65536)
def _holds_all(held: tuple[str, ...], wanted: tuple[str, ...]) -> bool:
    """Whether the multiset ``held`` contains the multiset ``wanted`` (asked again and again by
    every rewrite of a recipe: cached)."""
    return not Counter(wanted) - Counter(held)


def dish_line(steps: Sequence[Step], goal: FoonObject, utensils: frozenset[str]) -> tuple[set[ObjectKey], list[int]]:
    """The objects that end up in the dish and the steps that make them (indexes), back from the goal."""
    carriers = {goal.key}
    on_line = []
    for index in range(len(steps) - 1, -1, -1):
        step = steps[index]
        for output in step.outputs:
            if output.key in carriers:
                on_line.append(index)
                carriers.update(i.key for i in carried_inputs(output, step.inputs, utensils))
    return carriers, sorted(set(on_line))


def dish_holds(steps: Sequence[AdaptedStep], goal: FoonObject, not_food: Collection[str]) -> set[str]:
    """The food names the dish holds, end to end: its label and ingredient lists, followed through
    the ingredient lists of what the tree makes, through what a food becomes at a step taking one
    food in and giving one out (an egg cracked into "egg white and yolk"), through a mixture a
    step takes in whose every ingredient one of its outputs holds (a broth of chicken broth and
    flour stirred into the soup), and through the two
    names a step gives one food in a vessel (``bowl containing {egg white and yolk}`` beside
    ``egg (cracked) in [bowl]``). As ``in_dish`` of rules/cook.dl, which the bench measures by."""
    made: dict[str, set[str]] = {}
    links: dict[str, set[str]] = {}  # name -> the labels it is the same food as, earlier
    for step in steps:
        for out in step.outputs:
            made.setdefault(out.label, set()).update(out.ingredients)
        food_in = [o for o in step.inputs if o.label not in not_food]
        food_out = [o for o in step.outputs if o.label not in not_food]
        if len(food_in) == 1 and len(food_out) == 1 and food_in[0].label != food_out[0].label:
            links.setdefault(food_out[0].label, set()).add(food_in[0].label)
        for given in step.inputs:  # a mixture poured in: an output holds all it holds
            if given.ingredients and given.label not in not_food:
                for out in step.outputs:
                    if out.label != given.label and set(given.ingredients) <= set(out.ingredients):
                        links.setdefault(out.label, set()).add(given.label)
        for held in step.outputs:
            if held.label in not_food and len(set(held.ingredients)) == 1:
                inside = [o for o in food_out if o.container == held.label]
                if len(inside) == 1 and inside[0].label != held.ingredients[0]:
                    links.setdefault(held.ingredients[0], set()).add(inside[0].label)
    holds = {goal.label, *goal.ingredients}
    todo = list(holds)
    while todo:
        name = todo.pop()
        for found in made.get(name, set()) | links.get(name, set()):
            if found not in holds:
                holds.add(found)
                todo.append(found)
    return holds


def vessel_of(obj: FoonObject, not_food: Collection[str]) -> str | None:
    """The vessel ``obj`` holds its food in: itself when it is a vessel holding food (a pot
    containing the soup, itself on the stove), else the container it is in."""
    return obj.label if obj.ingredients and obj.label in not_food else obj.container



def prune(
    steps: list[AdaptedStep], goal: FoonObject, emptied: Collection[int] = frozenset(), kitchen: Collection[ObjectKey] = frozenset()
) -> tuple[AdaptedStep, ...]:
    """Keep each step once (a repeat makes nothing new), and only the steps that make something a
    later kept step takes in, or the dish; a step in ``emptied`` (by id: the drops left it doing
    nothing to food) only for something of that it does not pass through and the kitchen lacks."""
    seen: set[tuple[str, frozenset[ObjectKey], frozenset[ObjectKey]]] = set()
    once = []
    for step in steps:
        key = (step.motion, frozenset(o.key for o in step.inputs), frozenset(o.key for o in step.outputs))
        if key not in seen:
            seen.add(key)
            once.append(step)
    needed = {goal.key}
    kept = []
    for step in reversed(once):
        wanted = [o for o in step.outputs if o.key in needed]
        if id(step) in emptied:  # what it passes through, or the kitchen has, is no reason to keep it
            taken = {i.key for i in step.inputs}
            wanted = [o for o in wanted if o.key not in kitchen and o.key not in taken]
        if wanted:
            kept.append(step)
            needed.update(o.key for o in step.inputs)
    return tuple(reversed(kept))


class AdapterLike(Protocol):
    """What the composed design (:mod:`foonkb.adapt.compose`) asks of :class:`foonkb.adapt.adapt.Adapter`,
    typed here so that compose need not import the orchestrator that imports it."""

    con: duckdb.DuckDBPyConnection
    planner: Planner
    kitchen: Kitchen
    not_food: frozenset[str]

    def preparing(
        self, wanted: Sequence[tuple[str, tuple[str, ...]]], motion_class: str
    ) -> dict[tuple[str, tuple[str, ...]], list[tuple[Step, FoonObject]]]: ...
