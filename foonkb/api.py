"""The Python API: a knowledge base you load, derive, plan and query from a notebook, with one import.

    import foonkb

    kb = foonkb.connect("universal.duckdb")          # a file (created if absent), or a DuckDB connection
    kb.load("../shared/foon/universal")              # replaces foonkb's tables; append=True merges
    kb.derive()                                      # rules/reachability.dl, stored as tables
    answer = kb.plan("greek salad", strategy="fewest-units")
    answer.status, answer.steps, answer.explanation  # 'valid', the units in order, why not (if not)
    answer.to_relation("steps")                      # a DuckDB relation, and a view named steps
    kb.adapt("recipe.json")                          # a recipe given as ingredients (needs dish categories)
    kb.sql("select s.step, u.motion, u.n_inputs from steps s join units u using (unit_id)")
    kb.sql("select * from depth where rounds > $r", r=20).df()

Everything runs on one DuckDB connection, the one you passed or the one :func:`connect` opened,
so a notebook that holds it can load, derive and query the same file. Answers display as Markdown
in Jupyter (and as SVG drawings where Graphviz is installed). The ``foonkb`` command is a thin layer
over the same functions.
"""

from __future__ import annotations

import contextlib
import os
import threading
import weakref
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import duckdb

from foonkb.plan.planner import Goal, Planner
from foonkb.plan.strategies import (
    DEFAULT_ADAPT_DESIGN,
    DEFAULT_ADAPT_STRATEGY,
    DEFAULT_MAX_ADDED_STEPS,
    DEFAULT_THRESHOLD,
    DEFAULT_TIME_LIMIT,
)
from foonkb.render.answer import Answer, answer_many
from foonkb.runtime.calls import one_call_at_a_time as _one_call_at_a_time
from foonkb.runtime.calls import path_argument as _path_argument
from foonkb.runtime.database import create_database, one_line, remove_empty_database
from foonkb.runtime.errors import FoonkbError
from foonkb.validation import replay_tree  # validate's steps, for the CLI too

if TYPE_CHECKING:  # Self is typing's from Python 3.11; only the annotations name it
    from typing_extensions import Self


def connect(database: str | Path | duckdb.DuckDBPyConnection = ":memory:", read_only: bool = False) -> KnowledgeBase:
    """A knowledge base in ``database``: a file path (created, readable by DuckDB 1.x, when it does
    not exist), ``":memory:"``, or an open DuckDB connection (yours to close)."""
    if isinstance(database, duckdb.DuckDBPyConnection):
        return KnowledgeBase(database, "the connection", owns_connection=False)
    if not isinstance(database, (str, os.PathLike)) or not os.fspath(database):
        raise FoonkbError(f"connect: give a file path, ':memory:' or a DuckDB connection, not {database!r}")
    name = os.fspath(database)
    if not isinstance(name, str):
        raise FoonkbError(f"connect: give a file path as text, not {database!r}")
    if name != ":memory:" and not read_only:
        remove_empty_database(name)  # a 0-byte file a killed process left: created anew
    if name != ":memory:" and not Path(name).exists():
        if read_only:
            raise FoonkbError(f"{name}: no such database")
        create_database(name)  # at DuckDB 1.0's storage version; the file keeps it
    try:
        # A plain connection, not one with the storage setting: in one process, DuckDB refuses a
        # second connection to a file under another configuration (a notebook's own, say).
        con = duckdb.connect(name, read_only=read_only)
    except duckdb.Error as error:
        raise FoonkbError(f"{name}: cannot open as a DuckDB database ({one_line(error)})") from None
    return KnowledgeBase(con, name, owns_connection=True)


