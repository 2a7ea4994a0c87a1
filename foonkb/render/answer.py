"""The answer to "can the robot make this dish from this kitchen, and how?" for one goal.

Puts the stages together: the planner's tree (:mod:`foonkb.plan.planner`), its independent replay
(:mod:`foonkb.plan.replay`), and for a goal the kitchen cannot reach, the blocked objects and the
fewest kitchen additions (:mod:`foonkb.plan.additions`). A tree is called valid only when the replay
runs every step in the order written and ends with the goal available.
"""

from __future__ import annotations

import html
import json
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from fractions import Fraction
from pathlib import Path

import duckdb

from foonkb.foon.model import FoonObject, UnitOccurrence
from foonkb.foon.writers import node_json, step_json
from foonkb.plan.additions import Additions
from foonkb.plan.optimal import HumanHelper
from foonkb.plan.planner import Goal, Planner, Step, TaskTree
from foonkb.plan.replay import Kitchen, Replay, replay
from foonkb.plan.strategies import DEFAULT_TIME_LIMIT, WITH_HUMAN
from foonkb.runtime.errors import FoonkbError

IN_KITCHEN = "in kitchen"
VALID = "valid"
DOES_NOT_REPLAY = "does not replay"
CANNOT_BE_MADE = "cannot be made"
NOT_FOUND_IN_TIME = "no tree found in time"
# With a helper: trees there are, but no plan: every tree has a step neither may do, or (most-reliable
# --human-steps N) needs more than N steps by the human.
NO_PLAN = "no plan with this helper"
BELOW_THRESHOLD = "success threshold not met"  # with-human: by no plan, whoever does each step


