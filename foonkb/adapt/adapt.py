"""Adapt stage: a task tree for a recipe the FOON has never seen, given only its ingredients.

A recipe is ``{"id", "type", "ingredients": [{"object", "state"}]}`` (the inputs of approximate
task tree retrieval, Sakib et al. 2022), read by :mod:`foonkb.loader.recipes`. The stages, each a
query or a plain function:

1. **Reference dish** (``queries/adapt/dish_candidates.sql``): among the dishes of the recipe's
   type (``dishes``, from ``recipe_category.json``), the one the recipe's title names (exact,
   plural, word, head: ``title_match``), then the one whose ingredients match the most recipe
   ingredients; labels match exactly, as plurals, by last words (flour, wheat flour) or by
   Jaro-Winkler similarity (``queries/adapt/setup.sql``). Every match is reported. When the
   kitchen can make none of the type's dishes, the best dish of any type it can make (``other_type``).
   The skeleton design passes over a dish whose vessel line does not suit the dish type
   (``queries/adapt/reference_refusals.sql``: a cooked dish gathered on a plate, a noodle dish
   heated in no stove vessel), with why (``DishChoice.refused``).
2. **Its tree**: planned like any goal (:mod:`foonkb.plan.planner`, by default ``fewest-units``).
3. **Mapping**: each recipe ingredient is found in the tree (``label_matches.sql``), in the listed
   state or not; else the object of the knowledge base that stands for it
   (``ingredient_nodes.sql``: the listed state, else the closest), with the tree that makes it from
   the kitchen (planned again); else the cook brings it (:mod:`foonkb.adapt.analogy`: prepared by the
   FOON's own units, or by those of its nearest kind of food in WordNet, cloned by
   ``rules/analogy.dl``), and the tree assumes the kitchen plus what the cook brings (``brought``);
   else (nothing says how to handle it, or ``cook_brings`` is off) it is *missing*, with the
   reason, never assumed. A substitute a cook rejects (``rejected_substitute`` of
   ``rules/cook.dl``: another nut, sweet for savoury, a WordNet sense the dish type does not fit)
   is refused, and the refusal is among the reasons given.
4. **Adaptation as data**: the dish's tree is rewritten forward, one object at a time, so that the
   result still replays: an added ingredient is an input of the last mixing step on the dish's
   line (the steps whose outputs end up in the dish, followed back through what a step makes
   another food from in its vessel: batter baked into cake) and joins the ingredient lists of that step's
   outputs and of every later object that carries them; where the knowledge base's units move
   that food into a container (``transfers.sql``: salt sprinkled, olive oil poured), a step with
   that motion first puts it into the vessel the mixing step works in, as the FOON's own recipes
   do; a dish ingredient the recipe does not list (and ``default_ingredients`` does not keep) is
   dropped from every object the tree makes, with the steps left with nothing to do (and those
   left handling no food at all, unless a later step needs something only they make that the
   kitchen lacks), when the tree still replays without it (else kept, and said so). Only objects the tree itself makes are
   rewritten, and every later use of one is rewritten the same way; what comes from the kitchen
   stays as it is. Each step is marked ``unchanged``, ``adapted`` (with what changed) or ``added``
   (a FOON unit unchanged, brought in to make an added ingredient, or a transfer step).
5. **Verdict**: the steps are replayed by :func:`foonkb.plan.replay.replay` from the kitchen
   (``replays``); ``covers`` says every listed ingredient appears in the tree in the listed state
   or as a named substitute, and reaches the dish (:func:`foonkb.adapt.model.dish_holds`;
   ``unreached`` names what does not); ``missing`` lists what could not be had.

This module is the orchestrator (:class:`Adapter`), the edit design (:func:`rewrite`) and the
reading of many recipes (:func:`adapt_recipes`). What an adaptation is (its records, vocabulary
and tree helpers) is :mod:`foonkb.adapt.model`; the summaries of many recipes are
:mod:`foonkb.adapt.batch`; the composed design is :mod:`foonkb.adapt.compose`; the cook's measures are
:mod:`foonkb.adapt.measures`. The records, constants and summaries users read are re-exported here.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import duckdb

from foonkb.adapt import compose
from foonkb.adapt.analogy import Analogies, brought_kitchen
from foonkb.adapt.batch import (
    SUMMARY_COLUMNS,
    TypeSummary,
    recipe_table,
    summarise,
    summary_rows,
    write_csv,
)
from foonkb.adapt.lexicon import ensure_lexicon
from foonkb.adapt.measures import substitute_rejections
from foonkb.adapt.model import (
    ADDED,
    BROUGHT,
    IN_TREE,
    LEFT_OUT,
    MISSING,
    NAMED,
    NOT_AN_INGREDIENT,
    OWN_NAME,
    SUBSTITUTE,
    UNNAMED,
    Adaptation,
    AdaptedStep,
    DishChoice,
    Mapping,
    Transfer,
    Work,
    appears,
    carried_inputs,
    cook_states,
    cook_terms,
    dish_holds,
    dish_line,
    foods,
    in_shell,
    mixes,
    passes_food_through,
    places,
    prune,
    reaching_labels,
    vessel_of,
)
from foonkb.foon.model import FoonObject, ObjectKey, UnitOccurrence
from foonkb.loader.recipes import Recipe, read_recipe, recipe_paths
from foonkb.plan.planner import Goal, Planner, Step
from foonkb.plan.replay import Kitchen, Replay, replay, required_inputs
from foonkb.plan.strategies import (
    ADAPT_DESIGNS,
    DEFAULT_ADAPT_DESIGN,
    DEFAULT_ADAPT_STRATEGY,
    DEFAULT_MAX_ADDED_STEPS,
    DEFAULT_THRESHOLD,
    DEFAULT_TIME_LIMIT,
    LEVELS,
)
from foonkb.query import run_script
from foonkb.runtime.errors import FoonkbError, InputError
from foonkb.runtime.resources import query_text, rules_dir

__all__ = [  # this module's own, the records and constants users read, and the summaries
    "ADDED",
    "BROUGHT",
    "CANDIDATES",
    "IN_TREE",
    "LEFT_OUT",
    "MISSING",
    "NOT_AN_INGREDIENT",
    "SUBSTITUTE",
    "SUMMARY_COLUMNS",
    "UNNAMED",
    "Adaptation",
    "AdaptedStep",
    "Adapter",
    "DishChoice",
    "Mapping",
    "Transfer",
    "TypeSummary",
    "adapt_recipes",
    "dish_holds",
    "dish_types",
    "recipe_table",
    "rewrite",
    "summarise",
    "summary_rows",
    "type_text",
    "write_csv",
]

CANDIDATES = 5  # objects considered for one lacking ingredient (ingredient_nodes.sql), best first


# ---- the adapter ---------------------------------------------------------------------------------


@dataclass
class Adapter:
    """Adapts recipes on one derived knowledge base. :meth:`adapt_many` asks each query once for
    all the recipes and plans each dish and ingredient once, however many recipes share it."""

    con: duckdb.DuckDBPyConnection
    planner: Planner
    kitchen: Kitchen
    strategy: str = DEFAULT_ADAPT_STRATEGY
    threshold: float = DEFAULT_THRESHOLD
    time_limit: float = DEFAULT_TIME_LIMIT
    max_added_steps: int = DEFAULT_MAX_ADDED_STEPS
    # A listed ingredient the kitchen cannot have is brought by the cook (foonkb.adapt.analogy); False:
    # it is missing, and the tree assumes the knowledge base's kitchen alone.
    cook_brings: bool = True
    # FOON's level of detail a listed ingredient must be matched at for the tree to cover (LEVELS).
    level: int = 1
    # How a tree is made (foonkb.adapt.compose.DESIGNS): "edit", the reference dish's tree edited forward;
    # "skeleton", composed of the recipe's own ingredients on the reference dish's vessel line.
    design: str = DEFAULT_ADAPT_DESIGN
    _trees: dict[int, tuple[Step, ...] | None] = field(default_factory=dict)
    _analogies: Analogies | None = field(default=None, repr=False)
    _transfers: dict[tuple[str, tuple[str, ...]], Transfer] = field(default_factory=dict, repr=False)  # (label, sorted states)
    # The FOON's unit that prepares a food before it enters a mixture (an egg cracked), by (label, sorted states).
    _preparations: dict[tuple[str, tuple[str, ...]], list[tuple[Step, FoonObject]]] = field(default_factory=dict, repr=False)
    _cuts: dict[tuple[str, tuple[str, ...]], list[tuple[Step, FoonObject]]] = field(default_factory=dict, repr=False)
    # The WordNet senses each (wanted, known) kinship goes through where the wanted label has another
    # food sense (queries/adapt/substitute_senses.sql): what rules/cook.dl judges by dish type.
    senses: dict[tuple[str, str], tuple[str, ...]] = field(default_factory=dict, repr=False)
    # Which way each (wanted, known) pair is kin (queries/adapt/substitute_kin.sql: sibling, narrower,
    # broader, ...): rules/cook.dl rejects a broader one, and a sibling for the dish's named ingredient.
    kinship: dict[tuple[str, str], str] = field(default_factory=dict, repr=False)
    # The candidates a cook rejects (rules/cook.dl rejected_substitute), by (dish type, listed
    # label, listed state, object id, title), with why.
    _rejected: dict[tuple[str, str, str | None, int, str | None], tuple[str, ...]] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        if self.level not in LEVELS or isinstance(self.level, bool):
            raise FoonkbError(f"level: one of {', '.join(map(str, LEVELS))} (FOON's levels of detail), not {self.level!r}")
        if self.design not in ADAPT_DESIGNS:
            raise FoonkbError(f"design: one of {', '.join(ADAPT_DESIGNS)}, not {self.design!r}")
        ensure_lexicon(self.con)
        self.con.execute(query_text("adapt/setup.sql"))
        # Labels that are no food (utensils, containers WordNet knows no food by) and the default
        # ingredients: what a preparation may use besides the recipe's own food (and what
        # foonkb.adapt.quality leaves out of a tree's food).
        self.not_food = frozenset(label for (label,) in self.con.execute(query_text("adapt/not_food.sql")).fetchall())
        # The lookup tables as load --append reads them back (queries/append/).
        self._types = dish_types(self.con)
        self.defaults = frozenset(d for (d,) in self.con.execute(query_text("append/default_ingredients.sql")).fetchall())
        self._fixed = {
            (o, s): (t, ts)
            for o, s, t, ts, _at in self.con.execute(query_text("append/ingredient_mapping.sql")).fetchall()
        }

    def check(self, recipe: Recipe) -> None:
        """Refuse, at the recipe's line, a type no dish category names (``stir-fry`` names
        ``stir_fry``: case, ``_`` and ``-`` do not count)."""
        if type_text(recipe.type) not in self._types:
            raise InputError(
                recipe.path, recipe.line, f"type {recipe.type!r} names no dish category of the knowledge base (dish_types)"
            )

    def trees(self, object_ids: Iterable[int]) -> dict[int, tuple[Step, ...] | None]:
        """The planner's tree for each object (None when the kitchen cannot make it), cached."""
        asked = list(dict.fromkeys(object_ids))
        wanted = [i for i in asked if i not in self._trees]
        if wanted:
            objects = self.planner.objects(wanted)
            for tree in self.planner.plan_many([Goal(i, objects[i]) for i in wanted], self.strategy, self.time_limit):
                made = tree.in_kitchen or (tree.reachable and bool(tree.steps))
                self._trees[tree.goal.object_id] = tree.steps if made else None
        return {i: self._trees[i] for i in asked}

    def adapt(self, recipe: Recipe) -> Adaptation:
        """The adapted tree of ``recipe``, with its verdict."""
        return self.adapt_many([recipe])[0]

    def adapt_many(self, recipes: Sequence[Recipe], progress: bool = False) -> list[Adaptation]:
        """The adapted trees of ``recipes``, in order. A recipe of a type no category names stops
        the run before any work (one line naming its file)."""
        for recipe in recipes:
            self.check(recipe)
        utensils = self.kitchen.utensils
        work = []
        for recipe in recipes:
            wanted = [i for i in recipe.distinct if i.object and i.object not in utensils]
            named = {id(i): self._fixed.get((i.object, i.state or ""), (i.object, i.state)) for i in wanted}
            work.append(Work(recipe, wanted, named))
        labels = sorted({w.named[id(i)][0] for w in work for i in w.wanted})
        terms = cook_terms()
        run_script(self.con, [("queries/adapt/kinship.sql", query_text("adapt/kinship.sql"))], {
            "wanted": labels,
            "same": [{"a": a, "b": b} for kind, a, b in terms if kind == "same food"],
            "forms": sorted(t for kind, t, _ in terms if kind == "form word"),
        })
        found_senses: dict[tuple[str, str], list[str]] = {}
        for wanted, known, sense in self.con.execute(
            query_text("adapt/substitute_senses.sql"), {"senses": sorted({t for kind, t, _ in terms if kind == "sense"})}
        ).fetchall():
            found_senses.setdefault((wanted, known), []).append(sense)
        self.senses.update({pair: tuple(found) for pair, found in found_senses.items()})
        self.kinship.update({(wanted, known): how for wanted, known, how in self.con.execute(query_text("adapt/substitute_kin.sql")).fetchall()})
        self._choose_dishes(work)
        references = self.trees(w.dish.object_id for w in work if w.dish is not None)
        self._find_in_trees(work, references)
        if self.design == "skeleton":
            compose.own_ingredients(work)
        nodes = self._nodes(sorted({(label, state) for w in work for _, label, state in w.lacking}, key=str))
        candidates = [c for found in nodes.values() for c in found]
        # A tree is at least as long as its object is deep: deeper ones are not planned at all.
        makeable = self.trees(
            c["object_id"] for c in candidates
            if c["reachable"] and not c["in_kitchen"] and c["rounds"] <= self.max_added_steps
        )
        objects = self.planner.objects(c["object_id"] for c in candidates)
        self._reject(work, nodes, objects)
        # What the kitchen may lack for good: the cook brings it, prepared as its sibling is.
        lacking = sorted({w.named[id(i)][0] for w in work for i, _, _ in w.lacking}) if self.cook_brings else []
        self._analogies = Analogies(self.con, self.planner, self.kitchen, lacking, self.not_food, self.defaults)
        # How the FOON moves each object that may be added into a container, as it is (queries/adapt/transfers.sql).
        self._transfers = self._transfers_of(sorted({(o.label, tuple(sorted(o.states))) for o in objects.values()}))
        # How the FOON cracks each egg in its shell that may be added (queries/adapt/preparations.sql).
        shelled = sorted({(o.label, tuple(sorted(o.states))) for o in objects.values() if in_shell(o)})
        self._preparations = self.preparing(shelled, "cracking")
        # How the FOON cuts each food not cut yet that may be added (the same query, cutting motions).
        cut = cook_states("cut") | cook_states("reduced")
        whole = sorted({(o.label, tuple(sorted(o.states))) for o in objects.values() if not cut & set(o.states) and not in_shell(o)})
        self._cuts = self.preparing(whole, "cutting")
        from tqdm import tqdm  # only a run over many recipes draws a bar

        bar = tqdm(work, desc="adapting", unit="recipe", delay=1.0, disable=not progress, leave=False)
        if self.design == "skeleton":
            # How the FOON moves what enters the line, as it is once cracked or cut, too.
            made = sorted({
                (o.label, tuple(sorted(o.states)))
                for found in (*self._preparations.values(), *self._cuts.values()) for _, o in found
            } - set(self._transfers))
            self._transfers.update(self._transfers_of(made))
            finish = compose.Composer.of(self, objects.values()).finish
        else:
            finish = self._finish
        adaptations = [finish(w, references, nodes, makeable, objects) for w in bar]
        ids = self.planner.ids_of(obj for a in adaptations for obj in a.nodes())
        return [replace(a, object_ids=ids) for a in adaptations]

    def _transfers_of(self, wanted: Sequence[tuple[str, tuple[str, ...]]]) -> dict[tuple[str, tuple[str, ...]], Transfer]:
        """How the FOON moves each (label, sorted states) into a container as it is (queries/adapt/transfers.sql)."""
        if not wanted:
            return {}
        return {
            (label, tuple(states)): Transfer(motion, units, unit_id, destination)
            for label, states, motion, units, unit_id, destination in self.con.execute(
                query_text("adapt/transfers.sql"), {"objects": [{"label": label, "states": list(states)} for label, states in wanted]}
            ).fetchall()
        }

    # ---- the stages ----------------------------------------------------------------------

    def _choose_dishes(self, work: list[Work]) -> None:
        """Each recipe's reference dish (queries/adapt/dish_candidates.sql): of its type's dishes,
        one the kitchen can make, the one its title names best, then the most ingredients matched;
        in the skeleton design, the next where the vessel-line rules refuse one (:meth:`_refusals`)."""

        def scored(numbers: Iterable[int], any_type: bool) -> dict[int, list[tuple[Any, ...]]]:
            recipes = [
                {"recipe": n, "type": work[n].recipe.type, "title": work[n].recipe.title,
                 "ingredients": [work[n].named[id(i)][0] for i in work[n].wanted]}
                for n in numbers
            ]
            ranked: dict[int, list[tuple[Any, ...]]] = {}
            if recipes:
                for row in self.con.execute(
                    query_text("adapt/dish_candidates.sql"),
                    {"recipes": recipes, "threshold": self.threshold, "any_type": any_type},
                ).fetchall():
                    ranked.setdefault(row[0], []).append(row)
            return ranked

        ranked = scored(range(len(work)), False)
        # A type none of whose dishes the kitchen can make: the dish of any type it can make that
        # matches the most ingredients (one at least) or that the title names is the reference,
        # and the output says so.
        wider = {
            n: rows for n, rows in scored([n for n, rows in ranked.items() if not rows[0][4]], True).items()
            if rows[0][4] and (rows[0][2] > 0 or rows[0][7] is not None)
        }
        offered = {n: wider.get(n, rows) for n, rows in ranked.items()}
        refusals = self._refusals(work, offered) if self.design == "skeleton" else {}
        dishes = self.planner.objects(row[1] for rows in offered.values() for row in rows)
        for n, rows in offered.items():
            # The first dish not refused among those the kitchen can make (or the first of all,
            # where it can make none); where every one is refused, the first is kept, said so.
            refused: list[str] = []
            chosen = rows[0]
            for row in [r for r in rows if r[4]] or rows[:1]:
                why = refusals.get((n, row[1]))
                if why is None:
                    chosen = row
                    break
                refused.append(f"{dishes[row[1]].describe()} (object {row[1]}): {why}")
            else:
                refused.append(f"every dish the kitchen can make is refused: the first, object {chosen[1]}, is kept")
            _, object_id, matched, matches, reachable, _, candidates, title_kind, _ = chosen
            work[n].dish = DishChoice(
                object_id, dishes[object_id], matched, tuple(matches), reachable, candidates,
                other_type=n in wider, title_match=title_kind, refused=tuple(refused),
            )
        for w in work:
            if w.dish is None:
                raise InputError(w.recipe.path, None, f"type {w.recipe.type!r} has no dishes in the knowledge base")

    def _refusals(self, work: list[Work], offered: dict[int, list[tuple[Any, ...]]]) -> dict[tuple[int, int], str]:
        """Why a dish the kitchen can make is refused as a recipe's reference, by (recipe number,
        object id): its vessel line (:func:`foonkb.adapt.compose.line_vessels`) does not suit the
        recipe's dish type (queries/adapt/reference_refusals.sql over rules/cook_term.facts). Each
        recipe's candidates are judged in rank order, up to the first one not refused; only those
        dishes' trees are planned."""
        refused: dict[tuple[int, int], str] = {}
        facts = str(rules_dir().joinpath("cook_term.facts"))
        vessels: dict[int, tuple[str, str | None]] = {}  # object id -> (gather, heat): many recipes share a dish
        pending = {n: 0 for n, rows in offered.items() if rows[0][4]}
        while pending:
            asked = {n: offered[n][i] for n, i in pending.items()}
            new = sorted({row[1] for row in asked.values()} - set(vessels))
            trees = self.trees(new)
            dishes = self.planner.objects(new)
            for object_id in new:
                mix, heat = compose.line_vessels(trees[object_id] or (), dishes[object_id], self.kitchen.utensils, self.not_food)
                vessels[object_id] = (compose.gather_vessel(mix, heat, dishes[object_id]), heat[2] if heat is not None else None)
            lines = [
                {"recipe": n, "object_id": row[1], "type": work[n].recipe.type,
                 "gather": vessels[row[1]][0], "heat": vessels[row[1]][1]}
                for n, row in asked.items()
            ]
            found = {
                (n, object_id): why
                for n, object_id, why in self.con.execute(
                    query_text("adapt/reference_refusals.sql"), {"lines": lines, "facts": facts}
                ).fetchall()
            }
            refused.update(found)
            pending = {
                n: i + 1 for n, i in pending.items()
                if (n, asked[n][1]) in found and i + 1 < len(offered[n]) and offered[n][i + 1][4]
            }
        return refused

    def _find_in_trees(self, work: list[Work], references: dict[int, tuple[Step, ...] | None]) -> None:
        """Each recipe ingredient's match among the labels of its dish's tree; what the tree lacks."""
        utensils = self.kitchen.utensils
        asked = []
        for n, w in enumerate(work):
            assert w.dish is not None
            reference = references[w.dish.object_id] or ()
            w.tree_objects = [o for step in reference for o in step.inputs + step.outputs if o.label not in utensils]
            labels = sorted({o.label for o in w.tree_objects} | {x for o in w.tree_objects for x in o.ingredients})
            asked.append({"recipe": n, "wanted": [w.named[id(i)][0] for i in w.wanted], "known": labels})
        rows = self.con.execute(query_text("adapt/label_matches.sql"), {"pairs": asked}).fetchall()
        # A label of another food the tree has stands for nothing a cook rejects it for (rules/cook.dl).
        states = {}
        for n, wanted, known, kind, _, _ in rows:
            if kind not in OWN_NAME and wanted != known:
                for i in work[n].wanted:
                    label, state = work[n].named[id(i)]
                    if label == wanted:
                        obj = _in_state(work[n].tree_objects, known, None)
                        states[(n, wanted, state)] = (known, obj.states if obj is not None and obj.label == known else ())
        keys = list(states)
        refused = substitute_rejections(
            [(work[n].recipe.type, wanted, state, *states[(n, wanted, state)], self.senses.get((wanted, states[(n, wanted, state)][0]), ()),
              self.kinship.get((wanted, states[(n, wanted, state)][0])), work[n].recipe.title)
             for n, wanted, state in keys],
            self.con,
        )
        refused_pairs = {(keys[t][0], keys[t][1]) for t in refused}
        for n, wanted, known, kind, score, reason in rows:
            if (n, wanted) not in refused_pairs:
                work[n].in_tree[wanted] = (known, kind, score, reason or "")
        for w in work:
            for ingredient in w.wanted:
                label, state = w.named[id(ingredient)]
                found = w.in_tree.get(label)
                if found is None:
                    w.lacking.append((ingredient, label, state))
                    continue
                tree_label, kind, score, reason = found
                stands = _in_state(w.tree_objects, tree_label, state)
                fixed = (label, state) != (ingredient.object, ingredient.state)
                if kind not in OWN_NAME and not fixed:
                    # Another kind in the tree stands in only when the ingredient itself cannot be
                    # had: a cook with sugar on the shelf does not sweeten with the tree's maple
                    # syrup. The ingredient is looked for under its own name first.
                    w.lacking.append((ingredient, label, state))
                    if stands is not None:
                        w.fallback[id(ingredient)] = Mapping(ingredient, SUBSTITUTE, stands, kind, score, True, reason=reason)
                    continue
                if stands is None:  # in the tree, not in the listed state
                    w.lacking.append((ingredient, tree_label, state))
                    continue
                how = IN_TREE if kind in ("exact", "plural", "same") or fixed else SUBSTITUTE
                w.mappings.append(Mapping(ingredient, how, stands, "fixed" if fixed else kind, score, True, reason=reason))

    def _finish(
        self,
        w: Work,
        references: dict[int, tuple[Step, ...] | None],
        nodes: dict[tuple[str, str | None], dict[str, Any]],
        makeable: dict[int, tuple[Step, ...] | None],
        objects: dict[int, FoonObject],
    ) -> Adaptation:
        recipe, dish = w.recipe, w.dish
        assert dish is not None
        utensils = self.kitchen.utensils
        listed = recipe.distinct
        reference = references[dish.object_id]
        if not reference:
            problem = "the reference dish is in the kitchen already" if reference == () else "the kitchen cannot make the reference dish"
            mappings = tuple(Mapping(i, MISSING, None, None, None, False, problem) for i in w.wanted)
            return Adaptation(
                recipe, self.strategy, dish, 0, (), dish.dish, mappings, (), None, problem, level=self.level, kitchen=self.kitchen
            )
        mappings = [
            Mapping(i, NOT_AN_INGREDIENT if i.object else UNNAMED, None, None, None, False, "left out")
            for i in listed
            if not i.object or i.object in utensils
        ] + list(w.mappings)
        to_add, prepared, brought, replaced = self._additions(w, nodes, makeable, objects, mappings)
        keep = {m.object.label for m in mappings if m.object is not None} | self.defaults | set(utensils)
        keep |= {found[0] for found in w.in_tree.values()} - replaced
        dropped = [x for x in dict.fromkeys(dish.dish.ingredients) if x not in keep and x != dish.dish.label]
        if not to_add and len(dropped) == len(set(dish.dish.ingredients)):
            dropped = []  # dropping them all, adding nothing, would leave no dish to make
        additions = list(to_add.values())
        kitchen = brought_kitchen(self.kitchen, brought)
        # Each unlisted ingredient is dropped only if the tree still replays without it (dropping
        # bread from garlic bread can leave the baking with nothing to bake): the rest are kept.
        accepted: list[str] = []
        line = dish_line(reference, dish.dish, utensils)
        steps, goal = rewrite(
            reference, dish.dish, prepared, additions, accepted, utensils, line, self._transfers, kitchen.keys, self.not_food
        )
        result = self._replay(steps, goal, recipe, kitchen)
        # What the tree has of a listed ingredient, where it never reaches the dish (the faucet's
        # water that washed the celery, not the soup's), is added too, as the tree has it.
        reaching = reaching_labels(mappings, steps, goal, self.not_food)
        # The food goes in as the tree last prepared it, never an egg in its shell (rules/cook_term.facts).
        stray = [
            form for form in dict.fromkeys(
                _prepared(steps, m.object, self.not_food) for m in mappings
                if m.how in (IN_TREE, SUBSTITUTE) and m.object is not None and m.named in ("", m.object.label)
                and m.object.label not in reaching and m.object.key not in to_add
            )
            if not in_shell(form)
        ]
        if stray:
            trial = rewrite(
                reference, dish.dish, prepared, additions + stray, accepted, utensils, line, self._transfers, kitchen.keys,
                self.not_food,
            )
            trial_result = self._replay(*trial, recipe, kitchen)
            if trial_result.ok and len(reaching_labels(mappings, *trial, self.not_food)) > len(reaching):
                additions += stray
                (steps, goal), result = trial, trial_result
        # A drop must not take a listed ingredient with it (egg white and yolk made from the egg),
        # out of the tree or out of the dish.
        present = [m for m in mappings if appears(m, steps)]
        reaching = reaching_labels(mappings, steps, goal, self.not_food)
        for label in dropped:
            trial = rewrite(
                reference, dish.dish, prepared, additions, accepted + [label], utensils, line, self._transfers,
                kitchen.keys, self.not_food,
            )
            trial_result = self._replay(*trial, recipe, kitchen)
            if (
                trial_result.ok
                and all(step.inputs for step in trial[0])
                and all(appears(m, trial[0]) for m in present)
                and reaching <= reaching_labels(mappings, *trial, self.not_food)
            ):
                accepted.append(label)
                (steps, goal), result = trial, trial_result
                present = [m for m in mappings if appears(m, steps)]
                reaching = reaching_labels(mappings, steps, goal, self.not_food)
        kept = tuple(label for label in dropped if label not in accepted)
        unreached = tuple(dict.fromkeys(
            label for m in mappings
            if m.how not in LEFT_OUT + (MISSING,) and (label := m.standing_label) is not None and label not in reaching
        ))
        order = {id(i): n for n, i in enumerate(listed)}
        mappings.sort(key=lambda m: order[id(m.ingredient)])
        return Adaptation(
            recipe, self.strategy, dish, len(reference), steps, goal, tuple(mappings), tuple(accepted), result, kept=kept,
            level=self.level,
            brought=tuple(dict.fromkeys(o for o in brought if o.key not in self.kitchen.keys)),
            kitchen=self.kitchen, unreached=unreached,
        )

    def _additions(
        self,
        w: Work,
        nodes: dict[tuple[str, str | None], Any],
        makeable: dict[int, tuple[Step, ...] | None],
        objects: dict[int, FoonObject],
        mappings: list[Mapping],
    ) -> tuple[dict[ObjectKey, FoonObject], list[AdaptedStep], list[FoonObject], set[str]]:
        """What each lacking ingredient of ``w`` is had as (appended to ``mappings``): the objects to
        add, by key, as they enter (an egg cracked, a food cut as listed); the steps that make and
        prepare them, in order; what the cook brings; the tree's labels of another kind the
        ingredient itself replaces."""
        to_add: dict[ObjectKey, FoonObject] = {}  # objects to add to the dish, by key
        prepared: list[AdaptedStep] = []  # the steps that make them, in order
        brought: list[FoonObject] = []  # what the cook brings for ingredients the kitchen cannot have
        # What a preparation may use besides utensils: the ingredient itself, the recipe's own
        # ingredients and the default ones (never another dish's food).
        own_food = {label for label, _ in w.named.values()} | self.defaults
        replaced: set[str] = set()  # the tree's labels of another kind the ingredient itself replaces
        for ingredient, label, state in w.lacking:
            found = w.in_tree.get(w.named[id(ingredient)][0])
            offered = nodes.get((label, state), [])
            rejected = [(n, self._rejected[(w.recipe.type, label, state, n["object_id"], w.recipe.title)]) for n in offered
                        if (w.recipe.type, label, state, n["object_id"], w.recipe.title) in self._rejected]
            # A form of the ingredient's own label whose state does not fit the listed one is refused
            # only where one of its own label that fits is offered (the whole watermelon, then diced,
            # before the kitchen's watermelon juice); else it is had as it is.
            own_fits = any(n["kind"] in OWN_NAME and n["reachable"] and all(n is not r for r, _ in rejected) for n in offered)
            rejected = [(n, why) for n, why in rejected if n["kind"] not in OWN_NAME or own_fits]
            chosen, refusals = self._form([n for n in offered if all(n is not r for r, _ in rejected)], objects, makeable, own_food)
            refusals = [f"a cook rejects {objects[n['object_id']].describe()} for {label}: {', '.join(why)} (rules/cook.dl)"
                        for n, why in rejected] + refusals
            fallback = w.fallback.get(id(ingredient))
            own = chosen is not None and (
                chosen[0]["kind"] in OWN_NAME
                or (chosen[0]["kind"] == NAMED and (fallback is None or fallback.match not in OWN_NAME + (NAMED,)))
            )
            if found is not None and found[1] not in OWN_NAME and own:
                replaced.add(found[0])  # the ingredient itself is had: the tree's other kind goes
            elif fallback is not None:  # the tree's other kind, in the listed state
                mappings.append(fallback)
                continue
            elif found is not None and (chosen is None or not chosen[0]["state_listed"]):
                # The tree has it, not in the listed state, and nothing better is had: the tree's own stands in.
                tree_label, kind, score, reason = found
                stands = _in_state(w.tree_objects, tree_label, None)
                inside = stands is not None and stands.label != tree_label  # only among some object's ingredients
                how = IN_TREE if inside and kind in OWN_NAME else SUBSTITUTE
                note = f"inside {stands.describe()}" if inside else "not in the listed state"  # type: ignore[union-attr]
                mappings.append(Mapping(ingredient, how, stands, kind, score, False, note, reason, named=tree_label))
                continue
            if chosen is None:
                assert self._analogies is not None
                by_analogy = self._analogies.form(w.named[id(ingredient)][0], w.named[id(ingredient)][1], self.max_added_steps)
                if by_analogy is not None and self.cook_brings:
                    sibling = by_analogy.sibling
                    brought.extend(by_analogy.brought)
                    prepared.extend(
                        AdaptedStep(s.unit_id, s.motion, s.inputs, s.outputs, "added", _cloned(s.unit_id, sibling.known, sibling.new))
                        for s in by_analogy.steps
                    )
                    to_add.setdefault(by_analogy.object.key, by_analogy.object)
                    form = BROUGHT + (f", made in {len(by_analogy.steps)} step(s)" if by_analogy.steps else "")
                    mappings.append(
                        Mapping(
                            ingredient, ADDED, by_analogy.object, "brought", None, by_analogy.state_listed,
                            "; ".join([by_analogy.describe(), *refusals]), sibling.reason, form,
                        )
                    )
                    continue
                reason = "; ".join(refusals) or "no object of the knowledge base is it or the same kind of food"
                if self.cook_brings and by_analogy is None:
                    reason += "; neither the FOON nor a near kind of food in WordNet says how to handle it: not assumed brought"
                mappings.append(Mapping(ingredient, MISSING, None, None, None, False, reason))
                continue
            node, obj, made_by = chosen
            fixed = w.named[id(ingredient)] != (ingredient.object, ingredient.state)
            kind = "fixed" if fixed else node["kind"]
            how = ADDED if kind in OWN_NAME else SUBSTITUTE
            form = "kitchen" if not made_by else f"made in {len(made_by)} steps"
            note = "added from the kitchen" if not made_by else f"added, with the {len(made_by)} step(s) that make it"
            mappings.append(
                Mapping(ingredient, how, obj, kind, node["score"], bool(node["state_listed"]), note, node["reason"] or "", form)
            )
            if obj.key not in to_add:
                to_add[obj.key] = obj
                prepared.extend(AdaptedStep(s.unit_id, s.motion, s.inputs, s.outputs, "added") for s in made_by)

        # An egg in its shell is cracked before it enters (item 1 of issue 44): the entry step takes
        # the cracked egg the FOON's own cracking unit gives.
        # Each is one more step for its ingredient: none where no step may be added (max_added_steps 0).
        for key, obj in list(to_add.items()) if self.max_added_steps > 0 else ():
            cracking = self._cracked(obj)
            if cracking is None:  # listed cut, had whole: cut as listed, else a near cut (said so)
                listed_cuts = [m.ingredient.state for m in mappings if m.object is not None and m.object.key == key and m.ingredient.state]
                cracking = next((c for state in listed_cuts if (c := self._cut(obj, state)) is not None), None)
            if cracking is not None:
                prepared.append(cracking[0])
                to_add[key] = cracking[1]
        return to_add, prepared, brought, replaced

    def _form(
        self,
        candidates: Sequence[dict[str, Any]],
        objects: dict[int, FoonObject],
        makeable: dict[int, tuple[Step, ...] | None],
        own_food: set[str],
    ) -> tuple[tuple[dict[str, Any], FoonObject, tuple[Step, ...]] | None, list[str]]:
        """The cheapest acceptable form of a lacking ingredient, from ``candidates`` (best first):

        1. in the listed state, under the best label match, had from the kitchen or made from the
           ingredient alone (its own label, default ingredients, utensils) in at most
           ``max_added_steps`` steps: a peeled apple, a chopped tomato;
        2. else the first candidate the kitchen has (the recipe's state is only a preference), or
           one made in at most ``max_added_steps`` steps from the ingredient, the recipe's own
           ingredients, the default ones and utensils (never another dish's food).

        Returns the choice (candidate, object, the steps that make it) and why each candidate of
        the second round before it was refused."""
        best = next((node["kind"] for node in candidates if node["reachable"]), None)
        for node in candidates:
            if node["reachable"] and node["state_listed"] and node["kind"] == best:
                obj = objects[node["object_id"]]
                made_by = () if node["in_kitchen"] else makeable.get(node["object_id"])
                if made_by is not None and self._refusal(obj, made_by, {obj.label} | self.defaults) is None:
                    return (node, obj, made_by), []
        refusals = []
        for node in candidates:
            obj = objects[node["object_id"]]
            made_by = () if node["in_kitchen"] else makeable.get(node["object_id"])
            if not node["reachable"]:
                refusals.append(f"the kitchen cannot make {obj.describe()} (not reachable)")
            elif not node["in_kitchen"] and node["rounds"] > self.max_added_steps:
                refusals.append(f"{obj.describe()} takes at least {node['rounds']} steps (more than {self.max_added_steps})")
            elif made_by is None:
                refusals.append(f"the kitchen cannot make {obj.describe()}")
            elif (refusal := self._refusal(obj, made_by, own_food)) is not None:
                refusals.append(refusal)
            else:
                return (node, obj, made_by), refusals
        return None, refusals

    def preparing(
        self, wanted: Sequence[tuple[str, tuple[str, ...]]], motion_class: str
    ) -> dict[tuple[str, tuple[str, ...]], list[tuple[Step, FoonObject]]]:
        """The FOON's units that prepare each (label, sorted states) of ``wanted`` by a motion of
        ``motion_class`` (rules/cook_term.facts), with the food each gives, best first,
        as queries/adapt/preparations.sql finds them."""
        motions = sorted(term for kind, term, c in cook_terms() if kind == "motion" and c == motion_class)
        if not wanted or not motions:
            return {}
        rows = self.con.execute(
            query_text("adapt/preparations.sql"),
            {"objects": [{"label": label, "states": list(states)} for label, states in wanted], "motions": motions},
        ).fetchall()
        steps = self.planner.steps(row[2] for row in rows)
        found: dict[tuple[str, tuple[str, ...]], list[tuple[Step, FoonObject]]] = {}
        for label, states, unit_id, made_label, made, _, _ in rows:
            step = steps.get(unit_id)
            out = None if step is None else next((o for o in step.outputs if o.label == made_label and sorted(o.states) == sorted(made)), None)
            if out is not None and out.label not in self.not_food:
                found.setdefault((label, tuple(states)), []).append((step, out))
        return found

    def _cracked(self, obj: FoonObject) -> tuple[AdaptedStep, FoonObject] | None:
        """The step that cracks ``obj``, an egg in its shell, before it enters (the FOON's own unit,
        its other inputs from the kitchen: an empty bowl), and the cracked egg it gives (``egg
        (cracked)``, ``egg white and yolk``); None when ``obj`` needs no cracking or the FOON has no
        such unit the kitchen can run."""
        if not in_shell(obj):
            return None
        for unit, out in self._preparations.get((obj.label, tuple(sorted(obj.states))), []):
            if in_shell(out) or obj.key not in {i.key for i in unit.inputs}:
                continue
            if any(i.key not in self.kitchen.keys for i in unit.inputs if i.key != obj.key):
                continue
            if sum(o.label not in self.not_food for o in unit.outputs) != 1:
                continue  # the white and the yolk apart: the recipe's egg is one food
            why = f"cracks {obj.describe()} before it enters, as unit {unit.unit_id} of the FOON does"
            return AdaptedStep(unit.unit_id, unit.motion, unit.inputs, unit.outputs, "added", (why,), obj.label), out
        return None

    def _cut(self, obj: FoonObject, listed: str) -> tuple[AdaptedStep, FoonObject] | None:
        """The step that cuts ``obj`` as ``listed`` (a cut state of rules/cook_term.facts) before it
        enters, by the FOON's own unit for that food (its other inputs, the knife and the board, from
        the kitchen), else into a near cut a cook accepts (``near cut``, in the order written: diced
        for chopped), said so in the step's reason; None when it needs no cutting or none is had."""
        cut = cook_states("cut")
        if listed not in cut or (cut | cook_states("reduced")) & set(obj.states):
            return None
        near = [c for kind, term, c in cook_terms() if kind == "near cut" and term == listed]
        units = self._cuts.get((obj.label, tuple(sorted(obj.states))), [])
        for wanted in [listed, *near]:
            for unit, out in units:
                if out.label != obj.label or wanted not in out.states:
                    continue
                # The food as the unit takes it: the added object, or the kitchen's own in its place
                # (tomato (whole) in [cutting board]); its other inputs from the kitchen.
                if any(i.key != obj.key and i.key not in self.kitchen.keys for i in unit.inputs):
                    continue
                given = next((i for i in unit.inputs if i.label == obj.label and set(i.states) == set(obj.states)), obj)
                why = f"cuts {given.describe()} into {out.describe()} before it enters, as unit {unit.unit_id} of the FOON does"
                if wanted != listed:
                    why += f" ({wanted} for the listed {listed}, a near cut: no unit of the FOON makes it {listed})"
                return AdaptedStep(unit.unit_id, unit.motion, unit.inputs, unit.outputs, "added", (why,), obj.label), out
        return None

    def _refusal(self, obj: FoonObject, made_by: Sequence[Step], allowed: set[str]) -> str | None:
        """Why ``obj`` made by ``made_by`` is no acceptable addition (None: it is): too many steps,
        or food besides ``allowed`` and the object itself, in the steps or in the object (the
        kitchen's broth holding chicken broth and flour is another dish's food)."""
        if len(made_by) > self.max_added_steps:
            return f"{obj.describe()} takes {len(made_by)} steps (more than {self.max_added_steps})"
        other = sorted(foods((o for step in made_by for o in step.inputs + step.outputs), self.not_food) - allowed - {obj.label})
        if other:
            return f"making {obj.describe()} takes other food: {', '.join(other)}"
        held = sorted(foods([obj], self.not_food) - allowed - {obj.label})
        return f"{obj.describe()} holds other food: {', '.join(held)}" if held else None

    def _replay(self, steps: Sequence[AdaptedStep], goal: FoonObject, recipe: Recipe, kitchen: Kitchen) -> Replay:
        occurrences = [UnitOccurrence(s.inputs, s.motion, s.outputs, recipe.path, n) for n, s in enumerate(steps, 1)]
        return replay(occurrences, kitchen, goal)

    def _reject(
        self, work: Sequence[Work], nodes: dict[tuple[str, str | None], list[dict[str, Any]]], objects: dict[int, FoonObject]
    ) -> None:
        """Which objects of the knowledge base a cook rejects as substitutes for each lacking
        ingredient, in its recipe's dish type (rules/cook.dl's rejected_substitute), into ``_rejected``."""
        # The ingredient's own label is judged too: only by its state (a juice for a listed cut,
        # a cooked form for a listed uncooked one), and refused only where a form that fits is offered.
        keys = sorted({
            (w.recipe.type, label, state, node["object_id"], w.recipe.title)
            for w in work for _, label, state in w.lacking for node in nodes.get((label, state), [])
        }, key=str)
        refused = substitute_rejections(
            [(kind, label, state, objects[i].label, objects[i].states, self.senses.get((label, objects[i].label), ()),
              self.kinship.get((label, objects[i].label)), title)
             for kind, label, state, i, title in keys],
            self.con,
        )
        # A candidate refused in one recipe's title is refused only there: the key takes the title.
        self._rejected.update({keys[t]: why for t, why in refused.items()})

    def _nodes(self, wanted: list[tuple[str, str | None]]) -> dict[tuple[str, str | None], list[dict[str, Any]]]:
        if not wanted:
            return {}
        rows = self.con.execute(
            query_text("adapt/ingredient_nodes.sql"),
            {"ingredients": [{"object": o, "state": s} for o, s in wanted], "candidates": CANDIDATES},
        ).fetchall()
        names = ("object_id", "kind", "score", "state_listed", "state_score", "in_kitchen", "reachable", "reason", "rounds", "choice")
        found: dict[tuple[str, str | None], list[dict[str, Any]]] = {}
        for w, s, *rest in rows:
            found.setdefault((w, s), []).append(dict(zip(names, rest)))
        return found



