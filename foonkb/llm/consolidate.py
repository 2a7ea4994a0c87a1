"""Consolidate stage: one task tree for a recipe from several candidate trees (issue 43, item 2).

``foonkb consolidate RECIPE CANDIDATE... --db KB`` and ``kb.consolidate(...)``. A language model
writes several candidate trees for a recipe; none holds together alone. This stage:

1. **Loads** the candidates as ``check`` reads them (:func:`foonkb.llm.check.read_candidate`), each
   step keeping its provenance (which candidate, which step).
2. **Normalises** their labels (objects, ingredients, containers) to the knowledge base's or the
   recipe's names where they name the same thing (``queries/consolidate/merges.sql``: exact, then
   spelling apart from spaces and plurals, then a state word glued to a name), and a utensil said
   to be ``empty`` to the bare utensil; every merge with its reason, kept as the temporary table
   ``consolidate_merges``.
3. **Merges** them into one network: a unit is its motion and the normalised labels of its inputs
   and outputs, and its agreement is how many candidates have it.
4. **Retrieves** a tree, greedily: each candidate in turn is
   the backbone, replayed forward from the kitchen and what the cook brings (a single food the
   recipe lists, as ``check`` allows); an input nothing made is first sought among the network's
   units (the one most candidates agree on, then the cheapest motion) whose inputs are at hand, else
   replaced by the object of its label at hand (a repair); an ingredient no input brings is added
   as an input when the recipe lists it, else dropped (a repair); a listed ingredient that never
   reaches the dish is put into it at the last step (a repair). ``check`` then judges the tree; a
   step whose state change the knowledge base never saw for that food, or whose motion it does not
   know, is dropped (the cook brings the listed food as it was to come out) or has the change
   undone, and the tree is rebuilt, until ``check`` passes or nothing more can be repaired. Of the
   backbones' trees, the one that passes and replays with the fewest repairs, the most steps from
   the candidates, the most agreement and the cheapest motions is kept.

5. **Proves** the choice (:mod:`foonkb.llm.optimise`, ``rules/consolidate_optimal.lp``): of the
   steps of every tree built that check found no defect in, the solver chooses the one that makes
   each object the greedy tree needs, best under :data:`foonkb.llm.optimise.OBJECTIVE`, and says
   whether it proved it (``optimal``).

On a derived knowledge base, an input no candidate makes is first bridged with the FOON's own
units: the planner's tree for that very object from the kitchen, when it has at most
``max_bridge_steps`` steps (``adapt``'s bound on the steps it adds), each step ``FOON unit N``.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import duckdb

from foonkb.foon.model import FoonObject, ObjectKey
from foonkb.llm.building import _Building
from foonkb.llm.cases import _Build, _Case, _passes
from foonkb.llm.check import (
    Candidate,
    check_candidates,
    kb_becomes,
    kb_object_ids,
    kb_transition_model,
    kitchen_forms,
    known_states,
    processed_states,
    read_candidate,
)
from foonkb.llm.choosing import _Choosing
from foonkb.llm.consolidation import Consolidation
from foonkb.llm.merging import _Normalising
from foonkb.llm.optimise import DEFAULT_TIME_LIMIT
from foonkb.llm.order import find_instructions
from foonkb.loader.recipes import read_recipe
from foonkb.plan.replay import (
    kitchen_from_database,
    replay,
)
from foonkb.plan.strategies import (
    DEFAULT_MAX_ADDED_STEPS,  # the bound adapt puts on the steps it adds
)
from foonkb.runtime import comments
from foonkb.runtime.errors import FoonkbError, InputError
from foonkb.runtime.resources import query_text

ROUNDS = 6  # check, repair, rebuild: at most this many times per backbone


class Consolidator(_Normalising, _Building, _Choosing):
    """Consolidates candidate trees against one knowledge base (its connection may be read-only)."""

    def __init__(self, con: duckdb.DuckDBPyConnection, motion_cost: str | Path | None = None,
                 max_bridge_steps: int = DEFAULT_MAX_ADDED_STEPS, time_limit: float = DEFAULT_TIME_LIMIT) -> None:
        from foonkb.plan.planner import Planner

        self.con = con
        self.time_limit = time_limit  # seconds the solver may take per recipe
        self.max_bridge_steps = max_bridge_steps
        try:  # bridging plans with the FOON's units: only on a derived knowledge base
            self.planner: Planner | None = Planner(con) if max_bridge_steps > 0 else None
        except FoonkbError:
            self.planner = None
        self._bridges: dict[ObjectKey, tuple[Any, ...] | None] = {}
        self._known_words: frozenset[str] | None = None  # the words a glued label may be split into
        self._kb_objects: dict[ObjectKey, int] = {}
        self._kb_ids = kb_object_ids(con)  # for check's facts, and the objects a bridge may be planned for
        if self.planner is not None:
            self._kb_objects = self._kb_ids
        self.kitchen = kitchen_from_database(con)
        self.motions = {m: rate for m, rate in con.execute(query_text("consolidate/motions.sql")).fetchall()}
        self.cost = self._costs(motion_cost)
        kb_transition_model(con)  # what the cook brings, and check's unseen state changes
        self._processed, self._forms = processed_states(con), kitchen_forms(self.kitchen)
        self._becomes = kb_becomes(con)
        self._known = known_states(con, self.kitchen)
        con.execute(query_text("adapt/setup.sql"))
        con.execute(query_text("consolidate/tables.sql"))
        comments.apply(con, comments.schema_comments(query_text("consolidate/tables.sql")))
        con.execute(query_text("consolidate/names.sql"))
        comments.apply(con, comments.schema_comments(query_text("consolidate/names.sql")))
        self.kitchen_by_label: dict[str, list[FoonObject]] = {}
        for obj in self.kitchen.objects:
            self.kitchen_by_label.setdefault(obj.label, []).append(obj)
        for found in self.kitchen_by_label.values():  # the plainest first: a bare container, not one holding salt
            found.sort(key=lambda o: (len(o.ingredients), o.container is not None, len(o.states)))

    def _costs(self, path: str | Path | None) -> dict[str, float]:
        """A motion's cost: ``motion_cost.json`` when given (the lab's), else 1 - the KB's success rate."""
        if path is None:
            return {m: 1.0 - (rate if rate is not None else 0.5) for m, rate in self.motions.items()}
        from foonkb.foon.json_form import load_json

        data = load_json(Path(path))
        if not isinstance(data, dict) or not all(isinstance(v, (int, float)) for v in data.values()):
            raise InputError(path, 1, "expected an object of motion: cost")
        return {str(k): float(v) for k, v in data.items()}

    # ---- the whole run ----------------------------------------------------------------------

    def consolidate_many(self, jobs: Sequence[tuple[str | Path, Sequence[str | Path]]], skip_unreadable: bool = False) -> list[Consolidation]:
        """Each (recipe, candidates) consolidated; the checks of all the trees in one evaluation per round."""
        cases = [self._read(recipe, paths, skip_unreadable) for recipe, paths in jobs]
        self._normalise(cases)
        # the candidates as written are checked with the first round's trees, in the same evaluation
        raw = [(case, c) for case in cases for c in case.candidates.values()]
        builds: list[_Build] = [
            _Build(case, number) for case in cases for number in sorted(case.candidates)
        ]
        pending = list(builds)
        for round_number in range(ROUNDS):
            if not pending:
                break
            for build in pending:
                self._build(build)
            given = [c for _, c in raw] if round_number == 0 else []
            checks = check_candidates(
                self.con, given + [Candidate(b.name, tuple(self._occurrences(b)), b.case.recipe) for b in pending],
                hints=False, same_kb=True, kb_ids=self._kb_ids,  # the knowledge base's transition model, made when the consolidator was
            )
            for (case, _), result in zip(raw, checks[:len(given)]):
                case.passing += result.ok
            checks = checks[len(given):]
            again = []
            for build, result in zip(pending, checks):
                build.check = result
                if not result.ok and self._ask_repairs(build):
                    again.append(build)
            pending = again
        for build in builds:
            kitchen = self._kitchen(build)
            build.replay = replay(self._occurrences(build), kitchen, build.goal) if build.steps else None
        bests = {id(case): self._best([b for b in builds if b.case is case]) for case in cases}
        proofs: dict[int, tuple[_Build | None, bool, str]] = {}
        trials: list[tuple[_Case, _Build, bool, str]] = []
        for case in cases:
            best = bests[id(case)]
            if best is None or not _passes(best):
                proofs[id(case)] = (best, False, "no tree built passes check and replays: there is nothing to prove")
                continue
            tried, proven, note = self._optimise(case, best, [b for b in builds if b.case is case])
            if tried is None:
                proofs[id(case)] = (best, proven, note)
            else:
                trials.append((case, tried, proven, note))
        checks = check_candidates(self.con, [Candidate(b.name, tuple(self._occurrences(b)), b.case.recipe) for _, b, _, _ in trials],
                                  hints=False, same_kb=True, kb_ids=self._kb_ids) if trials else []
        for (case, tried, proven, note), result in zip(trials, checks):
            tried.check = result
            tried.replay = replay(self._occurrences(tried), self._kitchen(tried), tried.goal)
            if _passes(tried):
                proofs[id(case)] = (tried, proven, note)
            else:  # the solver's tree does not hold together where the rules above see more: the greedy one stays
                proofs[id(case)] = (bests[id(case)], False, (f"the solver's tree does not pass check ({len(result.defects)} "
                                    "defect(s)), so the greedy tree is kept, not proven best"))
        return [self._choose(case, *proofs[id(case)]) for case in cases]

    def _read(self, recipe: str | Path, paths: Sequence[str | Path], skip_unreadable: bool) -> _Case:
        started = time.perf_counter()
        read = read_recipe(recipe, purpose="consolidate")
        if not paths:
            raise InputError(recipe, None, "no candidate tree given: there is nothing to consolidate")
        candidates: dict[int, Candidate] = {}
        refused = []
        for number, path in enumerate(paths, start=1):
            try:
                candidates[number] = read_candidate(path, recipe)
            except FoonkbError as error:
                if not skip_unreadable:
                    raise
                refused.append(str(error))
        if not candidates and not skip_unreadable:
            raise InputError(recipe, None, "none of its candidate trees reads as FOON: there is nothing to consolidate")
        return _Case(read, [str(p) for p in paths], refused, candidates, started=started,
                     instructions=find_instructions(read.id, paths))