@dataclass(frozen=True)
class Answer:
    """A goal's answer: the tree, its replay, and for a goal that cannot be made, what to add.

    In a notebook it shows as HTML: the summary, the steps as a table and the interactive view
    (:meth:`html_text`, in an iframe, needing no server or network); :meth:`draw` gives the
    Graphviz drawing as SVG; :meth:`to_arrow` and :meth:`to_relation` give its steps as a table.
    """

    tree: TaskTree
    replay: Replay | None  # None when there is no tree to replay
    additions: tuple[tuple[FoonObject, ...], ...]  # every smallest set of kitchen additions
    additions_search: Additions | None
    connection: duckdb.DuckDBPyConnection | None = field(default=None, repr=False, compare=False)
    kitchen: Kitchen | None = field(default=None, repr=False, compare=False)  # what the replay started from

    def __repr__(self) -> str:
        """One line (the steps are ``answer.steps``; a notebook shows the whole answer as HTML)."""
        return f"<foonkb answer: {self.summary()}>"

    def on(self, con: duckdb.DuckDBPyConnection) -> Answer:
        """The same answer, tied to the connection :meth:`to_relation` makes its relation on."""
        return replace(self, connection=con)

    @property
    def steps(self) -> tuple[Step, ...]:
        """The units of the tree, in the order written (one a robot can follow)."""
        return self.tree.steps

    @property
    def explanation(self) -> list[str]:
        """Why the goal cannot be made and what to add (empty when it can be)."""
        return self.explanation_lines() if self.status == CANNOT_BE_MADE else []

    # ---- as a table ----------------------------------------------------------------------

    def to_arrow(self):  # type: ignore[no-untyped-def]
        """The steps (:meth:`to_relation`'s columns) as a pyarrow Table; needs pyarrow
        (``pip install -e '.[notebook]'``), which nothing else of foonkb does."""
        try:
            import pyarrow  # noqa: F401
        except ModuleNotFoundError:
            raise FoonkbError("to_arrow needs pyarrow: pip install -e '.[notebook]' (to_relation needs nothing more)") from None
        try:
            return self._steps_relation(self.connection or duckdb.connect()).to_arrow_table()
        except duckdb.Error as error:
            raise _api_error("to_arrow", error) from None

    def to_relation(self, name: str = "steps") -> duckdb.DuckDBPyRelation:
        """The steps as a DuckDB relation on the knowledge base's connection (step, unit_id, motion,
        depth, success_rate of whoever does the step, n_inputs, inputs and outputs, each object
        described in one line, by: robot, or human where planned with a human helper, and
        input_ids and output_ids: the same objects' object_id, in the same order), also
        registered as the view ``name`` there, so SQL can join them with ``units`` and the rest
        (the name of one of foonkb's tables, which the view would hide, is refused)."""
        if self.connection is None:
            raise FoonkbError("to_relation: this answer has no connection; plan through foonkb.connect(...)")
        if not isinstance(name, str) or not name.strip():
            raise FoonkbError(f"to_relation: give the view's name as text, not {name!r}")
        try:
            if name.lower() in _foonkb_tables(self.connection):
                # The view would hide foonkb's table on the connection: `select count(*) from
                # units` gave the tree's steps, and plan called the derivation stale.
                raise FoonkbError(
                    f"to_relation: {name!r} names one of foonkb's tables or views, which the view would hide; name it otherwise"
                )
            self.connection.register(name, self._steps_relation(self.connection))
            return self.connection.view(name)
        except duckdb.Error as error:
            raise _api_error("to_relation", error) from None

    def _steps_relation(self, con: duckdb.DuckDBPyConnection) -> duckdb.DuckDBPyRelation:
        from foonkb.runtime.resources import query_text

        steps = self.tree.steps
        return con.sql(
            query_text("api/answer_steps.sql"),
            params={
                "step": list(range(1, len(steps) + 1)),
                "unit_id": [s.unit_id for s in steps],
                "motion": [s.motion for s in steps],
                "depth": [s.depth for s in steps],
                "success_rate": [s.success_rate for s in steps],
                "n_inputs": [s.n_inputs for s in steps],
                "inputs": [[o.describe() for o in s.inputs] for s in steps],
                "outputs": [[o.describe() for o in s.outputs] for s in steps],
                "by": [s.by for s in steps],
                "input_ids": [list(s.input_ids) for s in steps],
                "output_ids": [list(s.output_ids) for s in steps],
            },
        )

    # ---- in a notebook -------------------------------------------------------------------

    def _table(self) -> tuple[list[str], list[list[object]]]:
        rows: list[list[object]] = [
            [n, s.unit_id, s.motion, "; ".join(o.describe() for o in s.inputs), "; ".join(o.describe() for o in s.outputs)]
            for n, s in enumerate(self.tree.steps, start=1)
        ]
        header = ["step", "unit", "motion", "inputs", "outputs"]
        if self.tree.helper is not None:
            header.insert(3, "by")
            for row, step in zip(rows, self.tree.steps):
                row.insert(3, step.by)
        return header, rows

    def _repr_markdown_(self) -> str:
        from foonkb.render.tables import markdown_table

        lines = [f"**{self.summary()}**", ""]
        if self.status == CANNOT_BE_MADE:
            return "\n".join(lines + [f"- {line.strip()}" for line in self.explanation_lines()[1:]]) + "\n"
        return "\n".join(lines) + "\n" + markdown_table(*self._table())

    def _repr_html_(self) -> str:
        """The notebook's display: the summary, the interactive view of the tree (a
        page in an iframe; in a kernel the viewer comes once, with the first answer it displays:
        :func:`foonkb.render.view.notebook_html`), then the steps as a table."""
        from foonkb.render.view import html_table, notebook_html

        parts = [f"<p><strong>{html.escape(self.summary())}</strong></p>"]
        if self.status == CANNOT_BE_MADE:
            items = "".join(f"<li>{html.escape(line.strip())}</li>" for line in self.explanation_lines()[1:])
            return parts[0] + f"<ul>{items}</ul>"
        if self.tree.steps:
            parts.append(notebook_html(page_title([self]), [self.view()]))
        return "\n".join(parts + [html_table(*self._table())])

    def draw(self) -> str:
        """The tree drawn by Graphviz, as SVG text (FoonkbError where Graphviz is not installed)."""
        from foonkb.render.graphviz import render_dot

        return render_dot(self.dot_text(), "svg").decode("utf-8")

    @property
    def has_view(self) -> bool:
        """A tree to look at: a page shows it (a goal in the kitchen: the empty tree)."""
        return self.status not in (CANNOT_BE_MADE, NOT_FOUND_IN_TIME, NO_PLAN)

    def view(self):  # type: ignore[no-untyped-def]
        """The tree as one view of a page (:class:`foonkb.render.view.View`), named by its strategy."""
        from foonkb.render.view import View
        from foonkb.render.view_data import ViewStep, tree_data

        tree = self.tree
        steps = [
            ViewStep(s.unit_id, s.motion, s.inputs, s.outputs, s.success_rate, s.by if tree.helper is not None else None)
            for s in tree.steps
        ]
        summary = [self.summary()]
        if self.status == CANNOT_BE_MADE:
            summary += [line.strip() for line in self.explanation_lines()[1:]]
        return View(tree.strategy, tuple(summary), tree_data(steps, tree.goal.obj, self.kitchen))

    def html_text(self) -> str:
        """The interactive view of the tree: one self-contained HTML page (:mod:`foonkb.render.view`)."""
        return page_of([self])

    @property
    def status(self) -> str:
        if self.tree.in_kitchen:
            return IN_KITCHEN
        if self.tree.optimum is not None and not self.tree.optimum.found:
            return NO_PLAN if self.tree.optimum.proven else NOT_FOUND_IN_TIME
        if self.replay is None:
            return CANNOT_BE_MADE
        if self.replay.ok and self.tree.optimum is not None and not self.tree.optimum.meets_threshold:
            return BELOW_THRESHOLD
        return VALID if self.replay.ok else DOES_NOT_REPLAY

    # ---- output forms --------------------------------------------------------------------

    def summary(self) -> str:
        """One line: goal, strategy, size and verdict."""
        tree = self.tree
        head = f"{tree.goal.label} [{tree.strategy}]"
        if self.status == IN_KITCHEN:
            return f"{head}: already in the kitchen; nothing to do"
        if self.status == CANNOT_BE_MADE:
            return f"{head}: cannot be made from this kitchen ({len(tree.blocked)} blocked objects)"
        optimum = tree.optimum
        if self.status == NO_PLAN:
            assert optimum is not None
            return f"{head}: {optimum.label} (a motion the robot has no rate for is the human's)"
        if self.status == NOT_FOUND_IN_TIME:
            assert optimum is not None
            return f"{head}: {optimum.label} ({optimum.bound_text()}); raise --time-limit"
        size = f"{len(tree.steps)} units, {tree.lines} lines, success probability {tree.success_probability:.3g}"
        if tree.helper is not None:
            size = f"{len(tree.steps)} units, {self.helper_text()}"
        if optimum is not None:
            size += f"; {optimum.label}" + ("" if optimum.proven else f" ({optimum.bound_text()})")
        if self.status == BELOW_THRESHOLD:
            assert tree.helper is not None
            return (
                f"{head}: no plan succeeds with probability {_fraction_text(tree.helper.success)} or more, whoever "
                f"does each step; the most reliable: {size}; replays from the kitchen (checked)"
            )
        if self.status == VALID:
            return f"{head}: {size}; replays from the kitchen (checked)"
        return f"{head}: {size}; DOES NOT REPLAY: {self.failure_text()}"

    def helper_text(self) -> str:
        """With a human helper: "19 of 25 steps by the human; success 0.531 (robot alone: at best 1.8e-10)"."""
        tree = self.tree
        optimum = tree.optimum
        assert optimum is not None and tree.helper is not None
        alone = optimum.robot_alone
        robot = "not found in time" if alone is None else f"at best {float(alone):.3g}"
        return (
            f"{tree.human_steps} of {len(tree.steps)} steps by the human; success {tree.success_probability:.3g} "
            f"(robot alone: {robot})"
        )

    def failure_text(self) -> str:
        assert self.replay is not None
        failure = self.replay.failure
        if failure is None:
            return "the goal is not among the objects it makes"
        lacking = "; ".join(obj.describe() for obj in failure.lacking)
        order = "another order of the same steps would" if self.replay.any_order else "no order of its steps does"
        return f"step {failure.step} ({failure.motion}) needs {lacking}, which no earlier step makes ({order})"

    def explanation_lines(self) -> list[str]:
        """For a goal that cannot be made: a first line saying so and, where the search found one,
        what to add; then the blocked objects and every smallest set of kitchen additions."""
        tree = self.tree
        lines = [self._headline()]
        lines.append(f"Blocked ({len(tree.blocked)} objects its trees would need, none reachable):")
        lines.extend(f"  {obj.describe()}" for obj in tree.blocked)
        return lines + self.additions_lines()

    def _headline(self) -> str:
        goal = self.tree.goal.obj.describe()
        search = self.additions_search
        if self.additions:
            first = " + ".join(obj.describe() for obj in self.additions[0])
            others = len(self.additions) - 1
            more = {0: "", 1: " (or the other smallest addition listed below)"}.get(
                others, f" (or any of the {others} other smallest additions listed below)"
            )
            return f"{goal} cannot be made from this kitchen; add {first} to the kitchen to make it{more}."
        if search is not None and search.complete:
            return f"{goal} cannot be made from this kitchen, and no kitchen addition short of the goal itself makes it."
        return f"{goal} cannot be made from this kitchen."

    def additions_lines(self) -> list[str]:
        """The fewest kitchen additions (every smallest set), or why there are none."""
        search = self.additions_search
        if self.additions:
            count = len(self.additions[0])
            what = "1 object" if count == 1 else f"{count} objects"
            choice = "this" if len(self.additions) == 1 else f"any one of these {len(self.additions)}"
            lines = [f"Fewest kitchen additions that make it reachable ({what}); add {choice}:"]
            lines.extend("  " + " + ".join(obj.describe() for obj in group) for group in self.additions)
            if search is not None and not search.complete:
                lines.append(f"  (search stopped after {search.searched} sets; more sets of this size may exist)")
            return lines
        if search is not None and not search.complete:
            return [f"No addition found within {search.searched} sets of blocked objects (search stopped)."]
        return ["No set of blocked objects short of the goal itself makes it reachable."]

    def foon_text(self) -> str:
        return self.tree.text()

    def json_text(self) -> str:
        tree = self.tree
        document: dict[str, object] = {
            "goal": node_json(tree.goal.obj, tree.goal.object_id) | {"goal_id": tree.goal.goal_id},
            "strategy": tree.strategy,
            "status": self.status,
            "reachable": tree.reachable,
            "depth": tree.depth,
            "objective": tree.strategy if tree.optimum is not None else None,
            "optimal": tree.optimum is not None and tree.optimum.found and tree.optimum.proven,
            "units": len(tree.steps),
            "lines": tree.lines if tree.steps else 0,
            "success_probability": tree.success_probability if tree.steps else None,
            "total_inputs": tree.total_inputs,
            "steps": [
                {"step": number, "unit_id": step.unit_id, "depth": step.depth, "success_rate": step.success_rate}
                | step_json(step.inputs, step.motion, step.outputs, step.input_ids, step.output_ids)
                for number, step in enumerate(tree.steps, start=1)
            ],
        }
        if tree.helper is not None:
            assert tree.optimum is not None
            document["human_steps"] = tree.human_steps
            document["human_rate"] = float(tree.helper.rate)
            if tree.helper.motions:
                document["human_motion_rates"] = {m: float(r) for m, r in sorted(tree.helper.motions.items())}
            if tree.strategy == WITH_HUMAN:
                document["success_threshold"] = float(tree.helper.success)
                document["meets_threshold"] = tree.optimum.meets_threshold
            else:
                document["max_human_steps"] = tree.helper.max_steps
            alone = tree.optimum.robot_alone
            document["robot_alone_success_probability"] = float(alone) if alone is not None else None
            steps = document["steps"]
            assert isinstance(steps, list)
            for entry, step in zip(steps, tree.steps):
                entry["by"] = step.by
        if tree.optimum is not None and not tree.optimum.proven:
            document["bound"] = tree.optimum.bound_text()
        if self.status == DOES_NOT_REPLAY:
            document["replay_failure"] = self.failure_text()
        if not tree.reachable:
            document["blocked"] = [node_json(obj, i) for obj, i in zip(tree.blocked, tree.blocked_ids, strict=True)]
            sets = self.additions_search.sets if self.additions_search is not None else ()
            document["fewest_additions"] = [
                [node_json(obj, i) for obj, i in zip(group, ids, strict=True)] for group, ids in zip(self.additions, sets, strict=True)
            ]
        return json.dumps(document, indent=2, ensure_ascii=False) + "\n"

    def dot_text(self) -> str:
        """The static drawing's Graphviz DOT (:func:`foonkb.render.view_dot.dot_text`): the page's kinds,
        step numbers and depths, drawn by ``dot``."""
        from foonkb.render.view_dot import dot_text

        return dot_text(self.view().data, f"{self.tree.goal.label} [{self.tree.strategy}]: {self.status}")