class KnowledgeBase:
    """A FOON knowledge base on one DuckDB connection. Make one with :func:`connect`.

    Its methods may be called from several threads: they take turns. The thread that made the
    knowledge base works on its connection (``kb.con``); every other thread on a cursor of it of
    its own (the same database and settings), so that the relations a call returns (``kb.sql``,
    ``kb.goals``, ``kb.datalog``), which run when they are fetched, after the call, never meet
    another thread's query on one connection (DuckDB refuses that: "connection is busy")."""

    def __init__(self, con: duckdb.DuckDBPyConnection, name: str, owns_connection: bool, command: bool = False) -> None:
        """``command``: the ``foonkb`` command's (only foonkb writes while it runs): its planner, made once, reads
        the stale mark, not the base tables' fingerprint (a scan); DuckDB's errors are left to the
        command; no folder written may replace the file."""
        self.con = con
        self._command = command
        self.name = name
        self._owns_connection = owns_connection
        self._lock = threading.RLock()
        self._closed = False
        self._home = threading.get_ident()  # the thread that works on con itself
        self._local = threading.local()  # another thread's cursor, and its planner (see planner)
        self._cursors: weakref.WeakSet[duckdb.DuckDBPyConnection] = weakref.WeakSet()  # closed by close
        self._warm: tuple[tuple[Any, ...], Planner] | None = None  # the planner of the last call, and what it read
        self._checkpoint: threading.Thread | None = None  # the checkpoint derive left running, joined by close

    def _con(self) -> duckdb.DuckDBPyConnection:
        """The connection of the calling thread: ``con`` in the thread that made the knowledge base,
        a cursor of it of its own in any other (made at its first call, kept for the next ones)."""
        if threading.get_ident() == self._home:
            return self.con
        cursor = getattr(self._local, "con", None)
        if cursor is None:
            cursor = self._local.con = self.con.cursor()
            self._cursors.add(cursor)
        return cursor

    # ---- building it -----------------------------------------------------------------------

    @_one_call_at_a_time
    def load(
        self,
        *paths: str | Path,
        kitchen: str | Path | None = None,
        goals: str | Path | None = None,
        utensils: str | Path | None = None,
        motions: str | Path | None = None,
        dishes: str | Path | None = None,
        default_ingredients: str | Path | None = None,
        ingredient_mapping: str | Path | None = None,
        append: bool = False,
        skip_bad_blocks: bool = False,
        progress: bool = False,
        memory_limit: str | None = None,
    ):  # type: ignore[no-untyped-def]
        """Load FOON files or folders (``foonkb load``); returns a LoadResult (``.units``,
        ``.objects``, ``.objects_in_units``, ``.files``, ``.notes``, ``.skipped``, ``.sidecars``). ``memory_limit`` ('3GB')
        caps DuckDB's memory during the load, and is put back after."""
        from foonkb.loader import Sidecars, load_into

        if not paths:
            raise FoonkbError("load: give one or more FOON files or folders")
        for path in paths:
            if isinstance(path, (list, tuple)):
                raise FoonkbError(f"load: give each file or folder as an argument of its own (kb.load(*paths)), not a {type(path).__name__} of them")
            _path_argument("load", path)
        named = (kitchen, goals, utensils, motions, dishes, default_ingredients, ingredient_mapping)
        options = ("kitchen", "goals", "utensils", "motions", "dishes", "default_ingredients", "ingredient_mapping")
        for option, value in zip(options, named):
            if value is not None:
                _path_argument(f"load: {option}", value)
        given = Sidecars.named(**dict(zip(options, named)))
        return load_into(self._con(), paths, given, skip_bad_blocks, progress, append, self.name, memory_limit)

    @_one_call_at_a_time
    def derive(  # type: ignore[no-untyped-def]
        self,
        engine: str = "auto",
        jobs: int = 1,
        memory_limit: str | None = None,
        rules: str | Path | Sequence[str | Path] = (),
        time_limit: float | None = None,
        progress: Callable[[str], None] | None = None,
    ):
        """Run ``rules/reachability.dl`` and store the derived tables (``foonkb derive``);
        ``memory_limit`` ('12GB') caps DuckDB's memory while it runs; ``rules``: your own ``.dl``
        files or folders, run after it and stored with its tables (``derive --rules``);
        ``time_limit``: seconds after which the evaluation stops with a :class:`FoonkbError`
        saying so (``derive --time-limit``: your rules may never end), the derivation before it
        left as it was. ``progress``: called with the name of each stage as it begins.

        In a file the knowledge base opened itself, the stored tables are then checkpointed into it
        in a thread of its own, while the planning that usually follows runs (:meth:`close` waits
        for it; the tables are committed, in DuckDB's write-ahead log, before this returns)."""
        from foonkb.derive.derive import derive_into

        if isinstance(rules, (list, tuple)):
            for one in rules:
                _path_argument("derive: rules", one)
        elif isinstance(rules, (str, os.PathLike)):
            if rules != "":  # no rules of yours, as ()
                _path_argument("derive: rules", rules)
        else:
            raise FoonkbError(f"derive: rules: give a .dl file or folder, or a list of them, not {rules!r}")
        derived = derive_into(self._con(), engine=engine, jobs=jobs, time_limit=time_limit, memory_limit=memory_limit, rules=rules,
                              progress=progress)
        self._checkpoint_in_background()
        return derived

    @_one_call_at_a_time
    def datalog(
        self, program: str | Path, engine: str = "auto", store: bool = False, time_limit: float | None = None, **inputs: Any
    ) -> dict[str, duckdb.DuckDBPyRelation]:
        """Run your own Datalog on the knowledge base: each output relation as a DuckDB relation.

        ``program``: a ``.dl`` file, or the program's text. Its ``.input`` relations are read from
        the tables and views of that name (``foonkb datalog --db``), or from ``inputs``: a keyword
        per relation, holding rows (tuples), a DuckDB relation, or a pandas/polars/Arrow frame.
        ``store=True`` also stores the outputs as tables (as ``datalog --db`` does).

            kb.datalog("needs_knife.dl")["needs_knife"].df()
            kb.datalog(text, goal=[(841,)])
        """
        from foonkb.derive.kb_datalog import (
            compile_program,
            evaluate,
            registered_inputs,
            store_outputs,
            writable,
        )

        if not isinstance(program, (str, os.PathLike)):
            raise FoonkbError(f"datalog: give a .dl file or the program's text, not {program!r}")
        con = self._con()
        checked, text = compile_program(program)
        if store:
            writable(con, checked)
        given = registered_inputs(con, checked, inputs)
        try:
            run = evaluate(con, checked, engine=engine, time_limit=time_limit, inputs=given, source_text=text)
        finally:
            for name in given.values():
                con.unregister(name)
        if store:
            store_outputs(con, run, str(checked.program.path))
        return {relation: con.sql(run.named_select(relation)) for relation in run.results}

    # ---- asking it -------------------------------------------------------------------------

    @property
    def planner(self) -> Planner:
        """A planner over this connection, which checks the base tables still are what derive read
        (the connection may have changed them: a full fingerprint, not only the stale mark).

        While the base tables and the derivation stay as they were, it is the same planner, with
        what it read (objects, steps, the kitchen, blocked objects, fewest additions) kept warm
        from one call to the next."""
        from foonkb.runtime.database import refuse_record_table_impostor, table_names
        from foonkb.runtime.freshness import base_fingerprint
        from foonkb.runtime.resources import query_text

        con = self._con()
        if self._command:
            if self._warm is None:
                self._warm = ((), Planner(con, self.name))
            return self._warm[1]
        home = con is self.con  # another thread's planner is its own, on its own cursor
        warm = self._warm if home else getattr(self._local, "warm", None)
        if "derivation" not in table_names(con):
            warm = None
            planner = Planner(con, self.name, verify_base=True)  # says what is missing
        else:
            fingerprint = base_fingerprint(con)
            try:
                key = (fingerprint, *con.execute(query_text("api/derivation_key.sql")).fetchall()[0])
            except duckdb.Error:  # a table of yours named derivation, say: said in one line
                refuse_record_table_impostor(con, self.name)
                raise
            if warm is None or warm[0] != key:
                warm = (key, Planner(con, self.name, verify_base=True, fingerprint=fingerprint))
            planner = warm[1]
        if home:
            self._warm = warm
        else:
            self._local.warm = warm
        return planner

    @_one_call_at_a_time
    def goals(self) -> duckdb.DuckDBPyRelation:
        """The goals of the goals file, in file order, as a DuckDB relation (``queries/api/goals.sql``:
        goal_id, object_id, label, states, ingredients, container, in_foon); ``kb.plan(object_id)``
        plans one."""
        from foonkb.runtime.resources import query_text

        return self._con().sql(query_text("api/goals.sql"))

    @_one_call_at_a_time
    def goal(self, goal: str | Goal, level: int = 3) -> Goal:
        """The goal ``goal`` names as :meth:`plan` reads it (an object id, a label of the goals file
        or of a unique object, or a JSON object), matched at ``level`` (3, 2, 1): a :class:`Goal`
        (``.object_id``, ``.obj``) to plan, or a one-line :class:`FoonkbError` saying why not."""
        from foonkb.plan.goals import parse_goal

        return parse_goal(self.planner, goal, level)

    @_one_call_at_a_time
    def plan(
        self,
        goal: str | Goal,
        strategy: str = "idfs",
        time_limit: float = DEFAULT_TIME_LIMIT,
        explain: bool = True,
        level: int = 3,
        **helper: Any,
    ) -> Answer:
        """The answer for one goal (a label, a JSON object, or a :class:`Goal`) under ``strategy``:
        its status, steps (replayed from the kitchen), and for a goal that cannot be made, why.

        With a human helper: ``strategy="with-human", success=0.5`` (the fewest human steps for a
        plan that succeeds with at least that probability) or ``strategy="most-reliable",
        human_steps=N``; ``human_rate=1.0`` and ``human_motions`` (a motion.txt-style file, or a
        dict of motion to rate) give the human's rates. Each step then says who does it
        (``answer.steps[i].by``). ``level``: FOON's level of detail a label or JSON goal is matched
        at (3 the whole object, 2 label and states, 1 the label: the best matching object)."""
        return self.plan_many([goal], strategy, time_limit, explain, level, **helper)[0]

    @_one_call_at_a_time
    def plan_many(
        self,
        goals: Sequence[str | Goal] | None = None,
        strategy: str = "idfs",
        time_limit: float = DEFAULT_TIME_LIMIT,
        explain: bool = True,
        level: int = 3,
        **helper: Any,
    ) -> list[Answer]:
        """Answers for several goals (default: every goal of the goals file); ``helper`` as for :meth:`plan`."""
        from foonkb.plan.goals import parse_goal
        from foonkb.plan.human_helper import human_helper

        unknown = set(helper) - {"success", "human_rate", "human_motions", "human_steps"}
        if unknown:
            raise FoonkbError(f"plan: unknown option(s) {', '.join(sorted(unknown))}")
        assistant = human_helper(strategy, **helper)
        planner = self.planner
        if isinstance(goals, (str, dict, int, Goal)):
            goals = [goals]  # one goal, not a sequence of them (a label's letters)
        chosen = planner.goals() if goals is None else [parse_goal(planner, g, level) for g in goals]
        answers = answer_many(planner, chosen, strategy, planner.kitchen(), explain, time_limit, assistant)
        return [answer.on(self._con()) for answer in answers]

    @_one_call_at_a_time
    def adapt(
        self,
        *recipes: str | Path,
        strategy: str = DEFAULT_ADAPT_STRATEGY,
        threshold: float = DEFAULT_THRESHOLD,
        time_limit: float = DEFAULT_TIME_LIMIT,
        max_added_steps: int = DEFAULT_MAX_ADDED_STEPS,
        cook_brings: bool = True,
        level: int = 1,
        design: str = DEFAULT_ADAPT_DESIGN,
    ):  # type: ignore[no-untyped-def]
        """Adapted task trees for recipe files or folders (``foonkb adapt``): a list of
        :class:`foonkb.adapt.model.Adaptation` (``.steps``, ``.mappings`` with each substitute's
        ``.reason``, ``.replays``, ``.covers``, ``.text()``); :func:`foonkb.adapt.batch.summarise` makes
        the per-type table, :func:`foonkb.adapt.quality.measure` says whether a cook would accept a tree.
        ``cook_brings=False`` (``--kitchen-only``): an ingredient the kitchen cannot have is missing,
        never brought by the cook (``.brought``). ``level`` (1, 2, 3): FOON's level of detail an
        ingredient must be matched at for a tree to cover (``.detail`` is the level reached).
        ``design`` (``--design``): ``"skeleton"`` (the default), the recipe's own ingredients on a
        dish skeleton (:mod:`foonkb.adapt.compose`), or ``"edit"``, the reference dish's tree edited forward."""
        from foonkb.adapt.adapt import adapt_recipes
        from foonkb.adapt.options import AdaptOptions

        options = AdaptOptions(strategy, threshold, time_limit, max_added_steps, cook_brings, level, design)
        return adapt_recipes(self.adapter(options), recipes)

    def adapter(self, options: Any = None):  # type: ignore[no-untyped-def]
        """The adapter :meth:`adapt` and :meth:`write_adapted` run, for an
        :class:`foonkb.adapt.options.AdaptOptions` (default: the defaults), over this knowledge
        base's planner: ``.adapt(recipe)`` gives one :class:`foonkb.adapt.model.Adaptation`."""
        from foonkb.adapt.options import AdaptOptions

        return (options or AdaptOptions()).adapter(self._con(), self.planner)

    @_one_call_at_a_time
    def write_adapted(self, *recipes: str | Path, folder: str | Path = "adapted", format: str = "foon", **options: Any):  # type: ignore[no-untyped-def]
        """Adapt recipe files or folders and write the folder ``foonkb adapt ... -o FOLDER`` writes:
        a tree per recipe (``format``: foon, json or html), recipes.csv and summary.csv. ``options``
        as for :meth:`adapt`. Returns a :class:`foonkb.adapt.folder.AdaptedFolder` (``.written``,
        ``.summary_table()``, ``.failing``, ``.left_out``: recipe files it could not adapt)."""
        from foonkb.adapt.adapt import adapt_recipes
        from foonkb.adapt.folder import refuse_json_among_recipes, write_adapted_folder
        from foonkb.adapt.options import AdaptOptions
        from foonkb.loader.recipes import recipe_paths

        files = recipe_paths([_path_argument("write_adapted", r) for r in recipes])
        if format == "json":
            refuse_json_among_recipes(Path(folder), recipes, True)
        adapter = self.adapter(AdaptOptions.of("write_adapted", options))
        problems: list[Any] = []
        adaptations = adapt_recipes(adapter, files, problems=problems)
        return write_adapted_folder(adaptations, folder, format, [*self._files(), *files], problems)

    @_one_call_at_a_time
    def write_plans(self, folder: str | Path = "plans", strategies: Sequence[str] | None = None, format: str = "foon",
                    time_limit: float = DEFAULT_TIME_LIMIT, on_answer: Callable[[Answer], None] | None = None,
                    **helper: Any):  # type: ignore[no-untyped-def]
        """Plan every goal of the goals file and write the folder ``foonkb plan --all -o FOLDER``
        writes: a file per goal and strategy (default: every tree strategy; ``format`` as ``-f``).
        ``helper`` as for :meth:`plan`; ``on_answer`` is called with each answer as it comes.
        Returns a :class:`foonkb.render.plan_folder.PlanFolder` (``.written``, ``.answers``, ``.ok``)."""
        from foonkb.plan.strategies import TREE_STRATEGIES
        from foonkb.render.plan_folder import strategy_helpers, write_plan_folder

        chosen = tuple(TREE_STRATEGIES if strategies is None else [strategies] if isinstance(strategies, str) else strategies)
        helpers = strategy_helpers(chosen, **helper)
        return write_plan_folder(self.planner, self.name, folder, chosen, format, time_limit, helpers,
                                 inputs=self._files(), on_answer=on_answer)

    def _files(self) -> list[str]:
        """The database file, which no folder written may replace (none in memory or passed in,
        but for the command's own)."""
        return [self.name] if (self._owns_connection or self._command) and self.name != ":memory:" else []

    @_one_call_at_a_time
    def sql(self, query: str, **params: Any) -> duckdb.DuckDBPyRelation:
        """A DuckDB relation for ``query``, with its ``$name`` parameters bound from ``params``."""
        try:
            return self._con().sql(query, params=params or None)
        except duckdb.Error as error:
            raise FoonkbError(f"sql: {one_line(error)}") from None

    @_one_call_at_a_time
    def validate(self, tree: str | Path, goal: str | None = None, bring: str | Path | None = None):  # type: ignore[no-untyped-def]
        """Replay a task tree file from this knowledge base's kitchen (``foonkb validate``): a
        :class:`foonkb.plan.replay.Replay` (``.ok``, ``.failure``). ``goal``: the goal to check for
        at the end (a goal label or a JSON object as text; default: the one the file names);
        ``bring``: objects the cook brings, added to the kitchen (``--bring``: ``foonkb adapt -f
        json`` output or a JSON list of objects)."""
        if bring is not None:
            _path_argument("validate: bring", bring)
        return replay_tree(_path_argument("validate", tree), con=self._con(), goal=goal, bring=bring)

    @_one_call_at_a_time
    def check(self, tree: str | Path, recipe: str | Path | None = None):  # type: ignore[no-untyped-def]
        """Every defect of a task tree someone else wrote (``foonkb check``): a
        :class:`foonkb.llm.check.Check` (``.ok``, ``.defects``, each with its step, object and rule,
        ``.lines()``). ``recipe``: the recipe it was written for (its ingredients are what the cook
        brings, and each must reach the dish). The tree's facts and the defects stay as temporary
        tables for SQL: ``kb.sql("select * from check_defects")``."""
        from foonkb.llm.check import check_candidates, read_candidate

        return check_candidates(self._con(), [read_candidate(tree, recipe)])[0]

    @_one_call_at_a_time
    def consolidate(self, recipe: str | Path, *candidates: str | Path, motion_cost: str | Path | None = None,
                    max_bridge_steps: int = DEFAULT_MAX_ADDED_STEPS):  # type: ignore[no-untyped-def]
        """One task tree for ``recipe`` from candidate trees a language model wrote (``foonkb
        consolidate``): a :class:`foonkb.llm.consolidate.Consolidation` (``.steps``, each with its
        ``.source``; ``.merges``, ``.repairs``, ``.passes``, ``.optimal``, ``.to_json()``). Built
        greedily, then each needed object's producer chosen and proven best by clingo. On a derived knowledge base a gap no candidate covers is bridged with the FOON's own
        tree for the object when it has at most ``max_bridge_steps`` steps. The merges stay as the
        temporary table ``consolidate_merges`` for SQL."""
        from foonkb.llm.consolidate import Consolidator

        if isinstance(max_bridge_steps, bool) or not isinstance(max_bridge_steps, int) or max_bridge_steps < 0:
            raise FoonkbError(f"max_bridge_steps: give a whole number of steps, 0 or more, not {max_bridge_steps!r}")
        return Consolidator(self.con, motion_cost, max_bridge_steps).consolidate_many([(recipe, candidates)])[0]

    @_one_call_at_a_time
    def stats(self) -> dict[str, Any]:
        """What ``foonkb stats`` prints: each measure of ``queries/stats.sql`` (units, objects, ...), in order."""
        from foonkb.runtime.resources import query_text

        result = self._con().execute(query_text("stats.sql"))
        return dict(zip([column[0] for column in result.description], result.fetchall()[0]))

    # ---- housekeeping ----------------------------------------------------------------------

    def close(self) -> None:
        """Close the connection if :func:`connect` opened it (a connection you passed stays open);
        the knowledge base is then closed either way."""
        with self._lock:
            if self._checkpoint is not None:
                self._checkpoint.join()
                self._checkpoint = None
            for cursor in list(self._cursors):  # other threads' cursors (the relations they made end with them)
                with contextlib.suppress(duckdb.Error):
                    cursor.close()
            if self._owns_connection and not self._closed:
                self.con.close()
            self._closed = True

    def _checkpoint_in_background(self) -> None:
        """After a large write: checkpoint the file while the caller goes on (a connection you
        passed is left alone, and an in-memory database has no file)."""
        from foonkb.runtime.database import checkpoint_in_background

        if not self._owns_connection or self.name == ":memory:":
            return
        if self._checkpoint is not None:
            self._checkpoint.join()  # an earlier one, over by now as a rule
        self._checkpoint = checkpoint_in_background(self.con)

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"<foonkb knowledge base {self.name}>"

    def _repr_markdown_(self) -> str:
        from foonkb.render.tables import markdown_table

        try:
            stats = self.stats()
        except FoonkbError:
            return f"**foonkb knowledge base** `{self.name}`: nothing loaded yet"
        rows = [[c.replace("_", " "), v] for c, v in stats.items()]
        return f"**foonkb knowledge base** `{self.name}`\n\n" + markdown_table(["measure", "value"], rows)
