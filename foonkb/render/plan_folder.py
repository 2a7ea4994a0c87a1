"""A folder of task trees, one file per goal and strategy (``foonkb plan --all``,
:meth:`foonkb.api.KnowledgeBase.write_plans`), and the bytes of one answer in each output format.

The folder is written whole or not at all (:class:`foonkb.render.outputs.OutputFolder`). A goal
the kitchen cannot reach gets no file (but its JSON, which says why); nor does a goal no tree was
found for within the time limit, or with no plan for the human helper."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING, Any

from foonkb.plan.strategies import PAPER_STRATEGIES
from foonkb.runtime.errors import FoonkbError

if TYPE_CHECKING:  # the planner and the answers import DuckDB: the CLI's options need only the formats
    from foonkb.plan.planner import Goal, Planner
    from foonkb.render.answer import Answer

# Each output format of a task tree and the suffix of its file.
PLAN_FORMATS = {"foon": ".txt", "json": ".json", "dot": ".dot", "svg": ".svg", "png": ".png", "html": ".html"}


def answer_bytes(answer: Answer, output_format: str) -> bytes:
    """One answer as a file of ``output_format`` (a key of :data:`PLAN_FORMATS`; svg and png are
    drawn by Graphviz's dot program)."""
    if output_format in ("svg", "png"):
        from foonkb.render.graphviz import render_dot

        return render_dot(answer.dot_text(), output_format)
    if output_format == "json":
        return answer.json_text().encode("utf-8")
    if output_format == "dot":
        return answer.dot_text().encode("utf-8")
    if output_format == "html":
        return answer.html_text().encode("utf-8")
    if output_format != "foon":
        raise FoonkbError(f"format: give one of {', '.join(PLAN_FORMATS)}, not {output_format!r}")
    return answer.foon_text().encode("utf-8")


def should_replay_but_does_not(answer: Answer) -> bool:
    """A tree of the default or optimal strategies that fails its replay: never right (paper trees may)."""
    from foonkb.render.answer import DOES_NOT_REPLAY

    return answer.status == DOES_NOT_REPLAY and answer.tree.strategy not in PAPER_STRATEGIES


@dataclass
class PlanFolder:
    """What :func:`write_plan_folder` wrote: the folder, how many files, every answer in the order
    planned (strategy by strategy), ``failures``: trees of strategies whose trees must replay that
    do not; ``short``: goals with no plan within the helper's success or human steps."""

    folder: Path
    written: int
    answers: list[Answer] = field(default_factory=list)
    failures: int = 0
    short: int = 0

    @property
    def ok(self) -> bool:
        """``foonkb plan --all``'s exit status 0: every tree that must replay does, every goal has a plan."""
        return not (self.failures or self.short)


def write_plan_folder(
    planner: Planner,
    name: str,
    folder: str | Path,
    strategies: Sequence[str],
    output_format: str = "foon",
    time_limit: float | None = None,
    helpers: Mapping[str, Any] | None = None,
    goals: Sequence[Goal] | None = None,
    inputs: Iterable[str | Path] = (),
    on_answer: Callable[[Answer], None] | None = None,
) -> PlanFolder:
    """Plan ``goals`` (default: the goals file's) of the knowledge base ``name`` under each strategy
    and write one file per goal and strategy into ``folder`` (``GOAL.STRATEGY.txt`` ...; html: a
    page per goal with every strategy, and index.html, titled by ``name``). ``helpers``: the human
    helper of a strategy that plans with one; ``inputs``: files the folder must not replace;
    ``on_answer``: called with each answer as it comes (``foonkb plan --all`` prints a line for it)."""
    from foonkb.plan.strategies import DEFAULT_TIME_LIMIT
    from foonkb.render.answer import (
        BELOW_THRESHOLD,
        CANNOT_BE_MADE,
        NO_PLAN,
        NOT_FOUND_IN_TIME,
        answer_many,
        write_pages,
    )
    from foonkb.render.outputs import INDEX_STEM, OutputFolder, goal_file_names

    if output_format not in PLAN_FORMATS:
        raise FoonkbError(f"format: give one of {', '.join(PLAN_FORMATS)}, not {output_format!r}")
    helpers = helpers or {}
    goals = planner.goals() if goals is None else list(goals)
    if not goals:
        raise FoonkbError(f"{name}: the knowledge base has no goals (load a goals file with --goals)")
    kitchen = planner.kitchen()
    names = goal_file_names(goals, [INDEX_STEM] if output_format == "html" else [])
    result = PlanFolder(Path(folder), 0)
    pages: dict[int, list[Answer]] = {goal.object_id: [] for goal in goals}
    limit = DEFAULT_TIME_LIMIT if time_limit is None else time_limit
    with OutputFolder(result.folder, inputs=inputs) as out:
        for strategy in strategies:
            for answer in answer_many(planner, goals, strategy, kitchen, time_limit=limit, helper=helpers.get(strategy)):
                if on_answer is not None:
                    on_answer(answer)
                result.answers.append(answer)
                pages[answer.tree.goal.object_id].append(answer)
                if answer.status in (NOT_FOUND_IN_TIME, NO_PLAN):
                    result.short += answer.status == NO_PLAN
                    continue
                if answer.status == CANNOT_BE_MADE and output_format != "json":
                    continue
                if output_format != "html":
                    file_name = f"{names[answer.tree.goal.object_id]}.{strategy}{PLAN_FORMATS[output_format]}"
                    (out.staging / file_name).write_bytes(answer_bytes(answer, output_format))
                if should_replay_but_does_not(answer):
                    result.failures += 1
                result.short += answer.status == BELOW_THRESHOLD
        if output_format == "html":
            write_pages(out.staging, goals, names, pages, f"foonkb task trees: {Path(name).name}")
        result.written = len(out.names())
    return result


def strategy_helpers(
    strategies: Sequence[str],
    success: str | float | Fraction | None = None,
    human_rate: str | float | Fraction | None = None,
    human_motions: str | Path | Mapping[str, Any] | None = None,
    human_steps: int | None = None,
) -> dict[str, Any]:
    """The human helper of each strategy that plans with one: with-human, and most-reliable given
    ``human_steps`` (:func:`foonkb.plan.human_helper.human_helper` reads the numbers and the file)."""
    from foonkb.plan.human_helper import human_helper
    from foonkb.plan.strategies import WITH_HUMAN

    if success is not None and WITH_HUMAN not in strategies:
        raise FoonkbError(f"success: a threshold is for the {WITH_HUMAN} strategy")
    if human_steps is not None and "most-reliable" not in strategies:
        raise FoonkbError("human steps: a cap on the human's steps is for most-reliable")
    helpers = {}
    if WITH_HUMAN in strategies:
        helpers[WITH_HUMAN] = human_helper(WITH_HUMAN, success, human_rate, human_motions)
    if human_steps is not None:
        helpers["most-reliable"] = human_helper("most-reliable", None, human_rate, human_motions, human_steps)
    elif (human_rate is not None or human_motions is not None) and WITH_HUMAN not in strategies:
        raise FoonkbError(f"human rates are for {WITH_HUMAN}, or most-reliable with a number of human steps")
    return helpers