def page_of(answers: Sequence[Answer]) -> str:
    """One HTML page showing the trees of ``answers`` (one goal's, under several strategies)."""
    from foonkb.render.view import page

    return page(page_title(answers), [answer.view() for answer in answers])


def page_title(answers: Sequence[Answer]) -> str:
    """The title of the page of ``answers``: the goal, and its strategy where there is one."""
    goal = answers[0].tree.goal
    return goal.label if len(answers) > 1 else f"{goal.label} [{answers[0].tree.strategy}]"


def write_pages(
    folder: Path, goals: Sequence[Goal], names: dict[int, str], answers: dict[int, list[Answer]], title: str
) -> dict[tuple[int, str], str]:
    """One HTML page per goal in ``folder`` with a view per strategy that gave a tree
    (``plan --all -f html``, ``report``), and ``index.html`` linking each goal and strategy;
    returns the link (``page.html#strategy``) of each (goal, strategy) that has one."""
    from foonkb.render.outputs import INDEX_STEM
    from foonkb.render.view import IndexRow, index_page

    rows, links = [], {}
    for goal in goals:
        shown = [a for a in answers[goal.object_id] if a.has_view]
        file = f"{names[goal.object_id]}.html"
        if shown:
            (folder / file).write_text(page_of(shown), encoding="utf-8")
        for answer in answers[goal.object_id]:
            link = f"{file}#{answer.tree.strategy}" if answer.has_view else None
            if link is not None:
                links[(goal.object_id, answer.tree.strategy)] = link
            rows.append(IndexRow(goal.obj.describe(), answer.tree.strategy, answer.status, len(answer.tree.steps), link))
    (folder / f"{INDEX_STEM}.html").write_text(index_page(title, rows), encoding="utf-8")
    return links