# ---- the rewrite ---------------------------------------------------------------------------------


def _prepared(steps: Sequence[AdaptedStep], obj: FoonObject, not_food: Collection[str]) -> FoonObject:
    """The last form the tree gives ``obj``'s food: the last output of its label, or of what it
    becomes at a step taking it alone in and giving one food out (an egg cracked into "egg white
    and yolk in [bowl]"); ``obj`` when the tree makes none."""
    names, last = {obj.label}, obj
    for step in steps:
        food_in = [o for o in step.inputs if o.label not in not_food]
        food_out = [o for o in step.outputs if o.label not in not_food]
        if len(food_in) == 1 and food_in[0].label in names and len(food_out) == 1:
            names.add(food_out[0].label)
        for out in food_out:
            if out.label in names:
                last = out
    return last


def _cloned(unit_id: int, known: str, new: str) -> tuple[str, ...]:
    """What a cloned step says of its provenance (rules/analogy.dl's cloned_unit)."""
    if known == new:
        return (f"unit {unit_id} of the FOON, for what the cook brings",)
    return (f"cloned from unit {unit_id}: {new} in the place of {known} (by analogy)",)


def _in_state(objects: Sequence[FoonObject], label: str, state: str | None) -> FoonObject | None:
    """The first object of the tree labelled ``label`` in ``state``; in any state when None, else
    the first that holds it among its ingredients (pepper in a dressing of {oil, pepper})."""
    for obj in objects:
        if obj.label == label and (state is None or state in obj.states):
            return obj
    if state is None:
        return next((obj for obj in objects if label in obj.ingredients), None)
    return None


