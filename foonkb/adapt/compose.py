"""The composed design of ``adapt`` (``--design skeleton``, issue 44): a tree made of the recipe's
own ingredients on a dish skeleton, instead of another dish's tree edited forward.

1. **Preparations.** Each listed ingredient is had as :meth:`foonkb.adapt.adapt.Adapter._additions`
   has a lacking one (``queries/adapt/ingredient_nodes.sql``: the kitchen's object, or one made
   from it alone in at most ``max_added_steps`` steps; else what the cook brings, prepared by
   analogy), then prepared to its listed state: an egg in its shell cracked, a food in its peel
   peeled (the FOON's unit for it, else a peeling unit cloned), a food listed cut cut
   (the FOON's unit for that food, else a near cut, else a clone of a FOON cutting unit of a food of
   the same kind whose motion makes that cut, with the food in its place: rules/cook.dl's
   ``clone_source`` over ``queries/adapt/cut_units.sql`` and ``queries/adapt/food_kinds.sql``;
   each step's reason says which, and why);
   a vegetable listed whole (``food cut ... before cooking``) for a cooked mixture chopped so; an
   uncooked staple (``staple``: rice, pasta) cooked in water in its own pot by the FOON's unit for
   it (``queries/adapt/staple_units.sql``), a line of its own that joins the dish cooked (the
   pantry's water, or the recipe's own in a dish of the staple's type: a rice recipe's water).
2. **Skeleton.** The vessel line of the reference dish (the steps on its line,
   :func:`foonkb.adapt.model.dish_line`): the vessel and motion of its first mixing step (combine) and
   of its first heating step with food in it (heat), stripped of the reference's own food. Where
   the dish type must be cooked (``dish type`` in rules/cook_term.facts), or a listed ingredient
   must be cooked (``must cook``, ``raising agent``), and the line has no heating step in a
   vessel, the FOON's most frequent heating unit for the vessel (``queries/adapt/skeleton_units.sql``;
   the pot on the stove, never the stove) is the heat. A mixture moves into a heating vessel other
   than its own by the FOON's most frequent motion giving a mixture there (batter poured); only a
   batter or egg mix (``dish type ... mixed apart``) is: another cooked type heated on the stove
   has its food go straight into the pot, never mixed cold in a bowl or collected on a plate.
3. **Joins by role.** Each prepared ingredient enters the vessel by the FOON's motion for moving
   that food (``queries/adapt/transfers.sql``), else the vessel's most frequent transfer motion
   (a liquid by a ``pouring`` unit, never picked and placed; a solid by a ``placing`` unit, never
   poured; a food in the vessel already taken in by the next step, no entry of its own):
   for a dish that must be cooked, everything but the garnish (``garnish`` role) before the heat,
   must-cook food first and liquids last; for another dish, only what must be cooked goes in
   before the heat, then on into the dish's mixing vessel, where the rest joins it. The garnish enters after the last heat.
   A heat on the stove (``stove vessel``) with a fat entering before it is staged: the fat
   (``fat``; the pantry's oil where a fried dish lists none) into that vessel, heated by the
   FOON's most frequent heating unit there (role ``first heat``), then the aromatics
   (``aromatic``) and raw meat (``browned``) into the hot fat, cooked by that unit (role
   ``browning``), before the rest joins them (a cooked staple last), or its mixture (an
   omelette's egg mix) is poured onto them. Garlic and ginger (``after browning``) enter after the
   meat browned; a fried rice's egg (``scrambled first``) is scrambled there next (role
   ``scramble``), then hard vegetables (``hard vegetable``) cooked (role ``vegetables``) before the
   sauces and the staple; a soup's cream (``finish``) enters after the heat, only warmed (role
   ``warm``); a pancake's syrup (``topping``) goes over the dish served. Each step's output
   holds the ingredients entered so far, so every one reaches the dish.
4. **Finish and serving.** After the heat, the dish's defining finish (``finish``: an omelette
   folded, a soup simmered) by the FOON's unit for that food (``queries/adapt/finish_units.sql``);
   last, the dish served into its vessel (``serve``: a soup into a bowl, the rest onto a plate) by
   the FOON's most frequent unit moving a mixture there.
5. **Nothing unlisted.** No food of the reference enters: only the listed ingredients, what stands
   for them (with its reason) and what their preparations take (the ingredient itself, default
   ingredients); ``pantry`` names the pantry food (rules/cook_term.facts) the tree uses.

Every step is a FOON unit's motion with its objects, marked ``added`` with where it came from, and
the tree is replayed by :func:`foonkb.plan.replay.replay` from the kitchen and what the cook brings.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from foonkb.adapt.analogy import brought_kitchen
from foonkb.adapt.measures import clone_sources
from foonkb.adapt.model import (
    LEFT_OUT,
    MISSING,
    NOT_AN_INGREDIENT,
    UNNAMED,
    Adaptation,
    AdaptedStep,
    AdapterLike,
    Mapping,
    Work,
    cook_states,
    cook_terms,
    dish_line,
    foods,
    in_shell,
    prune,
    reaching_labels,
    vessel_of,
)
from foonkb.foon.model import FoonObject
from foonkb.plan.planner import Step
from foonkb.runtime.errors import FoonkbError
from foonkb.runtime.resources import query_text

# rules/cook.dl's clone_source kind for a generic knife cut cloned from any solid food's unit.
ANY_SOLID = "any solid food"
CUT_UNITS_PER_STATE = 5  # FOON peeling units tried per state when cloning one for a food (cut_units.sql)
# FOON cutting units a clone may come from per cut (cut_units.sql): all of them, so that a food of
# the same kind is among them (rules/cook.dl clone_source chooses).
CLONE_UNITS_PER_STATE = 1000


def _terms(kind: str, cls: str) -> set[str]:
    return {t for k, t, c in cook_terms() if k == kind and c == cls}


def motion_classes(motion: str) -> set[str]:
    """The classes of a motion by its words (rules/cook_term.facts' ``motion``), as cook.dl's motion_class."""
    words = set(motion.split())
    return {c for k, t, c in cook_terms() if k == "motion" and t in words}


def food_roles(label: str) -> set[str]:
    """A food's roles by its whole label, else by its last word, as cook.dl's food_role."""
    roles = {c for k, t, c in cook_terms() if k == "food" and t == label}
    words = label.split()
    if not roles and words:
        roles = {c for k, t, c in cook_terms() if k == "food" and t == words[-1]}
    return roles


def cut_before_cooking(label: str) -> bool:
    """A food a cook cuts before it goes into a cooked mixture (``food cut ... before cooking`` in
    rules/cook_term.facts), by its whole label or its last word (a red onion is an onion)."""
    foods_cut = _terms("food cut", "before cooking")
    return label in foods_cut or (bool(label.split()) and label.split()[-1] in foods_cut)


def must_cook(obj: FoonObject) -> bool:
    """Food not eaten raw (cook.dl's must_cook), in no cooked state."""
    return bool(food_roles(obj.label) & {"must cook", "raising agent", "staple"}) and not cook_states("cooked") & set(obj.states)


def is_fat(obj: FoonObject) -> bool:
    """A fat a cook heats in the pan first (``fat`` in rules/cook_term.facts): by its whole label, or
    an oil by its last word (olive oil); never a food named after one (peanut butter)."""
    words = obj.label.split()
    return obj.label in _terms("food", "fat") or (bool(words) and words[-1] == "oil" and "fat" in food_roles("oil"))


def is_liquid(obj: FoonObject) -> bool:
    """Food a cook pours: of the ``liquid`` role, in a liquid state (rules/cook_term.facts' ``state
    ... liquid``: melted, beaten, cracked), or a mixture holding a liquid."""
    return bool(
        "liquid" in food_roles(obj.label) or cook_states("liquid") & set(obj.states)
        or any("liquid" in food_roles(x) for x in obj.ingredients)
    )


def is_vessel(container: str | None) -> bool:
    return container is not None and container in _terms("place", "vessel")


@dataclass(frozen=True)
class SkeletonUnit:
    """The FOON's most frequent unit of a motion class for food in one vessel (skeleton_units.sql)."""

    motion: str
    units: int
    unit_id: int
    states: tuple[str, ...]


@dataclass
class Composer:
    """What composing needs of the knowledge base, asked once per run of :meth:`Adapter.adapt_many`."""

    adapter: AdapterLike
    units: dict[tuple[str, str], SkeletonUnit]  # (class, vessel) -> unit
    cut_units: dict[str, list[Step]]  # cut state -> the FOON's cutting units that make it, best first
    peel_units: list[Step]  # the FOON's peeling units (a food's peel off), best first, for foods with none of their own
    # Each food's own peeling units (preparations.sql), by (label, sorted states), asked once per run.
    peels: dict[tuple[str, tuple[str, ...]], list[tuple[Step, FoonObject]]] = field(default_factory=dict)
    # The cutting units (cut, unit id, the food it cuts, motion) a clone may come from, and by (food,
    # cut) the ones rules/cook.dl's clone_source allows (unit id, food, kind shared, distance), asked per label once.
    cut_rows: list[tuple[str, int, str, str]] = field(default_factory=list)
    sources: dict[tuple[str, str], list[tuple[int, str, str, int]]] = field(default_factory=dict)
    sourced: set[str] = field(default_factory=set)
    # Each staple's FOON unit that cooks it in a pot (staple_units.sql), by label: the unit as a SkeletonUnit, its vessel.
    staples: dict[str, tuple[SkeletonUnit, str]] = field(default_factory=dict)
    # The FOON's units of a dish's defining finish (finish_units.sql): motion, unit id, food label, vessel, states.
    finishes: list[tuple[str, int, str, str, tuple[str, ...]]] = field(default_factory=list)
    # Each staple's FOON unit that drains it cooked (drain_units.sql), by label: motion, unit id, drainer, states.
    drains: dict[str, tuple[str, int, str, tuple[str, ...]]] = field(default_factory=dict)
    # The FOON's own way on from a reference dish that is an intermediate (forward_dish.sql), by label.
    forwards: dict[str, list[tuple[int, int, str, str, str, tuple[str, ...]]]] = field(default_factory=dict)

    @classmethod
    def of(cls, adapter: AdapterLike, objects: Iterable[FoonObject] = ()) -> Composer:
        con = adapter.con
        classes = [{"word": t, "class": c} for k, t, c in cook_terms() if k == "motion"]
        vessels = sorted(_terms("place", "vessel"))
        units = {
            (c, vessel): SkeletonUnit(motion, n, unit_id, tuple(states))
            for c, vessel, motion, n, unit_id, states in con.execute(
                query_text("adapt/skeleton_units.sql"), {"classes": classes, "vessels": vessels}
            ).fetchall()
        }
        rows = con.execute(
            query_text("adapt/cut_units.sql"),
            {"states": sorted(cook_states("cut")), "motions": sorted(_terms("motion", "cutting")), "per": CLONE_UNITS_PER_STATE},
        ).fetchall()
        steps = adapter.planner.steps(unit_id for _, unit_id, _, _ in rows)
        cut_units: dict[str, list[Step]] = {}
        for state, unit_id, _, _ in rows:
            if unit_id in steps and steps[unit_id] not in cut_units.get(state, []):
                cut_units.setdefault(state, []).append(steps[unit_id])
        peeled = con.execute(
            query_text("adapt/cut_units.sql"),
            {"states": sorted(cook_states("peeled")), "motions": sorted(_terms("motion", "peeling")), "per": CUT_UNITS_PER_STATE},
        ).fetchall()
        peel_steps = adapter.planner.steps(unit_id for _, unit_id, _, _ in peeled)
        composer = cls(adapter, units, cut_units, [peel_steps[u] for _, u, _, _ in peeled if u in peel_steps],
                       cut_rows=[tuple(r) for r in rows if r[1] in steps])
        composer.staples = {
            label: (SkeletonUnit(motion, n, unit_id, tuple(states)), vessel)
            for label, motion, n, unit_id, vessel, states in con.execute(query_text("adapt/staple_units.sql"), {
                "staples": sorted(_terms("food", "staple")), "motions": sorted(_terms("motion", "heating")),
                "cooked": sorted(cook_states("cooked")), "done": sorted(cook_states("in water")),
            }).fetchall()
        }
        composer.finishes = [
            (motion, unit_id, label, vessel, tuple(states))
            for motion, unit_id, label, vessel, states in con.execute(
                query_text("adapt/finish_units.sql"), {"motions": sorted({t for k, t, _ in cook_terms() if k == "finish"})}
            ).fetchall()
        ]
        composer.drains = {
            label: (motion, unit_id, drainer, tuple(states))
            for label, motion, unit_id, drainer, states in con.execute(query_text("adapt/drain_units.sql"), {
                "staples": sorted(_terms("food", "staple")), "cooked": sorted(cook_states("cooked")),
                "drainers": sorted(_terms("place", "drainer")),
            }).fetchall()
        }
        composer.peeling(objects)
        composer.clone_sources(o.label for o in objects)
        return composer

    def clone_sources(self, labels: Iterable[str]) -> dict[tuple[str, str], list[tuple[int, str, str, int]]]:
        """For each food of ``labels``, the FOON cutting units a clone for it may come from, by
        (label, cut): rules/cook.dl's clone_source over the WordNet food kinds of
        queries/adapt/food_kinds.sql (cached; asked once per label)."""
        wanted = sorted(set(labels) - self.sourced - self.adapter.not_food)
        if wanted and self.cut_rows:
            named = sorted(set(wanted) | {label for _, _, label, _ in self.cut_rows})
            kinds = self.adapter.con.execute(query_text("adapt/food_kinds.sql"), {"labels": named}).fetchall()
            self.sources.update(clone_sources(wanted, self.cut_rows, [tuple(k) for k in kinds], self.adapter.con))
        self.sourced.update(wanted)
        return self.sources

    def peeling(self, objects: Iterable[FoonObject]) -> dict[tuple[str, tuple[str, ...]], list[tuple[Step, FoonObject]]]:
        """The FOON's own peeling units of each object in its peel among ``objects`` (cached)."""
        in_peel = cook_states("in peel")
        wanted = sorted({(o.label, tuple(sorted(o.states))) for o in objects if in_peel & set(o.states)} - set(self.peels))
        if wanted:
            found = self.adapter.preparing(wanted, "peeling")
            self.peels.update({key: found.get(key, []) for key in wanted})
        return self.peels

    # ---- preparations ------------------------------------------------------------------------

    def peel(self, obj: FoonObject, own: dict[tuple[str, tuple[str, ...]], list[tuple[Step, FoonObject]]]) -> tuple[AdaptedStep, FoonObject] | None:
        """The step that peels ``obj``, in its peel (``in peel`` in rules/cook_term.facts: unpeeled),
        before it enters: the FOON's own unit for that food (``own``, queries/adapt/preparations.sql),
        else a FOON peeling unit of another food cloned with ``obj`` in its place; its other inputs
        (the peeler) from the kitchen. None when none is had."""
        in_peel = cook_states("in peel")
        kitchen, not_food = self.adapter.kitchen.keys, self.adapter.not_food
        for unit, out in own.get((obj.label, tuple(sorted(obj.states))), []):
            if in_peel & set(out.states) or obj.key not in {i.key for i in unit.inputs}:
                continue
            if any(i.key not in kitchen and not i.is_bare_tool for i in unit.inputs if i.key != obj.key):
                continue
            why = f"peels {obj.describe()} before it enters, as unit {unit.unit_id} of the FOON does"
            return AdaptedStep(unit.unit_id, unit.motion, unit.inputs, unit.outputs, "added", (why,), obj.label), out
        for unit in self.peel_units:
            made = next((o for o in unit.outputs if cook_states("peeled") & set(o.states) and o.label not in not_food), None)
            if made is None:
                continue
            given = [i for i in unit.inputs if i.label == made.label]
            rest = [i for i in unit.inputs if i.label != made.label]
            if len(given) != 1 or any(foods([i], not_food) or (i.key not in kitchen and not i.is_bare_tool) for i in rest):
                continue
            out = FoonObject(obj.label, made.states, obj.ingredients, made.container)
            why = (f"peels {obj.describe()} before it enters: cloned from unit {unit.unit_id} of the FOON, {obj.label} "
                   f"in the place of {made.label} (no unit of the FOON peels {obj.label})")
            outputs = (out, *(o for o in unit.outputs if o is not made and o.label != made.label))
            return AdaptedStep(unit.unit_id, unit.motion, (obj, *rest), outputs, "added", (why,), obj.label), out
        return None

    def clone_cut(self, obj: FoonObject, listed: str) -> tuple[AdaptedStep, FoonObject] | None:
        """A FOON cutting unit that makes ``listed`` (else a near cut) of another food, cloned with
        ``obj`` in that food's place; its other inputs (the knife, the board) from the kitchen. Only
        a unit rules/cook.dl's clone_source allows: the other food of the same kind as ``obj`` (by
        WordNet, the nearest kind first), its motion one that makes that cut (slice for sliced); a
        unit that cuts its food raw never cuts a cooked ``obj`` (fried garlic is not minced)."""
        near = [c for k, t, c in cook_terms() if k == "near cut" and t == listed]
        kitchen = self.adapter.kitchen.keys
        not_food = self.adapter.not_food
        sources = self.clone_sources([obj.label])
        by_id = {u.unit_id: u for units in self.cut_units.values() for u in units}
        cooked = cook_states("cooked")
        for wanted in [listed, *near]:
            for unit_id, other, kind, distance in sources.get((obj.label, wanted), []):
                unit = by_id[unit_id]
                made = next((o for o in unit.outputs if wanted in o.states and o.label == other), None)
                if made is None:
                    continue
                given = [i for i in unit.inputs if i.label == other]
                # The board holding the other food (cutting board containing {dark chocolate}) is
                # the kitchen's empty one, where it has one: the food goes onto it as it is cut.
                rest = [self._emptied(i, other) for i in unit.inputs if i.label != other]
                if len(given) != 1 or any(foods([i], not_food) or (i.key not in kitchen and not i.is_bare_tool) for i in rest):
                    continue
                if cooked & set(obj.states) and not cooked & set(given[0].states):
                    continue
                out = FoonObject(obj.label, (wanted,), obj.ingredients, made.container)
                outputs = [out] + [
                    FoonObject(o.label, o.states, tuple(obj.label if x == other else x for x in o.ingredients), o.container)
                    for o in unit.outputs
                    if o is not made and o.label != other
                ]
                if other == obj.label:  # the FOON cuts this food so, but from another form than the kitchen's
                    why = (f"cuts {obj.describe()} into {out.describe()} before it enters: by unit {unit.unit_id} of the "
                           f"FOON, which cuts {other} so from another form, on the kitchen's")
                else:
                    kin = ("one food (rules/cook_term.facts)" if kind == "the same food"
                           else f"no food of its kind in WordNet has a unit that cuts it so, and a knife cuts {obj.label} "
                                f"as it cuts {other}, both solid foods" if kind == ANY_SOLID
                           else f"one food in WordNet ({kind})" if distance == 0 else f"both kinds of {kind} in WordNet")
                    why = (f"cuts {obj.describe()} into {out.describe()} before it enters: cloned from unit {unit.unit_id} "
                           f"of the FOON, {obj.label} in the place of {other} (no unit of the FOON cuts {obj.label} so; "
                           f"{kin}, and {unit.motion} makes it {wanted})")
                if wanted != listed:
                    why += f"; {wanted} for the listed {listed}, a near cut"
                step = AdaptedStep(unit.unit_id, unit.motion, (obj, *rest), tuple(outputs), "added", (why,), obj.label)
                return step, out
        return None

    def _emptied(self, obj: FoonObject, food: str) -> FoonObject:
        """``obj``, a utensil holding only ``food``, as the kitchen's own of that label holding
        nothing (the same states and container first); else ``obj`` itself."""
        if obj.ingredients != (food,) or obj.label not in self.adapter.not_food:
            return obj
        empty = [o for o in self.adapter.kitchen.objects if o.label == obj.label and not o.ingredients]
        empty.sort(key=lambda o: (o.states != obj.states, o.container != obj.container))
        return empty[0] if empty else obj
    def staple_line(self, obj: FoonObject, listed: FoonObject | None = None) -> tuple[AdaptedStep, FoonObject] | None:
        """An uncooked staple (``staple`` in rules/cook_term.facts: rice, pasta, noodle) cooked in
        water in its own pot, a line of its own before it joins the dish: by the FOON's unit that
        cooks that food in a vessel (staple_units.sql), else the one of its last word's food, else
        the staple's the FOON cooks so most; the water is the kitchen's (pantry) water, or ``listed``,
        the recipe's own water for it, which the cooked staple then holds (it reaches the dish so)."""
        if "staple" not in food_roles(obj.label) or not must_cook(obj) or obj.ingredients or not self.staples:
            return None
        words = obj.label.split()
        found = self.staples.get(obj.label) or (self.staples.get(words[-1]) if words else None)
        other = None
        kin = self.kin_of(obj.label, self.staples) if found is None else None
        if kin is not None:  # penne cooked as linguine is: both kinds of pasta
            other, found = kin[0], self.staples[kin[0]]
        if found is None:
            other, found = max(self.staples.items(), key=lambda kv: (kv[1][0].units, -kv[1][0].unit_id))
        unit, vessel = found
        waters = [o for o in self.adapter.kitchen.objects if o.label in _terms("pantry", "pantry") and "liquid" in food_roles(o.label)
                  and not o.ingredients]
        if not waters and listed is None:
            return None
        water = listed or min(waters, key=lambda o: (o.container != vessel, o.container is not None, len(o.states)))
        states = tuple(s for s in unit.states if s in cook_states("in water")) or ("cooked",)
        cut = tuple(s for s in obj.states if s in cook_states("cut") | cook_states("reduced"))  # broken noodles stay broken
        out = FoonObject(obj.label, (*cut, *states), (water.label,) if listed is not None else (), vessel)
        # Drained where the FOON drains it or a food of its kind (linguine poured into the strainer),
        # unless the recipe's own water cooks it (rice absorbs it).
        drain = None
        if listed is None:
            drain = self.drains.get(obj.label) or (self.drains.get(words[-1]) if words else None)
            drained_as = None
            if drain is None and (near := self.kin_of(obj.label, self.drains)) is not None:
                drained_as, drain = near[0], self.drains[near[0]]
            drainer = next((o for o in self.adapter.kitchen.objects if drain is not None and o.label == drain[2]), None)
            if drainer is None:
                drain = None
        why = (f"cooks {obj.describe()} in water in its own [{vessel}] before it joins the dish, an uncooked staple "
               f"(rules/cook_term.facts): {unit.motion}, as unit {unit.unit_id} of the FOON cooks "
               + (f"{other} (no unit of the FOON cooks {obj.label} so" + (f"; both kinds of {kin[1]} in WordNet)" if kin else ")")
                  if other else obj.label)
               + ("" if listed is not None or drain is not None else
                  f"; not drained: no unit of the FOON drains {obj.label} or a food of its kind")
               + (f"; the recipe's {water.label}" if listed is not None else f"; the pantry's {water.label}"))
        tools = self.tools(unit.unit_id)
        step = AdaptedStep(unit.unit_id, unit.motion, (obj, water, *tools), (out,), "added", (why,), obj.label,
                           takes=(water.label,) if listed is not None else ())
        if drain is None:
            return (step,), out
        motion, unit_id, place, _ = drain
        drained = FoonObject(obj.label, out.states, out.ingredients, place)
        how = f"as unit {unit_id} of the FOON drains " + (f"{drained_as} (a food of its kind)" if drained_as else obj.label)
        drains = AdaptedStep(unit_id, motion, (out, drainer), (drained,), "added",
                             (f"drains {out.describe()} into [{place}] before it joins the dish: {motion}, {how}",), obj.label)
        return (step, drains), drained

    def kin_of(self, label: str, candidates: Iterable[str]) -> tuple[str, str] | None:
        """The candidate sharing the nearest WordNet food kind with ``label``
        (queries/adapt/food_kinds.sql: penne and linguine, both pasta), with that kind; None where none does."""
        others = sorted(set(candidates) - {label})
        if not others:
            return None
        rows = self.adapter.con.execute(query_text("adapt/food_kinds.sql"), {"labels": sorted({label, *others})}).fetchall()
        mine = {kind: steps for x, kind, steps in rows if x == label}
        near = sorted((mine[kind] + steps, x, kind) for x, kind, steps in rows if x != label and kind in mine)
        return (near[0][1], near[0][2]) if near else None

    # ---- the skeleton ------------------------------------------------------------------------

    def unit(self, cls: str, vessel: str) -> SkeletonUnit | None:
        return self.units.get((cls, vessel))

    def entry_unit(self, vessel: str) -> tuple[str, SkeletonUnit]:
        """The FOON unit whose motion puts a food no unit moves itself into ``vessel``: the vessel's
        most frequent transfer, else a bowl's, else the most frequent transfer, mixing or heating
        unit of any vessel (a knowledge base with few units), with the vessel it works in."""
        for key in (("transfer", vessel), ("transfer", "bowl")):
            if key in self.units:
                return key[1], self.units[key]
        for cls in ("transfer", "mixing", "heating"):
            found = [(u.units, -u.unit_id, v, u) for (c, v), u in self.units.items() if c == cls]
            if found:
                _, _, v, u = max(found)
                return v, u
        raise FoonkbError("the knowledge base has no unit that moves, mixes or heats food in a vessel: nothing to compose a tree of")

    def moving(self, vessel: str, cls: str, mixture: bool) -> tuple[str, SkeletonUnit] | None:
        """The FOON's most frequent unit of a moving class (``pouring``, ``placing`` in
        rules/cook_term.facts) that gives food (a mixture) in ``vessel``, else in a bowl."""
        for key in ((f"{cls} mixture" if mixture else cls, vessel), (cls, vessel), (cls, "bowl")):
            if key in self.units:
                return key[1], self.units[key]
        return None

    def mixture_unit(self, vessel: str) -> tuple[str, SkeletonUnit]:
        """The FOON unit that moves a mixture into ``vessel``: its most frequent motion giving a
        mixture there (batter poured into the pan), else :meth:`entry_unit`'s."""
        found = self.units.get(("transfer mixture", vessel))
        return (vessel, found) if found is not None else self.entry_unit(vessel)

    def tools(self, unit_id: int) -> tuple[FoonObject, ...]:
        """The bare tools of a FOON unit (a spoon) the kitchen has: they go with its clone."""
        step = self.adapter.planner.steps([unit_id]).get(unit_id)
        if step is None:
            return ()
        return tuple(i for i in step.inputs if i.is_bare_tool and i.key in self.adapter.kitchen.keys)

    def serving_unit(self, dish_type: str, dish: FoonObject | None) -> tuple[str, SkeletonUnit] | None:
        """Where the dish is served and the FOON's unit that moves a mixture there: the first vessel
        ``serve`` in rules/cook_term.facts lists for the dish type (a soup into a bowl, drinks into a
        glass), else for any dish (``dish``: a plate), that the kitchen has empty and the FOON moves
        a mixture into (its most frequent motion doing so, skeleton_units.sql). None where the dish
        is in that vessel already, or the kitchen or the FOON has none."""
        if dish is None:
            return None
        kind = dish_type.replace("_", " ")
        listed = [t for k, t, c in cook_terms() if k == "serve" and c == kind]
        if not listed:
            listed = [t for k, t, c in cook_terms() if k == "serve" and c == "dish"]
        have = {o.label for o in self.adapter.kitchen.objects if not o.ingredients}
        for vessel in listed:
            if vessel not in have:
                continue
            if dish.container == vessel:
                return None
            found = self.units.get(("transfer mixture", vessel))
            if found is not None:
                return vessel, found
        return None

    def defining_finish(self, recipe: Any, vessel: str | None) -> tuple[str, int, str, tuple[str, ...], str] | None:
        """The dish's defining finish after its heat (``finish`` in rules/cook_term.facts: an omelette
        folded, pancakes flipped, a soup simmered), where the recipe's type or a word of its title
        is the dish the fact names (or its plural): the FOON's first unit of that motion giving that
        food (by its label or last word) in ``vessel``, else in a vessel of the same ``place`` class
        (a pan for a frying pan), as a skeleton step in ``vessel``; None where the FOON has none."""
        if vessel is None:
            return None
        words = {recipe.type.replace("_", " "), *(recipe.title or "").lower().split()}
        places = {c for k, t, c in cook_terms() if k == "place" and t == vessel} - {"vessel"}
        for k, motion, food in cook_terms():
            if k != "finish" or not ({food, food + "s"} & words):
                continue
            found = [(container != vessel, unit_id, container, states) for m, unit_id, label, container, states in self.finishes
                     if m == motion and food in (label, label.split()[-1])
                     and (container == vessel or places & {c for k2, t, c in cook_terms() if k2 == "place" and t == container})]
            if found:
                _, unit_id, container, states = min(found)
                return (motion, unit_id, vessel, states or ("cooked",),
                        f"the FOON's {motion} of {food} in [{container}]: the dish's defining finish (rules/cook_term.facts)")
        return None

    def finish(
        self,
        w: Work,
        references: dict[int, tuple[Step, ...] | None],
        nodes: dict[tuple[str, str | None], Any],
        makeable: dict[int, tuple[Step, ...] | None],
        objects: dict[int, FoonObject],
    ) -> Adaptation:
        a = self.adapter
        recipe, dish = w.recipe, w.dish
        assert dish is not None
        utensils, not_food = a.kitchen.utensils, a.not_food
        mappings = [
            Mapping(i, NOT_AN_INGREDIENT if i.object else UNNAMED, None, None, None, False, "left out")
            for i in recipe.distinct
            if not i.object or i.object in utensils
        ]
        to_add, prepared, brought, _ = a._additions(w, nodes, makeable, objects, mappings)
        # A food in its peel is peeled; a food listed cut, still whole, and no unit of the FOON for
        # it: a cutting unit cloned.
        peels = self.peeling(to_add.values())
        cut = cook_states("cut") | cook_states("reduced")
        whole_cut = _terms("dish type", "cuts whole vegetables")
        for m in mappings:
            if m.object is None or m.how in LEFT_OUT + (MISSING,) or m.object.key not in to_add:
                continue
            now = to_add[m.object.key]
            if cook_states("in peel") & set(now.states) and a.max_added_steps > 0:  # a banana peeled before the blender
                peeling = self.peel(now, peels)
                if peeling is not None:
                    prepared.append(peeling[0])
                    now = to_add[m.object.key] = peeling[1]
            state = m.ingredient.state or ""
            pourable = "liquid" in food_roles(now.label) or now.label in _terms("pantry", "pantry")  # no knife for oil
            if state in cook_states("cut") and not cut & set(now.states) and not in_shell(now) and not pourable and a.max_added_steps > 0:
                clone = self.clone_cut(now, state)
                if clone is not None:
                    prepared.append(clone[0])
                    to_add[m.object.key] = clone[1]
            elif (state in cook_states("listed whole") and recipe.type.replace("_", " ") in whole_cut
                  and cut_before_cooking(now.label) and not cut & set(now.states)
                  and not in_shell(now) and not pourable and a.max_added_steps > 0):
                # A whole carrot into the soup: a cook chops it, as a listed cut (rules/cook_term.facts).
                chop = a._cut(now, "chopped") or self.clone_cut(now, "chopped")
                if chop is not None:
                    why = f"chopped: a cook cuts a whole {now.label} before it goes into the {recipe.type.replace('_', ' ')}"
                    prepared.append(replace(chop[0], changes=(*chop[0].changes, why)))
                    to_add[m.object.key] = chop[1]
        # Which ingredient each preparation step is for: the label it makes (the JSON's preparation).
        entering = {key: obj for key, obj in to_add.items()}
        labels = {m.object.key: m.object.label for m in mappings if m.object is not None}
        for n, s in enumerate(prepared):
            if not s.prepares:
                made = next((o for o in entering.values() if o in s.outputs), None)
                label = next((labels[k] for k, o in entering.items() if o is made), "")
                why = s.changes or ((f"makes {made.describe()} before it enters, as unit {s.unit_id} of the FOON does",) if made else ())
                prepared[n] = replace(s, prepares=label, changes=why)

        # One food enters once: two listed forms of one label (garlic minced, garlic ground) enter
        # as the one prepared furthest (cut, else as had), and both reach the dish by it.
        by_label: dict[str, FoonObject] = {}
        for obj in entering.values():
            had = by_label.get(obj.label)
            if had is None or (cut & set(obj.states) and not cut & set(had.states)):
                by_label[obj.label] = obj
        for n, m in enumerate(mappings):
            now = entering.get(m.object.key) if m.object is not None else None
            if now is not None and by_label[now.label] is not now:
                one = by_label[now.label]
                mappings[n] = replace(
                    m, object=one, state_listed=(m.ingredient.state or "") in one.states,
                    note="; ".join(x for x in (m.note, f"one food with {one.describe()}, which enters once") if x),
                )
        # An uncooked staple (rice, pasta) is cooked in water in its own pot first, then joins the
        # dish's line cooked, from that pot (never raw rice into a stir-fry without liquid).
        # In a dish named for its staple (rice, noodle), the recipe's own water is the staple's.
        boiled: list[FoonObject] = []
        kind = recipe.type.replace("_", " ")
        for label, obj in list(by_label.items()):
            words = label.split()
            water = next((o for x, o in by_label.items() if x in _terms("pantry", "pantry") and "liquid" in food_roles(x)
                          and not o.ingredients), None) if kind in (label, words[-1] if words else label) else None
            line = self.staple_line(obj, water) if a.max_added_steps > 0 else None
            if line is not None:
                prepared.extend(line[0])
                by_label[label] = line[1]
                boiled.append(line[1])
                if water is not None:
                    del by_label[water.label]
        reference = references.get(dish.object_id) or ()
        # A syrup on pancakes (`topping` of rules/cook_term.facts, by a word of the recipe's title)
        # goes over the served dish, never into the batter.
        title = set((recipe.title or "").lower().split())
        toppings = [o for label, o in by_label.items()
                    if {c for k, t, c in cook_terms() if k == "topping" and t in (label, label.split()[-1] if label else label)} & title]
        plan = self._skeleton(reference, dish.dish, recipe.type, [o for o in by_label.values() if o not in toppings],
                                   recipe.title)
        # The dish is named by its type (a soup), or "bread dish" where a listed food has that name.
        kind = recipe.type.replace("_", " ")
        if kind in by_label or kind in {m.ingredient.object for m in mappings}:
            kind += " dish"
        steps: list[AdaptedStep] = list(prepared)
        skeleton: list[dict[str, Any]] = []
        current: FoonObject | None = None
        waiting: list[FoonObject] = []  # in the dish's vessel already (water kept in the pot): no entry step

        def enter(obj: FoonObject, vessel: str, here: bool = False, note: str = "") -> None:
            nonlocal current
            if obj.container == vessel and not here:  # in the vessel already: the next step takes it in
                waiting.append(obj)
                return
            # What the step makes holds what it takes in: the line so far, what waited there, the food.
            names = (*(current.ingredients if current is not None else ()), *(o.label for o in waiting), obj.label)
            made = FoonObject(kind, current.states if current is not None else (), names, vessel)
            move = a._transfers.get((obj.label, tuple(sorted(obj.states))))
            liquid = is_liquid(obj)
            poured = self.moving(vessel, "pouring", bool(obj.ingredients)) if liquid else None
            if move is not None and not (liquid and "pouring" not in motion_classes(move.motion) and poured):
                motion, unit_id, why = move.motion, move.unit_id, (
                    f"puts {obj.describe()} into [{vessel}], as {move.units} unit(s) of the FOON {move.motion} "
                    f"{obj.label} into a container (unit {move.unit_id})")
            elif move is not None and poured is not None:
                into, pour = poured
                motion, unit_id, why = pour.motion, pour.unit_id, (
                    f"puts {obj.describe()} into [{vessel}] by pouring, a liquid, as {pour.units} unit(s) of the FOON "
                    f"{pour.motion} food into [{into}] (unit {pour.unit_id}; the FOON's {move.motion} of {obj.label} "
                    "is no way to move a liquid)")
            else:
                into, fallback = poured or (None if liquid else self.moving(vessel, "placing", False)) or self.entry_unit(vessel)
                motion, unit_id, why = fallback.motion, fallback.unit_id, (
                    f"puts {obj.describe()} into [{vessel}], as {fallback.units} unit(s) of the FOON {fallback.motion} "
                    f"food into [{into}] (unit {fallback.unit_id}; none moves {obj.label} itself)")
            if note:
                why += f"; {note}"
            inputs = (obj,) + ((current,) if current is not None else ()) + tuple(waiting)
            takes = tuple(labels_of.get(o.key, o.label) for o in waiting)
            waiting.clear()
            steps.append(AdaptedStep(unit_id, motion, inputs, (made,), "added", (why,), enters=labels_of.get(obj.key, obj.label),
                                     takes=takes))
            current = made

        labels_of = {obj.key: labels[k] for k, obj in entering.items() if k in labels}

        def settle() -> None:
            # A line that food in its vessel already would begin (the cracked egg in the bowl) begins
            # with the next food that enters; where none does, that food enters by a step of its own.
            if current is None and waiting:
                first = waiting.pop(0)
                enter(first, first.container or plan.mix_vessel, here=True)

        def skeleton_step(
            role: str, spec: tuple[str, int, str, tuple[str, ...], str], tools: Sequence[FoonObject], vessel: str | None = None,
            joins: FoonObject | None = None, note: str = "",
        ) -> None:
            nonlocal current
            settle()
            assert current is not None
            motion, unit_id, own_vessel, states, source = spec
            vessel = vessel or own_vessel
            held = (*joins.ingredients, *current.ingredients) if joins is not None else current.ingredients
            held = tuple(dict.fromkeys((*held, *(o.label for o in waiting))))
            made = FoonObject(kind, states, held, vessel)
            why = f"{role}: {motion} the recipe's food in [{vessel}] (unit {unit_id}: {source})"
            if waiting:
                why += f", with {', '.join(o.describe() for o in waiting)} there already"
            if note:
                why += f"; {note}"
            takes = tuple(labels_of.get(o.key, o.label) for o in waiting)
            inputs = (current, *((joins,) if joins is not None else ()), *waiting, *tools)
            steps.append(AdaptedStep(unit_id, motion, inputs, (made,), "added", (why,), takes=takes))
            waiting.clear()
            skeleton.append({"step": len(steps), "role": role, "motion": motion, "unit_id": unit_id, "vessel": vessel, "from": source})
            current = made

        # Staged on the stove: the fat into the heating vessel and heated first; then the aromatics
        # and the raw meat go into the hot fat and are browned (onion sweated, beef browned); the rest
        # joins them there, or their mixture is poured onto them.
        staged: FoonObject | None = None
        if plan.stage and plan.heat is not None and plan.first_heat is not None:
            fats = [o for o in plan.stage if o is plan.pantry_fat or is_fat(o)]
            for obj in fats:
                note = "the recipe lists no fat and the dish is fried: the pantry's oil (rules/cook_term.facts)" \
                    if obj is plan.pantry_fat else ""
                enter(obj, plan.heat[2], note=note)
            browned = [o for o in plan.stage if not any(o is f for f in fats)]
            skeleton_step("first heat", plan.first_heat, self.tools(plan.first_heat[1]), plan.heat[2],
                          note="the fat heated before the food goes in" if browned else "")
            for obj in browned:
                enter(obj, plan.heat[2])
            if browned:
                skeleton_step("browning", plan.first_heat, self.tools(plan.first_heat[1]), plan.heat[2],
                              note=f"{', '.join(o.label for o in browned)} cooked in the hot fat before the rest goes in")
            if plan.mix_vessel != plan.heat[2]:  # the egg mix beaten in the bowl, poured onto the hot butter
                staged, current = current, None
        own_pot = "from its own pot, where it was cooked"
        for obj in plan.before:
            boil = any(obj is b for b in boiled)
            enter(obj, plan.mix_vessel, here=boil, note=own_pot if boil else "")
            # The fried rice's egg scrambled in the hot fat, the carrot fried, before the rest joins.
            for role, group, why in (("scramble", plan.scrambled, "scrambled in the hot fat before the rest goes in"),
                                     ("vegetables", plan.hard, "cooked before the sauces and the staple go in")):
                if group and obj is group[-1] and plan.first_heat is not None:
                    skeleton_step(role, plan.first_heat, self.tools(plan.first_heat[1]), plan.mix_vessel,
                                  note=f"{', '.join(o.label for o in group)} {why} (rules/cook_term.facts)")
        # A motion that heats and mixes (cook and stir) combines as it heats: no combine of its own
        # before a heat, and none that would heat twice.
        settle()
        if plan.mix is not None and len(plan.before) > 1 and (
            plan.heat is None or ("mixing" not in motion_classes(plan.heat[0]) and "heating" not in motion_classes(plan.mix[0]))
        ):
            skeleton_step("combine", plan.mix, self.tools(plan.mix[1]), plan.mix_vessel)
        if plan.heat is not None and current is not None:
            if current.container != plan.heat[2] and plan.into is not None:  # the FOON's own: batter poured into the pan
                motion, unit_id, vessel, _, source = plan.into
                skeleton_step("transfer", (motion, unit_id, vessel, current.states, source), self.tools(unit_id), joins=staged)
            elif current.container != plan.heat[2]:  # the batter poured into the baking pan, then baked
                into, move = self.mixture_unit(plan.heat[2])
                source = f"the FOON's most frequent {move.motion} of a mixture into [{into}]"
                skeleton_step("transfer", (move.motion, move.unit_id, plan.heat[2], current.states, source), (), joins=staged)
            chain = plan.chain or [plan.heat]
            for spec in chain:  # flipped, then cooked: each of the FOON's own units
                skeleton_step("heat", spec, self.tools(spec[1]))
            defining = self.defining_finish(recipe, current.container if current is not None else None)
            if defining is not None and defining[0] not in {spec[0] for spec in chain}:  # the omelette folded, the soup simmered
                skeleton_step("finish", defining, self.tools(defining[1]))
        if plan.finish is not None and current is not None:  # cooked, then on into the salad bowl
            into, move = self.mixture_unit(plan.finish)
            skeleton_step("transfer", (move.motion, move.unit_id, plan.finish, current.states,
                                       f"the FOON's most frequent {move.motion} of a mixture into [{into}]"), ())
        settle()
        for n, obj in enumerate(plan.after):
            boil = any(obj is b for b in boiled)
            enter(obj, current.container if current is not None and current.container else plan.mix_vessel,
                  here=boil, note=own_pot if boil else "")
            if plan.heat is not None and current is not None and n == len(plan.warmed) - 1:  # the cream in, warmed
                skeleton_step("warm", plan.heat, self.tools(plan.heat[1]), note=(
                    f"{', '.join(o.label for o in plan.warmed)} in after the heat, only warmed (rules/cook_term.facts' finish)"))
        if plan.finish is not None and plan.mix is not None and len(plan.after) > 1:
            skeleton_step("combine", plan.mix, self.tools(plan.mix[1]), plan.finish)
        if waiting and current is not None:  # nothing followed to take it in: stirred in where it is
            vessel = current.container or plan.mix_vessel
            found = self.unit("mixing mixture", vessel) or self.unit("mixing", vessel)
            if found is not None:
                source = f"the FOON's most frequent mixing unit in [{vessel}]"
                skeleton_step("combine", (found.motion, found.unit_id, vessel, current.states, source), self.tools(found.unit_id))
            else:  # no mixing unit there: it enters as any other food
                late = list(waiting)  # not among current's ingredients yet: each enters now
                waiting.clear()
                for obj in late:
                    enter(obj, vessel, here=True)
        settle()
        served = self.serving_unit(recipe.type, current)
        if served is not None and current is not None:  # the soup ladled into a bowl, the rest onto a plate
            vessel, move = served
            skeleton_step("serve", (move.motion, move.unit_id, vessel, current.states,
                                    f"the FOON's most frequent {move.motion} of a mixture into [{vessel}]"), (),
                          note=f"the dish served into [{vessel}], where a cook serves a {recipe.type.replace('_', ' ')} "
                               "(rules/cook_term.facts' serve)")
        for obj in toppings:  # the maple syrup poured over the pancakes served
            if current is not None:
                enter(obj, current.container or plan.mix_vessel,
                      note=f"a topping over the {recipe.type.replace('_', ' ')} served, never in it before the heat "
                           "(rules/cook_term.facts' topping)")
        goal = current
        if goal is None:  # nothing could be had: no tree
            problem = "no listed ingredient can be had from the kitchen or brought by the cook"
            return Adaptation(
                recipe, a.strategy, dish, len(reference), (), None, tuple(self._ordered(recipe, mappings)), (), None, problem,
                level=a.level, kitchen=a.kitchen, design="skeleton",
            )
        result_steps = prune(steps, goal)
        kitchen = brought_kitchen(a.kitchen, brought)
        result = a._replay(result_steps, goal, recipe, kitchen)
        reaching = reaching_labels(mappings, result_steps, goal, not_food)
        unreached = tuple(dict.fromkeys(
            label for m in mappings
            if m.how not in LEFT_OUT + (MISSING,) and (label := m.standing_label) is not None and label not in reaching
        ))
        pantry = _terms("pantry", "pantry")
        used = sorted({x for s in result_steps for o in s.inputs for x in (o.label, *o.ingredients) if x in pantry})
        return Adaptation(
            recipe, a.strategy, dish, len(reference), result_steps, goal, tuple(self._ordered(recipe, mappings)), (), result,
            level=a.level, brought=tuple(dict.fromkeys(o for o in brought if o.key not in a.kitchen.keys)),
            kitchen=a.kitchen, unreached=unreached, design="skeleton", skeleton=tuple(skeleton), pantry=tuple(used),
        )

    @staticmethod
    def _ordered(recipe: Any, mappings: list[Mapping]) -> list[Mapping]:
        order = {id(i): n for n, i in enumerate(recipe.distinct)}
        return sorted(mappings, key=lambda m: order[id(m.ingredient)])

    def _skeleton(
        self, reference: Sequence[Step], dish: FoonObject, dish_type: str, entering: list[FoonObject],
        title: str | None = None,
    ) -> _Plan:
        """The vessel line: where the food is combined and heated, and which food enters before the
        heat and which after (see the module documentation)."""
        a = self.adapter
        mix, heat = line_vessels(reference, dish, a.kitchen.utensils, a.not_food)
        kind = dish_type.replace("_", " ")
        cooked_type = kind in _terms("dish type", "must be cooked")
        needs_heat = cooked_type or any(must_cook(o) for o in entering)
        mix_vessel = gather_vessel(mix, heat, dish)
        stove = _terms("place", "stove vessel")
        # A cooked dish that is no batter or egg mix (`dish type ... mixed apart`) is cooked in one
        # vessel: its food goes straight into the pot, never mixed cold in a bowl (or collected on a
        # plate) and poured in.
        one_vessel = cooked_type and kind not in _terms("dish type", "mixed apart")
        into: LineStep | None = None
        chain: list[LineStep] = []
        forward = self.forward(dish.label) if needs_heat and heat is None else []
        if forward:
            # The reference is an intermediate the FOON goes on to cook (pancake batter poured into
            # the pan, flipped, cooked): its own units are the move and the heat.
            unit_id, _, motion, vessel, _, _ = forward[0]
            into = (motion, unit_id, vessel, (), f"the FOON's own way on from {dish.label}: into [{vessel}]")
            chain = [(m, u, v, states or ("cooked",), f"the FOON's own way on from {dish.label}: {x} ({', '.join(states)}) in [{v}]")
                     for u, _, m, v, x, states in forward[1:]]
            heat = chain[-1]
        if needs_heat and heat is None:
            vessels: tuple[str, ...] = (mix_vessel, "pot") if not one_vessel or mix_vessel in stove else ("pot", mix_vessel)
            ovens: list[str] = []
            if kind in _terms("dish type", "baked") and mix_vessel not in stove:
                # A bread or cake is baked in the oven's vessel (a batter baked there will do), never
                # heated in its bowl or a pot (`place ... oven vessel`, in the order listed); toast
                # in a pan stays in the pan.
                ovens = [t for k, t, c in cook_terms() if k == "place" and c == "oven vessel"]
                vessels = (*ovens, *vessels)
            for vessel in vessels:
                found = self.unit("heating", vessel) or (self.unit("heating mixture", vessel) if vessel in ovens else None)
                if found is not None:
                    cooked = tuple(s for s in found.states if s in cook_states("cooked")) or ("cooked",)
                    heat = (found.motion, found.unit_id, vessel, cooked, f"the FOON's most frequent heating unit in [{vessel}]")
                    break
        if not needs_heat:
            heat = None
            into, chain = None, []
        if heat is not None and heat[2] in stove and self.fried(title, heat[0]):
            heat = self.frying_heat(heat)
        if one_vessel and heat is not None and heat[2] in stove and mix_vessel != heat[2]:
            mix_vessel = heat[2]  # the soup's food straight into the pot on the stove
            found = self.unit("mixing", mix_vessel)
            mix = (found.motion, found.unit_id, mix_vessel, ("mixed",), f"the FOON's most frequent mixing unit in [{mix_vessel}]") \
                if found is not None else None
        elif heat is not None and mix_vessel != heat[2] and mix_vessel in _terms("place", "serving"):
            mix_vessel = "bowl"  # a batter is mixed in a bowl, never collected on a plate to be poured into the pan
            found = self.unit("mixing", mix_vessel)
            mix = (found.motion, found.unit_id, mix_vessel, ("mixed",), f"the FOON's most frequent mixing unit in [{mix_vessel}]") \
                if found is not None else None
        if mix is None:
            found = self.unit("mixing", mix_vessel)
            if found is not None:
                mix = (found.motion, found.unit_id, mix_vessel, ("mixed",), f"the FOON's most frequent mixing unit in [{mix_vessel}]")
        finish = None
        if heat is not None and not cooked_type:
            finish = mix_vessel  # the rest joins what was cooked there (potatoes boiled, then dressed in the bowl)
            mix_vessel = heat[2]  # what must be cooked goes into the heating vessel
        garnish = [o for o in entering if "garnish" in food_roles(o.label) and not must_cook(o)]
        rest = [o for o in entering if o not in garnish]
        if heat is None:
            before, after = rest + garnish, []
        elif cooked_type:
            # Cream or milk in a soup (`food ... finish` for a `dish type ... finished`) goes in
            # after the simmer and is only warmed (finish()'s `warm` step), never boiled with it.
            late = [o for o in rest if "finish" in food_roles(o.label) and kind in _terms("dish type", "finished")]
            before, after = [o for o in rest if o not in late], late + garnish
        else:
            before = [o for o in rest if must_cook(o)]
            after = [o for o in rest if not must_cook(o)] + garnish
        if heat is not None and not before:  # nothing to heat: heat what enters first
            before, after = after[:1], after[1:]
        # Must-cook food first, liquids last before the heat, and a cooked staple (boiled in its own
        # pot, or had cooked) after them: the pasta joins the sauce.
        before.sort(key=lambda o: (
            "staple" in food_roles(o.label) and bool(cook_states("cooked") & set(o.states)), not must_cook(o),
            "liquid" in food_roles(o.label)))
        # A heat on the stove (the pot, the pan) with a fat entering before it: the fat and the
        # aromatics go into that vessel first and are heated by the FOON's most frequent heating
        # unit there, before the rest joins; never the fat into the egg mix.
        # In a dish cooked in that one vessel, the raw meat and fish (`browned`) go into the hot fat
        # with the aromatics and are browned before the liquids go in; where the recipe lists no fat
        # and the dish is fried (meat to brown, or a `frying` heat), the pantry's oil is the fat.
        stage: list[FoonObject] = []
        scrambled: list[FoonObject] = []
        hard: list[FoonObject] = []
        first_heat = None
        pantry_fat = None
        # Never a batter baked (`dish type ... baked`: a cake, a bread): its melted butter goes into
        # the batter, not heated in the cake pan on the stove.
        if heat is not None and heat[2] in stove and "heating" in motion_classes(heat[0]) and kind not in _terms("dish type", "baked"):
            fats = [o for o in before if is_fat(o)]
            aromatics = [o for o in before if o not in fats and "aromatic" in food_roles(o.label) and not must_cook(o)]
            browned = [o for o in before if "browned" in food_roles(o.label) and must_cook(o)] if mix_vessel == heat[2] else []
            if not fats and (browned or (aromatics and "frying" in motion_classes(heat[0]))):
                pantry_fat = self.pantry_fat()
                fats = [pantry_fat] if pantry_fat is not None else []
            # Garlic and ginger (`food ... after browning`) go in after the meat browned, never
            # through the browning (the onion may go with the meat).
            after_browning = [o for o in aromatics if "after browning" in food_roles(o.label)] if browned else []
            aromatics = [o for o in aromatics if o not in after_browning] + browned
            others = [o for o in before if o not in fats and o not in aromatics and o not in after_browning]
            # In a fried rice or stir-fry (`dish type ... scrambles egg`) the egg (`scrambled first`)
            # is scrambled in the hot fat before anything else goes in; hard vegetables (carrot,
            # broccoli: `hard vegetable`) are cooked there before the sauces and the cooked staple.
            if mix_vessel == heat[2]:
                scrambled = [o for o in others if "scrambled first" in food_roles(o.label)
                             and kind in _terms("dish type", "scrambles egg")]
                hard = [o for o in others if "hard vegetable" in food_roles(o.label) and o not in scrambled]
                rest_after = [o for o in others if o not in scrambled and o not in hard]
                others = scrambled + hard + rest_after
                hard = hard if rest_after else []
            if fats and (others or browned):
                found = self.unit("heating", heat[2])
                if found is not None:
                    cooked = tuple(s for s in found.states if s in cook_states("cooked")) or ("cooked",)
                    first_heat = (found.motion, found.unit_id, heat[2], cooked, f"the FOON's most frequent heating unit in [{heat[2]}]")
                else:
                    first_heat = heat
                stage, before = fats + aromatics, after_browning + others
            else:
                pantry_fat = None
                scrambled, hard = [], []
        warmed = [o for o in after if "finish" in food_roles(o.label) and kind in _terms("dish type", "finished")] \
            if cooked_type and heat is not None else []
        return _Plan(mix_vessel, mix, heat, before, after, finish if after and finish != mix_vessel else None, stage, first_heat,
                     pantry_fat, warmed, scrambled, hard, into, chain)

    @staticmethod
    def fried(title: str | None, motion: str) -> bool:
        """A fried dish: its title says so (``title word ... fried`` in rules/cook_term.facts: fried,
        stir-fry), or its heat is a ``frying`` motion."""
        words = _terms("title word", "fried")
        text = (title or "").lower()
        said = set(text.replace(",", " ").split()) & words or any(" " in w and w in text for w in words)
        return bool(said) or "frying" in motion_classes(motion)

    def frying_heat(self, heat: LineStep) -> LineStep:
        """A fried dish's heat in a frying vessel (``place ... frying vessel``: wok, frying pan,
        skillet, in the order listed) the kitchen has, by the FOON's most frequent heating unit
        there; ``heat`` itself where it is in one already, or the kitchen has none with such a unit."""
        order = [t for k, t, c in cook_terms() if k == "place" and c == "frying vessel"]
        if heat[2] in order:
            return heat
        have = {o.label for o in self.adapter.kitchen.objects}
        for vessel in order:
            found = self.unit("heating", vessel)
            if vessel in have and found is not None:
                cooked = tuple(s for s in found.states if s in cook_states("cooked")) or heat[3]
                return (found.motion, found.unit_id, vessel, cooked,
                        f"the FOON's most frequent heating unit in [{vessel}], a fried dish in a frying vessel, not [{heat[2]}]")
        return heat

    def forward(self, label: str) -> list[tuple[int, int, str, str, str, tuple[str, ...]]]:
        """The FOON's own chain on from food of ``label`` (queries/adapt/forward_dish.sql: pancake
        batter poured into [pan], flipped, cooked): rows of (unit id, position, motion, vessel,
        label, states), the move first; empty where the FOON goes on from it to no cooked food."""
        if label not in self.forwards:
            rows = self.adapter.con.execute(query_text("adapt/forward_dish.sql"), {
                "label": label, "vessels": sorted(_terms("place", "vessel")), "cooked": sorted(cook_states("cooked")),
            }).fetchall()
            self.forwards[label] = [(unit_id, pos, motion, vessel, made, tuple(states))
                                    for _, pos, unit_id, motion, vessel, made, states in rows]
        return self.forwards[label]

    def pantry_fat(self) -> FoonObject | None:
        """The kitchen's pantry oil (a ``pantry`` food of rules/cook_term.facts that is a ``fat``), in
        the order the pantry lists them, for a fried dish whose recipe lists no fat."""
        order = [t for k, t, c in cook_terms() if k == "pantry" and c == "pantry"]
        have = [o for o in self.adapter.kitchen.objects if not o.ingredients and o.label in order and is_fat(o)]
        have.sort(key=lambda o: (order.index(o.label), "liquid" not in o.states))
        return have[0] if have else None


LineStep = tuple[str, int, str, tuple[str, ...], str]  # motion, unit id, vessel, states, where from


def line_vessels(
    reference: Sequence[Step], dish: FoonObject, utensils: frozenset[str], not_food: Collection[str]
) -> tuple[LineStep | None, LineStep | None]:
    """The reference dish's first mixing step (combine) and first heating step (heat) on its line
    that have food among their inputs and give it in a vessel: what the skeleton takes of it
    (:meth:`Composer._skeleton`), and what ``adapt`` judges a reference by (queries/adapt/reference_refusals.sql)."""
    mix: LineStep | None = None
    heat: LineStep | None = None
    if reference:
        carriers, on_line = dish_line(reference, dish, utensils)
        for i in on_line:
            step = reference[i]
            classes = motion_classes(step.motion)
            vessels = [v for o in step.outputs if o.key in carriers and is_vessel(v := vessel_of(o, not_food))]
            if not vessels or not foods(step.inputs, not_food):
                continue
            states = next((o.states for o in step.outputs if o.key in carriers and o.label not in not_food), ())
            source = f"the reference dish's line ({dish.label})"
            if "mixing" in classes and mix is None:
                mix = (step.motion, step.unit_id, vessels[0], ("mixed",), source)
            if "heating" in classes and heat is None:
                cooked = tuple(s for s in states if s in cook_states("cooked")) or ("cooked",)
                heat = (step.motion, step.unit_id, vessels[0], cooked, source)
    return mix, heat


def gather_vessel(mix: LineStep | None, heat: LineStep | None, dish: FoonObject) -> str:
    """Where the skeleton gathers the recipe's food: the line's combine vessel, else the dish's own
    vessel, else the line's heating vessel, else a bowl."""
    if mix is not None:
        return mix[2]
    return dish.container if is_vessel(dish.container) else heat[2] if heat is not None else "bowl"  # type: ignore[return-value]


@dataclass
class _Plan:
    mix_vessel: str
    mix: tuple[str, int, str, tuple[str, ...], str] | None  # motion, unit id, vessel, states, where from
    heat: tuple[str, int, str, tuple[str, ...], str] | None
    before: list[FoonObject]
    after: list[FoonObject]
    finish: str | None = None  # a dish not cooked as a whole: the vessel what was cooked goes on into
    stage: list[FoonObject] = field(default_factory=list)  # the fat and the aromatics, heated first on the stove
    first_heat: tuple[str, int, str, tuple[str, ...], str] | None = None  # the heat that cooks them
    pantry_fat: FoonObject | None = None  # the pantry's oil, staged where the recipe lists no fat
    warmed: list[FoonObject] = field(default_factory=list)  # cream in a soup: in after the heat, then only warmed
    scrambled: list[FoonObject] = field(default_factory=list)  # a fried rice's egg: scrambled in the hot fat first
    hard: list[FoonObject] = field(default_factory=list)  # carrot, broccoli: cooked before the sauces and the staple
    into: tuple[str, int, str, tuple[str, ...], str] | None = None  # the FOON's own move into the heat's vessel (forward_dish.sql)
    chain: list[tuple[str, int, str, tuple[str, ...], str]] = field(default_factory=list)  # its own heating units, in order


def own_ingredients(work: Sequence[Work]) -> None:
    """Every listed ingredient is had on its own (composed from the kitchen), not from the
    reference dish's tree: each is lacking, nothing stands in from the tree."""
    for w in work:
        w.lacking = [(i, *w.named[id(i)]) for i in w.wanted]
        w.mappings = []
        w.fallback = {}
        w.in_tree = {}

