"""Plan stage: task trees for a goal, by the queries under ``queries/plan/``.

Six strategies, each a candidates query (``queries/plan/candidates/<strategy>.sql``):

* ``paper-idfs``, ``paper-h1``, ``paper-h2``: the seed paper's searches exactly
  (``../shared/docs/reference-semantics.md``): every producer of an object is a candidate, so the
  tree may ask for an object no earlier step made, or loop;
* ``idfs``, ``h1``, ``h2`` (the default family): the same preferences among the feasible units that
  make the object in the fewest rounds (the derived ``depth``), so each step needs only shallower
  objects and the tree replays in depth order.

Three more strategies are optimal, not greedy (:mod:`foonkb.plan.optimal`): ``fewest-units``,
``most-reliable`` and ``fewest-inputs`` ask clingo (``rules/optimal_tree.lp``) for the provably
best tree over the goal's backward closure, and write it in rounds within the tree. With a human
helper (:class:`foonkb.plan.optimal.HumanHelper`), ``with-human`` (the fewest human steps for a plan
that meets a success threshold) and ``most-reliable`` with a cap on human steps choose the tree and
who does each step together; each step then says who does it (``Step.by``).

``choice.sql`` keeps one unit per object and strategy (``foonkb derive`` stores it, through
:func:`store_choices`); ``tree.sql`` closes over "chosen unit, then its required inputs" from the
goal down to kitchen items. A goal the kitchen cannot reach gets no tree under the
default family: :func:`foonkb.plan.additions.fewest_additions` explains it instead.

Which solver answers a strategy is :mod:`foonkb.plan.dispatch`'s choice; the records (goal, step,
tree) are :mod:`foonkb.plan.trees`. This module only assembles; it never checks its own trees.
:mod:`foonkb.plan.replay` does, and the CLI calls a tree valid only when that independent replay
succeeds.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import replace

import duckdb

from foonkb.foon.json_form import decode_json, parse_object_text
from foonkb.foon.model import FoonObject, ObjectKey
from foonkb.plan.additions import Additions, fewest_additions
from foonkb.plan.dispatch import tree_units
from foonkb.plan.optimal import HUMAN, HumanHelper
from foonkb.plan.replay import Kitchen, kitchen_from_database
from foonkb.plan.strategies import (
    DEFAULT_TIME_LIMIT,
    FULL_DETAIL,
    GREEDY_STRATEGIES,
    LEVELS,
    PAPER_STRATEGIES,
    STRATEGIES,
    WITH_HUMAN,
)
from foonkb.plan.trees import Goal, Step, TaskTree, read_objects
from foonkb.runtime.database import refuse_record_table_impostor, table_names
from foonkb.runtime.errors import FoonkbError
from foonkb.runtime.freshness import derivation_stale
from foonkb.runtime.resources import closure_rows, query_text

# Relations of rules/reachability.dl the plan queries read, and the choice tables derive stores.
CHOICE_TABLES = ("choice", "required_input")
# Below this many units, store_choices fills the choice table for all six strategies in one
# statement: at 1x (2,376 units) 0.030 s against 0.045 s for six; at a million units one group
# over every strategy's candidates (7.7 million rows) would hold them all at once, which the
# per-strategy statements never do.
CHOICES_AT_ONCE_BELOW = 100_000
DERIVED_TABLES = ("required", "produces", "reachable", "depth", "unit_depth", "blocked") + CHOICE_TABLES


def store_choices(con: duckdb.DuckDBPyConnection) -> None:
    """Create the ``choice`` table of every strategy and ``required_input`` (``queries/plan/choice.sql``).

    ``foonkb derive`` calls this, inside its transaction, after storing the rules' outputs: the
    choices depend only on those, and planning one goal then reads them instead of recomputing
    every object's choice (the difference between 0.3 s and 0.1 s on a 100x network).
    """
    for strategy in GREEDY_STRATEGIES:
        con.execute(query_text(f"plan/candidates/{strategy}.sql"))
    con.execute(query_text("plan/choice.sql"))
    ((units,),) = con.execute(query_text("plan/unit_count.sql")).fetchall()
    if units < CHOICES_AT_ONCE_BELOW:
        con.execute(query_text("plan/choice_all_strategies.sql"))
    else:
        for strategy in sorted(GREEDY_STRATEGIES):
            con.execute(query_text("plan/choice_of_strategy.sql"), {"strategy": strategy})
    con.execute(query_text("plan/choice_end.sql"))


def _object_id_of(text: str) -> int | None:
    """The id of a goal given as ``{"object_id": N}`` (a JSON object with that key alone), else None."""
    if not text.lstrip().startswith("{"):
        return None
    try:
        given = decode_json(text)
    except (ValueError, RecursionError):  # the goal's own reader says what is wrong with it
        return None
    if isinstance(given, dict) and set(given) == {"object_id"}:
        value = given["object_id"]
        if isinstance(value, int) and not isinstance(value, bool):
            return value
        raise FoonkbError(f"goal: object_id is a whole number (an object of the knowledge base), not {value!r}")
    return None


class Planner:
    """Task trees over one knowledge base, after ``foonkb derive``.

    The connection may be read-only: the plan queries only read.
    """

    def __init__(
        self,
        con: duckdb.DuckDBPyConnection,
        db_name: str = "the database",
        verify_base: bool = False,
        fingerprint: int | None = None,
    ) -> None:
        """``verify_base``: recompute the fingerprint of the base tables and compare it with what
        derive recorded (a full scan: for connections that may have written anything, such as a
        notebook's); without it, only the stale mark ``foonkb sql --write`` sets is read.
        ``fingerprint``: that fingerprint, when the caller has just computed it."""
        refuse_record_table_impostor(con, db_name)
        tables = table_names(con)
        absent = [t for t in DERIVED_TABLES if t not in tables]
        if absent and "derivation" in tables:  # derived, but by a foonkb that stored other tables, or dropped since
            raise FoonkbError(
                f"{db_name}: its derivation lacks {', '.join(absent)}, which planning reads (an older foonkb "
                f"derived it, or the table was dropped); run 'foonkb derive --db {db_name}' again"
            )
        if absent:
            raise FoonkbError(
                f"{db_name}: not derived for planning (no {', '.join(absent)}); run 'foonkb derive --db {db_name}'"
            )
        outdated = [t for (t,) in con.execute(query_text("plan/outdated_derived.sql")).fetchall()]
        if outdated:
            raise FoonkbError(
                f"{db_name}: an older foonkb derived it ({', '.join(outdated)} lack the columns planning reads: "
                f"ids are object_id, unit_id, goal_object_id now); run 'foonkb derive --db {db_name}' again"
            )
        if "derivation" not in tables or derivation_stale(con, verify_base, fingerprint):
            raise FoonkbError(
                f"{db_name}: the derived tables are stale (the base tables changed after 'foonkb derive', "
                f"or it did not record what it ran on); run 'foonkb derive --db {db_name}' again"
            )
        self.con = con
        # What a planner has read once, it keeps: it reads a derivation that does not change while
        # it lives (a notebook's KnowledgeBase makes a new one when the tables change).
        self._objects: dict[int, FoonObject] = {}
        self._steps: dict[int, Step] = {}
        self._blocked: dict[int, list[int]] = {}
        self._additions: dict[int, Additions] = {}
        self._kitchen: Kitchen | None = None
        self._goals: list[Goal] | None = None

    # ---- goals ---------------------------------------------------------------------------

    def goals(self) -> list[Goal]:
        """The goals of the goals file, in file order."""
        if self._goals is None:
            rows = self.con.execute(query_text("plan/goals.sql")).fetchall()
            objects = self.objects(object_id for object_id, _, _ in rows)
            self._goals = [Goal(object_id, objects[object_id], goal_id) for object_id, _, goal_id in rows]
        return list(self._goals)

    def goal(self, object_id: int, obj: FoonObject) -> Goal:
        """``obj`` (object ``object_id``) as a goal, with the goal_id of the goals file's first
        line naming it, if any."""
        goal_ids = {goal.object_id: goal.goal_id for goal in self.goals()}
        return Goal(object_id, obj, goal_ids.get(object_id))

    def ids_of(self, objects: Iterable[FoonObject]) -> dict[ObjectKey, int]:
        """The object_id of each of ``objects`` the knowledge base holds (the same identity: label,
        states, ingredients, container), by its key; objects it does not hold are left out."""
        given = list({obj.key: obj for obj in objects}.values())
        if not given:
            return {}
        rows = self.con.execute(
            query_text("api/object_ids.sql"),
            {
                "n": list(range(len(given))),
                "label": [o.label for o in given],
                "states": [list(o.states) for o in given],
                "ingredients": [list(o.ingredients) for o in given],
                "container": [o.container for o in given],
            },
        ).fetchall()
        return {given[n].key: object_id for n, object_id in rows}

    def kitchen(self) -> Kitchen:
        """The kitchen a replay starts from (:func:`foonkb.plan.replay.kitchen_from_database`)."""
        if self._kitchen is None:
            self._kitchen = kitchen_from_database(self.con)
        return self._kitchen

    def additions(self, object_id: int) -> Additions:
        """The fewest kitchen additions that make the object reachable (:func:`foonkb.plan.additions.fewest_additions`)."""
        if object_id not in self._additions:
            self._additions[object_id] = fewest_additions(self.con, object_id)
        return self._additions[object_id]

    def goal_by_object_id(self, object_id: int) -> Goal:
        """The object with id ``object_id`` as a goal."""
        if not -(2**31) <= object_id < 2**31:  # past object_id's INTEGER: no object, not a cast error
            raise FoonkbError(f"goal: no object has the id {object_id}")
        found = self.objects_if_any([object_id])
        if object_id not in found:
            raise FoonkbError(f"goal: no object has the id {object_id}")
        return self.goal(object_id, found[object_id])

    def find_goal(self, text: str, level: int = FULL_DETAIL) -> Goal:
        """A goal by label (a goal of the goals file, else a unique FOON object) or as a JSON object.

        ``level`` is FOON's level of detail the goal is matched at (:data:`LEVELS`): 3 the whole
        object; 2 its label and states; 1 its label. Below 3 the best object that matches is taken
        (one the kitchen has or can make, the shallowest), a label alone at level 1 too."""
        if level not in LEVELS:
            raise FoonkbError(f"level: one of {', '.join(map(str, LEVELS))} (FOON's levels of detail), not {level!r}")
        by_id = _object_id_of(text)
        if by_id is not None:  # {"object_id": 841}: the object with that id, as ``plan 841``
            return self.goal_by_object_id(by_id)
        if level < FULL_DETAIL and (level == 1 or text.lstrip().startswith("{")):
            obj = parse_object_text(text, "goal") if text.lstrip().startswith("{") else FoonObject(text.strip().lower())
            rows = self.con.execute(
                query_text("plan/find_at_level.sql"),
                {
                    "label": obj.label,
                    "states": list(obj.states),
                    "ingredients": list(obj.ingredients),
                    "container": obj.container,
                    "level": level,
                },
            ).fetchall()
            if not rows:
                raise FoonkbError(f"goal: no object in the knowledge base is {obj.describe()} at level {level} ({LEVELS[level]})")
            return self.goal(rows[0][0], self.objects([rows[0][0]])[rows[0][0]])
        if text.lstrip().startswith("{"):
            obj = parse_object_text(text, "goal")
            rows = self.con.execute(
                query_text("plan/find_object.sql"),
                {
                    "label": obj.label,
                    "states": list(obj.states),
                    "ingredients": list(obj.ingredients),
                    "container": obj.container,
                },
            ).fetchall()
            if not rows:
                raise FoonkbError(self._no_such_object(obj))
            given = decode_json(text).get("object_id")
            if given is not None and given != rows[0][0]:
                raise FoonkbError(f"goal: {obj.describe()} is object {rows[0][0]}, not object_id {given!r}")
            return self.goal(rows[0][0], self.objects([rows[0][0]])[rows[0][0]])
        label = text.strip().lower()
        rows = self.con.execute(query_text("plan/find_goal.sql"), {"label": label}).fetchall()
        if not rows:
            known = ", ".join(sorted({g.label for g in self.goals()})) or "none"
            raise FoonkbError(f"goal: nothing is labelled {label!r} (goals: {known})")
        if len(rows) > 1:
            found = self.objects([r[0] for r in rows])
            choices = "; ".join(f"object {r[0]}: {found[r[0]].describe()}" for r in rows[:5])
            more = f" and {len(rows) - 5} more" if len(rows) > 5 else ""
            raise FoonkbError(
                f"goal: {len(rows)} objects are labelled {label!r} ({choices}{more}); "
                "give the goal by its object id, or as a JSON object with its states, ingredients and container"
            )
        return self.goal(rows[0][0], self.objects([rows[0][0]])[rows[0][0]])

    def _no_such_object(self, obj: FoonObject) -> str:
        """Why no object is ``obj`` (a JSON goal matched exactly): with the objects of its label
        listed, as a label that several objects have is answered."""
        bare = not (obj.states or obj.ingredients or obj.container)
        wanted = f"bare {obj.label!r} (no states, ingredients or container)" if bare else obj.describe()
        rows = self.con.execute(
            query_text("plan/find_at_level.sql"),
            {"label": obj.label, "states": [], "ingredients": [], "container": None, "level": 1},
        ).fetchall()
        if not rows:
            return f"goal: no object in the knowledge base is {wanted}, nor has its label"
        ids = sorted(r[0] for r in rows)
        found = self.objects(ids[:5])
        choices = "; ".join(f"object {i}: {found[i].describe()}" for i in ids[:5])
        more = f" and {len(ids) - 5} more" if len(ids) > 5 else ""
        return (
            f"goal: no object in the knowledge base is {wanted}; {len(ids)} object(s) are labelled {obj.label!r} "
            f"({choices}{more}): give the goal by its object id, or as a JSON object with their states, "
            "ingredients and container"
        )

    # ---- trees ---------------------------------------------------------------------------

    def plan(
        self, goal: Goal, strategy: str, time_limit: float = DEFAULT_TIME_LIMIT, helper: HumanHelper | None = None
    ) -> TaskTree:
        """The task tree of ``goal`` under ``strategy``."""
        return self.plan_many([goal], strategy, time_limit, helper)[0]

    def plan_many(
        self,
        goals: Sequence[Goal],
        strategy: str,
        time_limit: float = DEFAULT_TIME_LIMIT,
        helper: HumanHelper | None = None,
    ) -> list[TaskTree]:
        """The task trees of several goals under ``strategy``, with one query for all of them.

        ``time_limit``: seconds per goal for the optimal strategies (the greedy ones ignore it).
        ``helper``: the human helper of ``with-human`` (default, in :func:`foonkb.plan.optimal.solve_many`:
        :class:`HumanHelper` ()) and of
        ``most-reliable`` with ``helper.max_steps`` human steps at most.
        """
        if strategy not in STRATEGIES:
            raise FoonkbError(f"unknown strategy {strategy!r}; choose one of {', '.join(STRATEGIES)}")
        if helper is not None and strategy != WITH_HUMAN and (strategy != "most-reliable" or helper.max_steps is None):
            raise FoonkbError(
                f"a human helper plans with {WITH_HUMAN}, or with most-reliable and a number of human steps; not {strategy}"
            )
        ids = [goal.object_id for goal in goals]
        status = {
            object_id: (in_kitchen, reachable, depth)
            for object_id, in_kitchen, reachable, depth in self.con.execute(
                query_text("plan/goal_status.sql"), {"goals": ids}
            ).fetchall()
        }
        paper = strategy in PAPER_STRATEGIES
        wanted = {i for i in ids if not status[i][0] and (status[i][1] or paper)}
        needing = list({g.object_id: g for g in goals if g.object_id in wanted}.values())
        found, optima = tree_units(self.con, needing, strategy, time_limit, helper)
        units: dict[int, list[int]] = {i: found.get(i, []) for i in ids}
        steps = self.steps([unit for tree in units.values() for unit in tree])
        trees = []
        for goal in goals:
            in_kitchen, reachable, depth = status[goal.object_id]
            blocked_ids = () if reachable else tuple(self.blocked_ids(goal))
            blocked = tuple(self.objects(blocked_ids).values())
            optimum = optima.get(goal.object_id)
            tree_steps = tuple(steps[unit_id] for unit_id in units[goal.object_id])
            if optimum is not None and optimum.helper is not None:
                tree_steps = tuple(_by_human(step, optimum.helper) if step.unit_id in optimum.human_units else step for step in tree_steps)
            trees.append(
                TaskTree(goal, strategy, tree_steps, in_kitchen, reachable, depth, blocked, optimum, blocked_ids)
            )
        return trees

    def blocked_ids(self, goal: Goal) -> list[int]:
        if goal.object_id not in self._blocked:
            rows = closure_rows(self.con, "plan/blocked_objects.sql", {"goal": goal.object_id})
            self._blocked[goal.object_id] = [object_id for (object_id,) in rows]
        return list(self._blocked[goal.object_id])

    # ---- objects and units ---------------------------------------------------------------

    def steps(self, units: Iterable[int]) -> dict[int, Step]:
        """Steps for unit ids, by unit id."""
        wanted = list(dict.fromkeys(units))
        unknown = [u for u in wanted if u not in self._steps]
        if unknown:
            self._steps.update(self._read_steps(unknown))
        return {u: self._steps[u] for u in wanted if u in self._steps}

    def _read_steps(self, wanted: list[int]) -> dict[int, Step]:
        rows = self.con.execute(query_text("plan/units.sql"), {"units": wanted}).fetchall()
        objects = self.objects(o for _, _, inputs, outputs, *_ in rows for o in inputs + outputs)
        return {
            unit_id: Step(
                unit_id,
                motion,
                tuple(objects[o] for o in inputs),
                tuple(objects[o] for o in outputs),
                depth,
                rate,
                n_inputs,
                input_ids=tuple(inputs),
                output_ids=tuple(outputs),
            )
            for unit_id, motion, inputs, outputs, depth, rate, n_inputs in rows
        }

    def objects_if_any(self, ids: Iterable[int]) -> dict[int, FoonObject]:
        """The objects of ``ids`` that exist, by id."""
        wanted = [i for i in dict.fromkeys(ids) if i not in self._objects]
        if wanted:
            self._fetch_objects(wanted)
        return {i: self._objects[i] for i in dict.fromkeys(ids) if i in self._objects}

    def _fetch_objects(self, unknown: list[int]) -> None:
        self._objects.update(read_objects(self.con, unknown))

    def objects(self, ids: Iterable[int]) -> dict[int, FoonObject]:
        """Objects by id, in the order asked (cached: objects never change under a planner)."""
        wanted = list(dict.fromkeys(ids))
        unknown = [i for i in wanted if i not in self._objects]
        if unknown:
            self._fetch_objects(unknown)
        return {i: self._objects[i] for i in wanted}


def _by_human(step: Step, helper: HumanHelper) -> Step:
    """The step as the human does it, at the human's rate."""
    rate = helper.rate_for(step.motion)
    return replace(step, by=HUMAN, success_rate=float(rate) if rate is not None else None)