def rewrite(
    steps: Sequence[Step],
    goal: FoonObject,
    prepared: Sequence[AdaptedStep],
    additions: Sequence[FoonObject],
    dropped: Sequence[str],
    utensils: frozenset[str],
    line: tuple[set[ObjectKey], list[int]] | None = None,
    transfers: dict[tuple[str, tuple[str, ...]], Transfer] | None = None,
    kitchen: Collection[ObjectKey] = frozenset(),
    not_food: Collection[str] | None = None,
) -> tuple[tuple[AdaptedStep, ...], FoonObject]:
    """The dish's tree with ``additions`` mixed in and ``dropped`` ingredients taken out (see the
    module documentation): the units that make the additions first, then the dish's own steps,
    rewritten forward; returns the steps and the adapted dish. ``line``: the dish's line
    (:func:`dish_line`), when the caller rewrites the same tree several times.

    A step the drops left doing nothing to food (it only moved what was dropped: pouring an empty
    bowl into an empty processor, or from the pot into a spoon of nothing) stays only for what a
    later step needs that it does not merely pass through and ``kitchen`` (the keys of the
    kitchen's objects) does not have; ``not_food`` names the labels that are no food (default:
    ``utensils``)."""
    drop = set(dropped)
    no_food = utensils if not_food is None else not_food
    emptied: set[int] = set()  # id() of the steps the drops left doing nothing to food
    carriers, on_line = line if line is not None else dish_line(steps, goal, utensils)
    mixing = [i for i in on_line if mixes(steps[i].motion)]
    anchor = mixing[-1] if mixing else on_line[0] if on_line else len(steps) - 1
    rename: dict[ObjectKey, FoonObject | None] = {}  # what the tree makes, rewritten; None: dropped
    added: dict[ObjectKey, set[str]] = {}  # labels added into a rewritten object
    result: list[AdaptedStep] = list(prepared)
    for index, step in enumerate(steps):
        changes: list[str] = []
        lost = False  # a drop took one of its inputs
        pairs: list[tuple[FoonObject, FoonObject]] = []  # (as written, as rewritten)
        for given in step.inputs:
            if given.key in rename:
                now = rename[given.key]
                if now is None:
                    changes.append(f"no {given.describe()} (dropped)")
                    lost = True
                    continue
            elif given.label in drop:
                changes.append(f"no {given.describe()} (dropped)")
                lost = True
                continue
            else:
                now = given
            pairs.append((given, now))
        # A utensil that only stood for the one ingredient inside it (validate.required_inputs) is
        # not taken in when that ingredient is no longer: it may never have been made at all.
        # Removing one may leave another without the ingredient that stood for it: to a fixpoint.
        # One that holds an addition now was made by the step that added it, and carries it on.
        stood_for = {o.key for o in step.inputs} - {o.key for o in required_inputs(step.inputs, utensils)}
        while True:
            still = {o.key for o in required_inputs([now for _, now in pairs], utensils)}
            kept = [
                (given, now) for given, now in pairs
                if not (given.key in stood_for and now.key in still and now.key not in added)
            ]
            if len(kept) == len(pairs):
                break
            pairs = kept
        inputs = [now for _, now in pairs]
        new_labels: set[str] = set()
        if index == anchor:
            # The vessel the mixing step works in: where what it makes for the dish is held; a
            # vessel among its outputs holding that food is it (the pot on the stove, never the stove).
            # A non-vessel place of rules/cook_term.facts (the stove) never is.
            vessels = [
                vessel for o in step.outputs
                if o.key in carriers and (vessel := vessel_of(o, no_food)) and vessel not in places("non-vessel")
            ]
            for obj in additions:
                move = (transfers or {}).get((obj.label, tuple(sorted(obj.states))))
                inside = FoonObject(obj.label, obj.states, obj.ingredients, vessels[0]) if vessels else None
                if inside is not None and obj.container != inside.container and inside.key in kitchen:
                    obj = inside  # the kitchen has it in that vessel already: no step puts it there
                elif move is not None and inside is not None and obj.container != inside.container:
                    moved = inside
                    result.append(
                        AdaptedStep(
                            move.unit_id, move.motion, (obj,), (moved,), "added",
                            ((f"puts {obj.describe()} into [{vessels[0]}], as {move.units} unit(s) of the FOON "
                             f"{move.motion} {obj.label} into a container (unit {move.unit_id}: into [{move.destination}])"),),
                        )
                    )
                    obj = moved
                if obj.key not in {i.key for i in inputs}:
                    inputs.append(obj)
                    changes.append(f"added {obj.describe()}")
            new_labels = {obj.label for obj in additions}
        outputs: list[FoonObject] = []
        for output in step.outputs:
            if output.label in drop:
                rename[output.key] = None
                continue
            adds = set(new_labels) if output.key in carriers else set()
            carried = {given.key for given in carried_inputs(output, [given for given, _ in pairs], utensils)}
            for given, now in pairs:
                if given.key in carried:
                    adds |= added.get(now.key, set())
            kept = [x for x in output.ingredients if x not in drop]
            kept += sorted(a for a in adds if a not in kept)
            now = FoonObject(output.label, output.states, tuple(kept), output.container)
            if output.ingredients and not kept:  # all it held was dropped: the vessel as it came in
                same = [i for i in inputs if i.label == output.label]
                now = same[0] if len(same) == 1 else None
            if now is None or now.key != output.key:
                rename[output.key] = now
            if now is None:
                continue
            if adds:
                added[now.key] = added.get(now.key, set()) | adds
            outputs.append(now)
        # Nothing left to do when everything it would make is an input it needs (so is there
        # already); an input that is only stood for by the ingredient inside may never have been made.
        needed_keys = {i.key for i in required_inputs(inputs, utensils)}
        if not outputs or all(o.key in needed_keys for o in outputs):
            continue
        unchanged = tuple(inputs) == step.inputs and tuple(outputs) == step.outputs
        adapted = AdaptedStep(
            step.unit_id,
            step.motion,
            tuple(inputs),
            tuple(outputs),
            "unchanged" if unchanged else "adapted",
            () if unchanged else tuple(changes or _output_changes(step.outputs, outputs)),
        )
        # Emptied: a drop left it doing nothing to food, where it handled food before.
        if not unchanged and lost and passes_food_through(inputs, outputs, no_food) and foods(step.inputs + step.outputs, no_food):
            emptied.add(id(adapted))
        result.append(adapted)
    final_goal = rename.get(goal.key, goal) or goal
    return prune(result, final_goal, emptied, kitchen), final_goal