def _fraction_text(value: Fraction) -> str:
    """A rate or threshold for people: 1/2 -> 0.5."""
    return f"{float(value):g}"


def as_occurrences(tree: TaskTree) -> list[UnitOccurrence]:
    """The tree's steps as the parser's unit records, for the replay."""
    return [
        UnitOccurrence(step.inputs, step.motion, step.outputs, f"plan:{tree.strategy}", number)
        for number, step in enumerate(tree.steps, start=1)
    ]


def answer_many(
    planner: Planner,
    goals: Sequence[Goal],
    strategy: str,
    kitchen: Kitchen,
    explain: bool = True,
    time_limit: float = DEFAULT_TIME_LIMIT,
    helper: HumanHelper | None = None,
) -> list[Answer]:
    """Plan ``goals`` under ``strategy`` (one query for all), replay each tree from ``kitchen``,
    and, with ``explain``, search the fewest kitchen additions for each goal it cannot reach.
    ``time_limit``: seconds per goal for the optimal strategies; ``helper``: the human helper
    (see :meth:`foonkb.plan.planner.Planner.plan_many`)."""
    answers = []
    for tree in planner.plan_many(goals, strategy, time_limit, helper):
        checked = replay(as_occurrences(tree), kitchen, tree.goal.obj) if tree.steps else None
        groups: tuple[tuple[FoonObject, ...], ...] = ()
        search = None
        if not tree.reachable and explain:
            search = planner.additions(tree.goal.object_id)
            groups = tuple(tuple(planner.objects(ids).values()) for ids in search.sets)
        answers.append(Answer(tree, checked, groups, search, kitchen=kitchen))
    return answers


def _foonkb_tables(con: duckdb.DuckDBPyConnection) -> set[str]:
    """The names of foonkb's own tables and views on ``con``, lower-cased: those a load replaces
    (the base tables, what derive stored; :func:`foonkb.loader.store.owned_tables`), the readable
    objects' view and ``datalog --db``'s list of outputs."""
    from foonkb.loader.store import OBJECT_TEXT, owned_tables
    from foonkb.runtime.freshness import OUTPUTS_TABLE

    return {name.lower() for name in owned_tables(con)} | {OBJECT_TEXT, OUTPUTS_TABLE}


def _api_error(method: str, error: duckdb.Error) -> FoonkbError:
    """A DuckDB error of an answer's method as a FoonkbError in one line; a closed connection
    (the knowledge base closed since it planned) said so."""
    from foonkb.runtime.database import one_line

    if isinstance(error, duckdb.ConnectionException):
        return FoonkbError(f"{method}: the connection this answer was planned on is closed (connect again and plan)")
    return FoonkbError(f"{method}: {one_line(error)}")
