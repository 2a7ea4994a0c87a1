"""``foonkb report``: every analytics query, as one Markdown report with PNG plots.

Runs ``queries/analytics/*.sql`` (one question per file) and, when ``foonkb derive`` has run, the
reachability questions and the task tree sizes of every goal under every strategy. Writes
``report.md`` and its plots into one folder: motion frequency bars, a depth histogram of
reachable objects, and tree sizes per goal and strategy. Plots need matplotlib (the ``report``
extra); everything is written to a temporary sibling folder first and moved into place at the end
(:class:`foonkb.render.outputs.OutputFolder`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import duckdb

from foonkb.plan.planner import DERIVED_TABLES
from foonkb.query import QueryResult, display_rows, run_script
from foonkb.render.outputs import OutputFolder
from foonkb.render.tables import markdown_table
from foonkb.runtime.database import table_names
from foonkb.runtime.errors import FoonkbError
from foonkb.runtime.resources import query_text

TOP = 15  # rows of each table in the report (the query files give them all)


@dataclass(frozen=True)
class Plot:
    """A bar chart of a section's first two columns."""

    file: str
    title: str
    xlabel: str
    horizontal: bool
    top: int | None = None  # only the first rows


@dataclass(frozen=True)
class Section:
    title: str
    query: str  # under queries/analytics/
    needs_derive: bool = False
    plot: Plot | None = None
    per_file: bool = False  # a question about each source file: one meaningless row on a merged FOON of one file


SECTIONS = (
    Section(
        "Motion frequency",
        "motion_frequency.sql",
        plot=Plot("motion_frequency.png", "Motions by number of units (top 20)", "units", horizontal=True, top=20),
    ),
    Section("Object frequency", "object_frequency.sql"),
    Section("State frequency", "state_frequency.sql"),
    Section("Units per recipe", "units_per_recipe.sql", per_file=True),
    Section("Most shared intermediate objects", "shared_intermediates.sql", per_file=True),
    Section("Recipes per dish", "recipes_per_dish.sql", per_file=True),
    Section("Names that look like typos", "label_lint.sql"),
    Section("Goals the kitchen can reach", "goal_reachability.sql", needs_derive=True),
    Section(
        "Depth of reachable objects",
        "depth_histogram.sql",
        needs_derive=True,
        plot=Plot("depth_histogram.png", "Reachable objects by depth (rounds from the kitchen)", "depth", horizontal=False),
    ),
    Section("Kitchen items the most trees need", "kitchen_unlocks.sql", needs_derive=True),
)


def rerun_command(db_name: str, query: str) -> str:
    """The command that reruns one analytics query (``foonkb sql --db DB --file ...``)."""
    import shlex

    return f"foonkb sql --db {shlex.quote(db_name)} --file queries/analytics/{query}"


def source_files(con: duckdb.DuckDBPyConnection) -> int:
    """How many source files the knowledge base was read from."""
    ((files,),) = con.execute(query_text("catalog/source_files.sql")).fetchall()
    return files


def _pyplot():  # type: ignore[no-untyped-def]
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise FoonkbError("foonkb report draws its plots with matplotlib: from a clone of foonkb, .venv/bin/pip install -e '.[report]'") from None
    return plt


def _header_comment(sql: str) -> str:
    """The first paragraph of a query file's header comment: the question it answers."""
    lines = []
    for line in sql.splitlines():
        if not line.startswith("--") or line.startswith("--   "):
            break
        lines.append(line[2:].strip())
    return " ".join(lines)