def _output_changes(before: Sequence[FoonObject], after: Sequence[FoonObject]) -> list[str]:
    was = {o.key for o in before}
    return [f"makes {o.describe()}" for o in after if o.key not in was]


# ---- many recipes --------------------------------------------------------------------------------


def type_text(name: str) -> str:
    """A dish type as compared: lower case, ``_`` and ``-`` read as spaces (queries/adapt/setup.sql's label_text)."""
    return re.sub(r"\s+", " ", re.sub(r"[_-]+", " ", name.lower())).strip()


def dish_types(con: duckdb.DuckDBPyConnection) -> set[str]:
    """The dish types the knowledge base's categories name (as :func:`type_text` writes them), or
    a :class:`FoonkbError` saying how to load them when there are none (before any work)."""
    categories = con.execute(query_text("append/dish_categories.sql")).fetchall()
    types = {type_text(t) for types, _ in categories for t in types}
    if not types:
        raise FoonkbError(
            "the knowledge base has no dish categories (dish_types is empty): load the FOON with its "
            "recipe_category.json (in the folder, or --dishes FILE)"
        )
    return types


def adapt_recipes(
    adapter: Adapter, paths: Iterable[str | Path], progress: bool = False, problems: list[InputError] | None = None
) -> list[Adaptation]:
    """Read every recipe first, then adapt them all. Without ``problems``, a bad file stops the
    run before any work; with it, each bad recipe (unreadable, or of a type no category names) is
    appended there and left out, and the others are adapted. A recipe read twice (the same id,
    type, title and ingredients, in two files) is adapted once."""
    recipes: list[Recipe] = []
    seen: set[tuple[str, str, str | None, tuple[tuple[str, str | None], ...]]] = set()
    for path in recipe_paths(paths):
        try:
            recipe = read_recipe(path)
            adapter.check(recipe)
        except InputError as error:
            if problems is None:
                raise
            problems.append(error)
            continue
        key = (recipe.id, recipe.type, recipe.title, tuple((i.object, i.state) for i in recipe.ingredients))
        if key not in seen:
            seen.add(key)
            recipes.append(recipe)
    return adapter.adapt_many(recipes, progress=progress)