SUMMARY_COLUMNS = ("recipe", "type", "candidates", "readable", "candidates passing check", "consolidated passes",
                   "steps", "from candidates", "from the FOON", "added", "repairs", "lost", "proven optimal")


def summary_rows(results: Sequence[Consolidation]) -> list[list[object]]:
    """One row per recipe: the folder's summary table."""
    return [
        [r.recipe.id, r.recipe.type, len(r.candidates), len(r.candidates) - len(r.refused), r.candidates_passing,
         "yes" if r.passes else "no", len(r.steps), r.from_candidates, r.from_foon, len(r.steps) - r.from_candidates - r.from_foon,
         len(r.repairs), ", ".join(r.lost), "yes" if r.optimal else "no"]
        for r in results
    ]


def folder_jobs(folder: str | Path, recipes: str | Path) -> tuple[list[tuple[Path, list[Path]]], list[str]]:
    """A folder laid out as ``K/ID.json`` (candidate K of recipe ID): each recipe (found as
    ``RECIPES/TYPE/ID.json`` or ``RECIPES/ID.json``) with its candidates in the order of K; the
    trees whose recipe is not found, and the recipes that cannot be read, as one line each."""
    folder, recipes = Path(folder), Path(recipes)
    if not recipes.is_dir():
        raise FoonkbError(f"--recipes {recipes}: not a folder")
    trees = sorted(folder.glob("*/*.json"), key=lambda p: (p.stem, _order(p.parent.name)))
    if not trees:
        raise FoonkbError(f"{folder}: holds no K/ID.json candidate tree")
    found = {p.stem: p for p in sorted(recipes.glob("*.json")) + sorted(recipes.glob("*/*.json"))}
    jobs: dict[str, tuple[Path, list[Path]]] = {}
    missing = []
    unreadable: dict[Path, str] = {}
    for tree in trees:
        if tree.stem not in found:
            missing.append(f"{tree}: no recipe {tree.stem}.json under {recipes}")
            continue
        recipe = found[tree.stem]
        if recipe not in unreadable and tree.stem not in jobs:
            try:
                read_recipe(recipe, purpose="consolidate")
            except InputError as error:  # told once, its candidates left out with it
                unreadable[recipe] = str(error)
                missing.append(str(error))
        if recipe not in unreadable:
            jobs.setdefault(tree.stem, (recipe, []))[1].append(tree)
    return list(jobs.values()), missing


def _order(name: str) -> tuple[int, str]:
    return (int(name), "") if name.isdigit() else (1 << 30, name)


def consolidate(con: duckdb.DuckDBPyConnection, recipe: str | Path, candidates: Sequence[str | Path],
                motion_cost: str | Path | None = None) -> Consolidation:
    """One recipe's candidates consolidated (errors name the file)."""
    return Consolidator(con, motion_cost).consolidate_many([(recipe, candidates)])[0]