def _bar_chart(path: Path, plot: Plot, rows: list[tuple]) -> None:  # type: ignore[type-arg]
    plt = _pyplot()
    rows = rows[: plot.top] if plot.top else rows
    labels, values = [str(r[0]) for r in rows], [r[1] for r in rows]
    fig, ax = plt.subplots(figsize=(8, max(3, 0.3 * len(labels)) if plot.horizontal else 4))
    if plot.horizontal:
        ax.barh(labels[::-1], values[::-1], color="#4c72b0")
    else:
        ax.bar(labels, values, color="#4c72b0")
        ax.set_ylabel("objects")
    ax.set_xlabel(plot.xlabel)
    ax.set_title(plot.title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _tree_size_chart(path: Path, goals: list[str], sizes: dict[str, list[int | None]]) -> None:
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(max(8, 0.5 * len(goals)), 4.5))
    width = 0.8 / max(1, len(sizes))
    for index, (strategy, values) in enumerate(sizes.items()):
        positions = [g + index * width for g in range(len(goals))]
        ax.bar(positions, [v or 0 for v in values], width=width, label=strategy)
    ax.set_xticks([g + 0.4 - width / 2 for g in range(len(goals))])
    ax.set_xticklabels(goals, rotation=60, ha="right", fontsize=8)
    ax.set_ylabel("functional units")
    ax.set_title("Task tree size per goal and strategy (0: no tree)")
    ax.legend(fontsize=8, ncol=3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _optimal_chart(path: Path, goals: list[str], answers) -> None:  # type: ignore[no-untyped-def]
    """Two panels per goal: idfs against fewest-units (units), h1 against most-reliable (probability)."""
    from foonkb.report.paper_table import GREEDY_AGAINST_OPTIMAL, measure

    plt = _pyplot()
    fig, (units_ax, reliable_ax) = plt.subplots(2, 1, figsize=(max(8, 0.5 * len(goals)), 8), sharex=True)
    positions = range(len(goals))
    # The first two pairings of paper-table's comparison: idfs against fewest-units (units), h1
    # against most-reliable (success probability).
    for ax, (greedy, best, what) in zip((units_ax, reliable_ax), GREEDY_AGAINST_OPTIMAL):
        for offset, strategy, colour in ((-0.2, greedy, "#dd8452"), (0.2, best, "#4c72b0")):
            values = [measure(a, what) or 0 for a in answers[strategy]]
            ax.bar([p + offset for p in positions], values, width=0.4, label=strategy, color=colour)
        ax.set_ylabel("functional units" if what == "units" else f"{what} (log)")
        ax.legend(fontsize=8)
    reliable_ax.set_yscale("log")
    reliable_ax.set_xticks(list(positions))
    reliable_ax.set_xticklabels(goals, rotation=60, ha="right", fontsize=8)
    units_ax.set_title("Greedy against optimal task trees per goal (no bar: no tree)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _helper_chart(path: Path, goals: list[str], answers, helped) -> None:  # type: ignore[no-untyped-def]
    """One panel per threshold: human steps under with-human against the greedy baseline."""
    from foonkb.plan.optimal import HumanHelper
    from foonkb.render.answer import VALID
    from foonkb.report.paper_table import greedy_handover

    plt = _pyplot()
    fig, axes = plt.subplots(len(helped), 1, figsize=(max(8, 0.5 * len(goals)), 4 * len(helped)), sharex=True)
    positions = range(len(goals))
    for ax, (threshold, column) in zip(axes, helped.items()):
        joint = [a.tree.human_steps if a.status == VALID else 0 for a in column]
        greedy = [
            (greedy_handover(r.tree, HumanHelper(success=threshold)) or 0) if a.status == VALID else 0
            for a, r in zip(column, answers["most-reliable"])
        ]
        ax.bar([p - 0.2 for p in positions], greedy, width=0.4, label="greedy baseline", color="#dd8452")
        ax.bar([p + 0.2 for p in positions], joint, width=0.4, label="with-human (joint, proven)", color="#4c72b0")
        ax.set_ylabel(f"human steps, P = {float(threshold):g}")
        ax.legend(fontsize=8)
    axes[-1].set_xticks(list(positions))
    axes[-1].set_xticklabels(goals, rotation=60, ha="right", fontsize=8)
    axes[0].set_title("Steps a human helper takes over so that the plan succeeds with probability P")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _table(result: QueryResult, limit: int = TOP) -> str:
    more = f"\n({len(result.rows) - limit} more rows: run the query for all)\n" if len(result.rows) > limit else ""
    return markdown_table(result.columns, display_rows(result.rows[:limit])) + more


def write_report(
    con: duckdb.DuckDBPyConnection,
    db_name: str,
    out_dir: str | Path,
    progress: Callable[[str], None] = lambda _: None,
    recipes: Sequence[str | Path] = (),
) -> Path:
    """Write ``report.md`` and its plots into ``out_dir``; returns the report's path. ``recipes``
    (files or folders of recipes given as ingredient lists) adds a section on adapting them."""
    _pyplot()  # fail before any work when matplotlib is missing
    derived = {*DERIVED_TABLES, "missing"} <= table_names(con)
    if recipes:  # what --recipes needs, before any section runs
        from foonkb.adapt.adapt import dish_types
        from foonkb.loader.recipes import recipe_paths

        if not derived:
            raise FoonkbError(f"report --recipes: run 'foonkb derive --db {db_name}' first")
        try:
            dish_types(con)
        except FoonkbError as error:
            raise FoonkbError(f"report --recipes: {error}") from None
        recipes = recipe_paths(recipes)
    out = Path(out_dir)
    with OutputFolder(out, inputs=[db_name]) as staged:
        work = staged.staging
        stats = run_script(con, [("stats.sql", query_text("stats.sql"))], {})
        parts = [
            f"# foonkb report: {Path(db_name).name}\n",
            "Every table comes from a query file under `queries/analytics/`; each section names the command that reruns it.\n",
            "## Overview\n",
            markdown_table(["measure", "value"], [[c.replace("_", " "), v] for c, v in zip(stats.columns, stats.rows[0])]),
        ]
        if not derived:
            parts.append(f"\nReachability sections are left out: run `foonkb derive --db {db_name}` first.\n")
        one_file = source_files(con) < 2
        skipped = [s.title for s in SECTIONS if s.per_file and one_file]
        if skipped:
            parts.append(
                f"\n{', '.join(skipped[:-1])} and {skipped[-1]} are left out: they count each source file as a "
                "recipe, and this knowledge base was read from one file (a merged FOON, such as the universal FOON), "
                "so they would tell nothing (one row about that file, or none).\n"
            )
        for section in SECTIONS:
            if (section.needs_derive and not derived) or section.title in skipped:
                continue
            progress(section.title)
            sql = query_text(f"analytics/{section.query}")
            result = run_script(con, [(section.query, sql)], {})
            rerun = rerun_command(db_name, section.query)
            parts.append(f"\n## {section.title}\n\n{_header_comment(sql)} (`queries/analytics/{section.query}`: `{rerun}`)\n")
            if section.plot is not None and result.rows:
                _bar_chart(work / section.plot.file, section.plot, result.rows)
                parts.append(f"\n![{section.title.lower()}]({section.plot.file})\n")
            parts.append("\n" + _table(result))
        if derived:
            progress("Task tree sizes")
            parts.append(_tree_sizes(con, db_name, work))
        if recipes:
            progress("Adapted recipes")
            parts.append(_adapted_recipes(con, db_name, work, recipes))
        (work / "report.md").write_text("\n".join(parts), encoding="utf-8")
    return out / "report.md"


TREES = "trees"  # the report's folder of tree pages


def _tree_sizes(con: duckdb.DuckDBPyConnection, db_name: str, work: Path) -> str:
    from foonkb.plan.planner import Planner
    from foonkb.render.answer import write_pages
    from foonkb.render.outputs import INDEX_STEM, goal_file_names
    from foonkb.report.paper_table import (
        all_answers,
        greedy_against_optimal,
        helper_answers,
        helper_table,
    )

    planner = Planner(con, db_name)
    goals = planner.goals()
    if not goals:
        return "\n## Task tree sizes\n\nThe knowledge base has no goals.\n"
    answers = all_answers(planner, goals, planner.kitchen())
    sizes = {s: [len(a.tree.steps) if a.tree.steps else None for a in column] for s, column in answers.items()}
    replays = {s: [a.status for a in column] for s, column in answers.items()}
    _tree_size_chart(work / "tree_sizes.png", [g.label for g in goals], sizes)
    # Every tree as an interactive page: one per goal with a view per strategy (trees/index.html).
    (work / TREES).mkdir()
    per_goal = {goal.object_id: [column[i] for column in answers.values()] for i, goal in enumerate(goals)}
    names = goal_file_names(goals, [INDEX_STEM])
    links = write_pages(work / TREES, goals, names, per_goal, f"foonkb task trees: {Path(db_name).name}")

    def cell(strategy: str, i: int) -> str:
        size = f"{sizes[strategy][i] if sizes[strategy][i] is not None else '-'}"
        link = links.get((goals[i].object_id, strategy))
        return f"[{size}]({TREES}/{link}) ({replays[strategy][i]})" if link else f"{size} ({replays[strategy][i]})"

    rows = [[goal.label] + [cell(s, i) for s in sizes] for i, goal in enumerate(goals)]
    _optimal_chart(work / "greedy_vs_optimal.png", [g.label for g in goals], answers)
    helped = helper_answers(planner, goals, planner.kitchen())
    _helper_chart(work / "human_helper.png", [g.label for g in goals], answers, helped)
    return (
        "\n## Task tree sizes per goal and strategy\n\n"
        "Functional units per tree, and whether the tree replays from the kitchen (`foonkb validate`'s "
        "check); `-` where the strategy gives no tree. Each size links to the tree's interactive page "
        f"([all trees]({TREES}/index.html)).\n\n![tree sizes](tree_sizes.png)\n\n"
        + markdown_table(["goal"] + list(sizes), rows)
        + "\n## Greedy against optimal task trees\n\n"
        "Each greedy strategy beside the objective it approximates: `idfs` against `fewest-units` "
        "(units), `h1` against `most-reliable` (success probability, the product of the steps' motion "
        "rates), `h2` against `fewest-inputs` (input objects over all steps). The optimal trees are "
        "proven by clingo (`rules/optimal_tree.lp`).\n\n![greedy against optimal](greedy_vs_optimal.png)\n\n"
        + greedy_against_optimal(answers, [g.label for g in goals])
        + "\n## Plans with a human helper\n\n"
        "The fewest steps a human helper (succeeding always) takes over so that the whole plan succeeds "
        "with probability P (`with-human`: tree and allocation chosen together and proven by clingo), "
        "beside the greedy baseline: the most reliable tree, then its least reliable steps to the human "
        "until P is met.\n\n![human helper](human_helper.png)\n\n"
        + helper_table(answers, helped, [g.label for g in goals])
    )


def _adapted_recipes(con: duckdb.DuckDBPyConnection, db_name: str, work: Path, recipes: Sequence[str | Path]) -> str:
    from foonkb.adapt.adapt import Adapter, adapt_recipes
    from foonkb.adapt.batch import SUMMARY_COLUMNS, summarise, summary_rows
    from foonkb.plan.planner import Planner

    planner = Planner(con, db_name)
    results = adapt_recipes(Adapter(con, planner, planner.kitchen()), recipes)
    summary = summarise(results)
    _adaptation_chart(work / "adapted_recipes.png", [row for row in summary if row.type != "all"])
    return (
        "\n## Adapted recipes\n\n"
        f"{len(results)} recipes given as ingredient lists, each adapted from the most similar dish of its "
        "type (`foonkb adapt`): trees that replay from the kitchen, and that also cover every listed "
        "ingredient (in the listed state or as a named substitute).\n\n![adapted recipes](adapted_recipes.png)\n\n"
        + markdown_table(SUMMARY_COLUMNS, summary_rows(summary))
    )


def _adaptation_chart(path: Path, summary) -> None:  # type: ignore[no-untyped-def]
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(max(6, 0.9 * len(summary)), 4))
    types = [row.type for row in summary]
    both = [row.replaying_and_covering for row in summary]
    replay_only = [row.replaying - row.replaying_and_covering for row in summary]
    neither = [row.recipes - row.replaying for row in summary]
    ax.bar(types, both, label="replays and covers", color="#4c9a2a")
    ax.bar(types, replay_only, bottom=both, label="replays, ingredients missing", color="#f2c14e")
    ax.bar(types, neither, bottom=[a + b for a, b in zip(both, replay_only)], label="does not replay", color="#c0392b")
    ax.set_ylabel("recipes")
    ax.set_title("Adapted recipes per dish type")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
