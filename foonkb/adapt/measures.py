"""A cook's measures of adapted task trees (issue 44, item 7): rules/cook.dl over the trees.

Replay proves a tree runs; these say whether a cook would serve what it makes. Each tree of an
:class:`foonkb.adapt.model.Adaptation` becomes facts (its steps, their objects, the recipe's listed
ingredients and what stands for each), and ``rules/cook.dl``, evaluated by the embedded Datalog
engine, derives the defects from the hand-listed classes of ``rules/cook_term.facts`` (motion
classes, food roles, cut and cooked states, vessels and non-vessels, the pantry):

* **raw food served**: must-cook food (raw meat or fish, egg, uncooked rice, noodle or lentil,
  flour, raising agents, raw potato) enters after the tree's last heating step, or the dish type
  must be cooked (soup, bread, cake, noodle, rice, omelette) and no step heats food;
* **cut ingredients arriving whole**: an ingredient listed cut (chopped, sliced, ...) goes into a
  mixture in no cut state; one no knife cuts (a liquid, a powder, a food poured: water chopped,
  oil halved) is a listing error, counted apart (``uncut_listed``);
* **uncracked eggs**: an egg in its shell (whole, uncracked) goes into a mixture;
* **unlisted food**: food that enters the tree or is named in its objects, neither listed, nor
  what stands for a listed one (a justified substitute, what the cook brings), nor the pantry;
* **listed ingredients not reaching the dish**: what stands for one is neither the dish nor in
  its ingredient lists, followed through the ingredient lists of what the tree makes;
* **food on a non-vessel**: a step puts food on the stove itself;
* **rejected substitutes**: a substitute ``rejected_substitute`` of rules/cook.dl rejects (a nut
  for another nut, sweet for savoury, a sweet food in a savoury dish, a sense the dish type does
  not fit, ground for cut), by the classes of rules/cook_term.facts; ``foonkb adapt`` refuses the
  same candidates (:func:`substitute_rejections`), so its trees should have none;
* **substitutes** by pair (listed, standing in), and **replay**, from the adapter's verdict.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Sequence
from collections.abc import Mapping as Mapping_
from dataclasses import dataclass

import duckdb

from foonkb.adapt.model import (
    IN_TREE,
    LEFT_OUT,
    MISSING,
    SUBSTITUTE,
    Adaptation,
    AdaptedStep,
    Mapping,
    cook_terms,
)
from foonkb.datalog import Evaluator, compile_file
from foonkb.foon.model import FoonObject, ObjectKey, UnitOccurrence
from foonkb.loader.recipes import Recipe
from foonkb.runtime.resources import rules_dir

RULES_FILE = "cook.dl"


@dataclass(frozen=True)
class CookMeasures:
    """What a cook finds wrong with one adapted tree (empty tuples: nothing)."""

    recipe: str
    type: str
    raw_entries: tuple[tuple[int, str], ...]  # (step, label): must-cook food entering after the last heat
    no_heat: bool  # the dish type must be cooked, and no step heats food
    whole: tuple[tuple[int, str], ...]  # (step, label): listed cut, into a mixture in no cut state
    uncracked: tuple[tuple[int, str], ...]  # (step, label): an egg in its shell into a mixture
    unlisted: tuple[str, ...]  # food the recipe does not account for
    not_reaching: tuple[str, ...]  # labels standing for listed ingredients that never reach the dish
    non_vessel: tuple[tuple[int, str, str], ...]  # (step, label, container): food on the stove
    substitutes: tuple[tuple[str, str, str], ...]  # (listed, standing in, reason)
    replays: bool
    steps: int
    rejected: tuple[tuple[str, str, str], ...] = ()  # (listed, standing in, why): substitutes a cook rejects
    # Labels standing for ingredients listed cut that no knife cuts (water chopped, oil halved),
    # or that go in poured or as a powder: a listing error, left out of ``whole``.
    uncut_listed: tuple[str, ...] = ()

    @property
    def raw_served(self) -> bool:
        return bool(self.raw_entries) or self.no_heat


def as_adaptation(recipe: Recipe, steps: Sequence[UnitOccurrence], goal: FoonObject) -> Adaptation:
    """A tree written by hand (a lab recipe's true tree) as an adaptation the measures read: its
    steps unchanged, each listed ingredient standing for itself."""
    mappings = tuple(Mapping(i, IN_TREE, FoonObject(i.object), "exact", None, True) for i in recipe.ingredients)
    adapted = tuple(AdaptedStep(0, s.motion, tuple(s.inputs), tuple(s.outputs), "unchanged") for s in steps)
    return Adaptation(recipe, "as written", None, len(adapted), adapted, goal, mappings, (), None)


def _is_substitute(m: Mapping) -> bool:
    """Whether a mapping is a substitute of another label (what the measures call a substitute)."""
    return m.how == SUBSTITUTE and m.object is not None and m.standing_label is not None and m.standing_label != m.ingredient.object


def _words(text: str) -> list[str]:
    return text.split()


Senses = Mapping_[tuple[str, str], Collection[str]]


def _evaluate(relations: dict[str, list[tuple]], texts: set[str], not_food: Collection[str],  # type: ignore[type-arg]
              con: duckdb.DuckDBPyConnection | None, wanted: Sequence[str]) -> dict[str, list[tuple]]:  # type: ignore[type-arg]
    """rules/cook.dl on the embedded engine over ``relations`` (with cook_term, word, head and
    not_food), in ``con``'s session as temporary tables, else in a connection of its own; the rows
    of each relation of ``wanted``."""
    own = con is None
    con = duckdb.connect() if con is None else con
    try:
        evaluator = Evaluator(compile_file(str(rules_dir().joinpath(RULES_FILE))), con=con)
        for relation, rows in (
            ("cook_term", list(cook_terms())),
            ("word", [(x, w) for x in sorted(texts) for w in _words(x)]),
            ("head", [(x, _words(x)[-1]) for x in sorted(texts) if _words(x)]),
            ("not_food", [(label,) for label in sorted(not_food)]),
            *relations.items(),
        ):
            if rows:
                evaluator.load_rows(relation, rows)
        evaluator.run()
        found = {name: evaluator.rows(name) for name in wanted}
        evaluator.drop()
    finally:
        if own:
            con.close()
    return found


def title_words(title: str | None) -> list[str]:
    """The words of a recipe's title, lower case, each also without a plural ending (pancakes:
    pancake): what rules/cook.dl's ``title_word`` reads, so the dish's named ingredient is known."""
    found: list[str] = []
    for w in re.findall(r"[a-z]+", (title or "").lower()):
        found.append(w)
        if w.endswith(("ches", "shes", "xes", "sses", "oes")):
            found.append(w[:-2])  # tomatoes, peaches
        elif w.endswith("s") and not w.endswith("ss") and len(w) > 3:
            found.append(w[:-1])  # pancakes, noodles
    return list(dict.fromkeys(found))


def substitute_rejections(
    candidates: Sequence[tuple[str, str, str | None, str, Sequence[str], Collection[str]]
                         | tuple[str, str, str | None, str, Sequence[str], Collection[str], str | None, str | None]],
    con: duckdb.DuckDBPyConnection | None = None,
) -> dict[int, tuple[str, ...]]:
    """Which candidate substitutes a cook rejects, by rules/cook.dl's ``rejected_substitute``:
    each candidate (dish type, listed label, listed state, standing label, its states, the senses
    of queries/adapt/substitute_senses.sql it is kin by, and optionally which way the two are kin,
    queries/adapt/substitute_kin.sql, and the recipe's title) by its index, with why."""
    relations: dict[str, list[tuple]] = {  # type: ignore[type-arg]
        "tree": [], "substitute": [], "standing_state": [], "substitute_sense": [], "substitute_kin": [], "title_word": []}
    texts: set[str] = set()
    for t, (kind, listed, state, standing, states, senses, *rest) in enumerate(candidates):
        how, title = (rest + [None, None])[:2]
        relations["tree"].append((t, kind))
        relations["substitute"].append((t, 0, listed, state or "", standing))
        relations["standing_state"].extend((t, 0, st) for st in states)
        relations["substitute_sense"].extend((t, 0, sense) for sense in senses)
        if how:
            relations["substitute_kin"].append((t, 0, how))
        relations["title_word"].extend((t, w) for w in title_words(title))
        texts.update((listed, standing))
    if not candidates:
        return {}
    found: dict[int, list[str]] = {}
    for t, _, _, _, why in _evaluate(relations, texts, (), con, ["rejected_substitute"])["rejected_substitute"]:
        found.setdefault(t, []).append(why)
    return {t: tuple(whys) for t, whys in found.items()}


def clone_sources(
    foods: Collection[str], cut_units: Sequence[tuple[str, int, str, str]], kinds: Sequence[tuple[str, str, int]],
    con: duckdb.DuckDBPyConnection | None = None,
) -> dict[tuple[str, str], list[tuple[int, str, str, int]]]:
    """Which of the FOON's cutting units (cut, unit id, the food it cuts, its motion) may be cloned
    to cut each of ``foods``, by rules/cook.dl's ``clone_source``, over the WordNet food kinds
    (label, kind, steps: queries/adapt/food_kinds.sql): by (food, cut), each (unit id, the food it
    cuts, the kind they share, distance), the nearest kind first, then in ``cut_units``' order."""
    if not foods or not cut_units:
        return {}
    relations = {"clone_food": [(f,) for f in sorted(foods)], "cut_unit": list(cut_units), "food_kind": list(kinds)}
    order = {(c, u): n for n, (c, u, _, _) in enumerate(cut_units)}
    found: dict[tuple[str, str], list[tuple[int, str, str, int]]] = {}
    texts = {m for _, _, _, m in cut_units} | set(foods) | {s for _, _, s, _ in cut_units}  # words and heads: knifeless
    rows = _evaluate(relations, texts, (), con, ["clone_source"])["clone_source"]
    for f, c, u, source, kind, d in sorted(rows, key=lambda r: (r[5], order[(r[1], r[2])], r[4])):
        best = found.setdefault((f, c), [])
        if all(u != x for x, _, _, _ in best):
            best.append((u, source, kind, d))
    return found


def measure_trees(
    adaptations: Sequence[Adaptation], not_food: Collection[str], con: duckdb.DuckDBPyConnection | None = None,
    senses: Senses | None = None, kinship: Mapping_[tuple[str, str], str] | None = None,
) -> list[CookMeasures]:
    """The cook's measures of each adaptation, by rules/cook.dl on the embedded engine (in
    ``con``'s session as temporary tables, else in a connection of its own). ``senses``: the
    WordNet senses each (listed, standing) substitute is kin by (``Adapter.senses``); ``kinship``:
    which way they are kin (``Adapter.kinship``; without it a substitute matched as a sibling is one)."""
    ids: dict[ObjectKey, int] = {}
    objects, states, ingredients = [], [], []
    trees, steps, inputs, outputs, goals, listed, stands = [], [], [], [], [], [], []
    substitutes, standing_states, substitute_senses, substitute_kin, title_word = [], [], [], [], []
    texts: set[str] = set()

    def object_id(obj) -> int:  # type: ignore[no-untyped-def]
        key = obj.key
        found = ids.get(key)
        if found is None:
            found = ids[key] = len(ids)
            objects.append((found, obj.label, obj.container or ""))
            states.extend((found, s) for s in obj.states)
            ingredients.extend((found, x) for x in obj.ingredients)
            texts.add(obj.label)
            texts.update(obj.ingredients)
        return found

    for t, a in enumerate(adaptations):
        if not a.steps:
            continue
        trees.append((t, a.recipe.type))
        title_word.extend((t, w) for w in title_words(a.recipe.title))
        for s, step in enumerate(a.steps):
            steps.append((t, s, step.motion))
            texts.add(step.motion)
            inputs.extend((t, s, object_id(o)) for o in step.inputs)
            outputs.extend((t, s, object_id(o)) for o in step.outputs)
        if a.goal is not None:
            goals.append((t, object_id(a.goal)))
        for i, m in enumerate(a.mappings):
            if m.how in LEFT_OUT:
                continue
            listed.append((t, i, m.ingredient.object, m.ingredient.state or ""))
            if m.how != MISSING and m.standing_label is not None:
                stands.append((t, i, m.standing_label))
                texts.add(m.standing_label)
            if _is_substitute(m):
                substitutes.append((t, i, m.ingredient.object, m.ingredient.state or "", m.standing_label))
                standing_states.extend((t, i, st) for st in m.object.states)  # type: ignore[union-attr]
                substitute_senses.extend((t, i, sense) for sense in (senses or {}).get((m.ingredient.object, m.standing_label), ()))
                how = (kinship or {}).get((m.ingredient.object, m.standing_label)) or ("sibling" if m.match == "sibling" else None)
                if how:
                    substitute_kin.append((t, i, how))
                texts.add(m.ingredient.object)
    relations = {
        "tree": trees, "step": steps, "step_input": inputs, "step_output": outputs,
        "object": objects, "object_state": states, "object_ingredient": ingredients,
        "goal": goals, "listed": listed, "stands": stands,
        "substitute": substitutes, "standing_state": standing_states, "substitute_sense": substitute_senses,
        "substitute_kin": substitute_kin, "title_word": title_word,
    }
    found = _evaluate(relations, texts, not_food, con, [
        "raw_entry", "no_heat", "whole_into_mixture", "uncracked_into_mixture", "unlisted", "not_reaching", "on_non_vessel",
        "rejected_substitute", "listed_uncut",
    ])
    by_tree: dict[str, dict[int, list[tuple]]] = {name: {} for name in found}  # type: ignore[type-arg]
    for name, rows in found.items():
        for row in rows:
            by_tree[name].setdefault(row[0], []).append(tuple(row[1:]))
    result = []
    for t, a in enumerate(adaptations):
        def of(name: str, t: int = t) -> list[tuple]:  # type: ignore[type-arg]
            return sorted(by_tree[name].get(t, []))

        result.append(CookMeasures(
            a.recipe.id,
            a.recipe.type,
            tuple((s, label) for s, label in of("raw_entry")),
            bool(of("no_heat")),
            tuple(sorted({(s, label) for _, s, label in of("whole_into_mixture")})),
            tuple((s, label) for s, label in of("uncracked_into_mixture")),
            tuple(label for (label,) in of("unlisted")),
            tuple(sorted({label for _, label in of("not_reaching")})),
            tuple((s, label, c) for s, label, c in of("on_non_vessel")),
            tuple((m.ingredient.object, m.standing_label, m.reason) for m in a.mappings if _is_substitute(m)),  # type: ignore[misc]
            a.replays,
            len(a.steps),
            tuple(sorted({(listed, standing, why) for _, listed, standing, why in of("rejected_substitute")})),
            tuple(sorted({label for _, label in of("listed_uncut")})),
        ))
    return result


@dataclass(frozen=True)
class CookSummary:
    """The cook's measures over many trees: how many trees have each defect (and how often)."""

    trees: int
    raw_served: int
    raw_entries: int  # trees with must-cook food entering after the last heat
    no_heat: int  # trees of a must-be-cooked type with no heating step
    whole: int
    whole_ingredients: int  # (tree, label) pairs
    uncracked: int
    unlisted: int
    unlisted_foods: int  # (tree, label) pairs
    not_reaching: int
    not_reaching_ingredients: int
    non_vessel: int
    non_vessel_steps: int
    substituting: int  # trees with a substitute of another label
    substitute_uses: int
    replaying: int
    rejected: int = 0  # trees with a substitute a cook rejects
    rejected_uses: int = 0
    uncut_listed: int = 0  # trees with an ingredient listed cut that no knife cuts (left out of ``whole``)
    uncut_listed_ingredients: int = 0


def summarise(measures: Sequence[CookMeasures]) -> CookSummary:
    """The counts over ``measures`` (:class:`CookSummary`)."""
    return CookSummary(
        len(measures),
        sum(m.raw_served for m in measures),
        sum(bool(m.raw_entries) for m in measures),
        sum(m.no_heat for m in measures),
        sum(bool(m.whole) for m in measures),
        sum(len({label for _, label in m.whole}) for m in measures),
        sum(bool(m.uncracked) for m in measures),
        sum(bool(m.unlisted) for m in measures),
        sum(len(m.unlisted) for m in measures),
        sum(bool(m.not_reaching) for m in measures),
        sum(len(m.not_reaching) for m in measures),
        sum(bool(m.non_vessel) for m in measures),
        sum(len({s for s, _, _ in m.non_vessel}) for m in measures),
        sum(bool(m.substitutes) for m in measures),
        sum(len(m.substitutes) for m in measures),
        sum(m.replays for m in measures),
        sum(bool(m.rejected) for m in measures),
        sum(len({(a, b) for a, b, _ in m.rejected}) for m in measures),
        sum(bool(m.uncut_listed) for m in measures),
        sum(len(m.uncut_listed) for m in measures),
    )


def report_lines(measures: Sequence[CookMeasures], top: int = 12) -> list[str]:
    """What ``bench/adapt_quality.py`` prints of the cook's measures: each count of trees with its
    share, the most frequent labels behind it, and the substitute pairs."""
    from collections import Counter

    s = summarise(measures)

    def share(part: int) -> str:
        return f"{part} of {s.trees} ({100 * part / s.trees:.1f}%)" if s.trees else f"{part}"

    def most(counter: Counter[str]) -> str:
        return ", ".join(f"{label} {count}" for label, count in counter.most_common(top))

    raw = Counter(label for m in measures for label in {label for _, label in m.raw_entries})
    no_heat = Counter(m.type for m in measures if m.no_heat)
    whole = Counter(label for m in measures for label in {label for _, label in m.whole})
    uncut = Counter(label for m in measures for label in m.uncut_listed)
    unlisted = Counter(label for m in measures for label in m.unlisted)
    lost = Counter(label for m in measures for label in m.not_reaching)
    stove = Counter(label for m in measures for label in {label for _, label, _ in m.non_vessel})
    pairs = Counter((listed, stand) for m in measures for listed, stand, _ in m.substitutes)
    rejected = Counter(r for m in measures for r in m.rejected)
    return [
        (f"raw food served: {share(s.raw_served)} (target 0): must-cook food entering after the last heating step "
        f"in {s.raw_entries} ({most(raw)}); a must-be-cooked dish type with no heating step in {s.no_heat} "
        f"({most(Counter(no_heat))})"),
        (f"cut ingredients arriving whole into a mixture: {share(s.whole)}, {s.whole_ingredients} ingredients "
        f"(target 1%): {most(whole)}"),
        (f"listed cut but no knife cuts them (a liquid, a powder, or poured; left out of the line above): "
        f"{share(s.uncut_listed)}, {s.uncut_listed_ingredients} ingredients: {most(uncut)}"),
        f"uncracked eggs into a mixture: {share(s.uncracked)} (target 0)",
        (f"unlisted food (not listed, no justified substitute or analogy, not the pantry water, salt, pepper, oil): "
        f"{share(s.unlisted)}, {s.unlisted_foods} foods (target 2%): {most(unlisted)}"),
        (f"listed ingredients not reaching the dish: {share(s.not_reaching)}, {s.not_reaching_ingredients} "
        f"ingredients (target 1%): {most(lost)}"),
        f"food on a non-vessel (the stove): {share(s.non_vessel)}, {s.non_vessel_steps} steps (target 0): {most(stove)}",
        (f"rejected substitutes (rules/cook.dl rejected_substitute): {share(s.rejected)}, {s.rejected_uses} uses "
         f"(target 0)" + (": " + ", ".join(f"{a} -> {b} ({why}) {c}" for (a, b, why), c in rejected.most_common(top)) if rejected else "")),
        f"substitutes of another label: {share(s.substituting)}, {s.substitute_uses} uses, {len(pairs)} pairs; most used: "
        + ", ".join(f"{a} -> {b} {c}" for (a, b), c in pairs.most_common(top)),
        f"replaying: {share(s.replaying)} (target 100%)",
    ]
