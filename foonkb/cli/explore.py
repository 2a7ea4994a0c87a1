"""export, view, sql, report and paper-table: the knowledge base read, drawn and summed up."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import click

from foonkb.cli.common import (
    DB_OPTION,
    open_kb,
    open_knowledge_base,
    reports_errors,
    write_or_print,
)
from foonkb.plan.strategies import (
    NEIGHBOURHOOD_LIMIT,
)
from foonkb.runtime.errors import FoonkbError


@click.command()
@DB_OPTION
@click.option("-f", "--format", "output_format", type=click.Choice(["foon", "json", "graphml"]), default="foon",
              show_default=True, help="foon: FOON text; json: the JSON subgraph form (both load back); graphml: the graph.")
@click.option("-o", "--output", metavar="FILE", help="Write here (whole or not at all); default or -: standard output.")
@click.option("--goal", metavar="GOAL", help="Only GOAL's sub-network: the units that make it, those that make their "
              "inputs, and so on to the kitchen (GOAL as plan takes it; needs derive).")
@reports_errors
def export(db_path: str, output_format: str, output: str | None, goal: str | None) -> None:
    """Write the merged universal FOON (or a goal's sub-network) back out.

    FOON text and the JSON subgraph form load back into the same units and objects; GraphML opens
    in networkx, Gephi and Cytoscape (a node per object and per unit, edges input -> unit -> output).

    \b
        foonkb export --db foon.duckdb -o merged.txt
        foonkb export --db foon.duckdb -f graphml --goal "greek salad" -o salad.graphml
    """
    from foonkb.render.export import export_text

    kb = open_knowledge_base(db_path)
    object_id = None if goal is None else kb.goal(goal).object_id
    text = export_text(kb.con, output_format, object_id)
    write_or_print(output, text.encode("utf-8"), [db_path])


@click.command()
@click.argument("object_text", metavar="OBJECT")
@DB_OPTION
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write the page to this file ('-' or none: standard output).")
@click.option(
    "--limit", type=click.IntRange(1), default=NEIGHBOURHOOD_LIMIT, show_default=True,
    help="At most this many units on the page, nearest first (the page says how many there are).",
)
@reports_errors
def view(object_text: str, db_path: str, output: str | None, limit: int) -> None:
    """Look at the corpus around OBJECT: an interactive HTML page of the units that make it and
    use it, and the units that make their inputs and use their outputs (two levels out).

    OBJECT is a label (of a goal, else of a unique FOON object), a JSON object as plan takes it,
    or an object id. The page needs no network. Needs 'foonkb derive' to have run.
    """
    from foonkb.render.view import object_page

    if output in (None, "-") and sys.stdout.isatty():
        raise click.UsageError("an HTML page is not for the terminal: give -o FILE.html")
    kb = open_knowledge_base(db_path)
    focus = kb.goal(object_text)
    page, shown, total = object_page(kb.planner, focus, kb.planner.kitchen(), limit)
    click.echo(f"{focus.obj.describe()} (object {focus.object_id}): {shown} of {total} unit(s) around it", err=True)
    write_or_print(output, page.encode("utf-8"), [db_path])


@click.command("paper-table")
@DB_OPTION
@click.option("--goals", "limit", type=click.IntRange(1), help="Only the first N goals (the paper's tables: 5).")
@click.option(
    "-f", "--format", "output_format", type=click.Choice(["table", "csv", "json"]), default="table", show_default=True,
    help="table: the tables as Markdown; csv or json: a row per goal and strategy (goal, object_id, strategy, "
    "units, lines, replays, success_probability) of the paper's and foonkb's greedy strategies.",
)
@reports_errors
def paper_table(db_path: str, limit: int | None, output_format: str) -> None:
    """Print the seed paper's Tables 1 and 2 from the data, then foonkb's strategies beside them.

    Table 1 counts the lines of each paper-mode output file and Table 2 its units; both say
    whether the tree replays from the kitchen. The last table plans the same goals under idfs,
    h1 and h2. Needs 'foonkb derive' to have run on the database.
    """
    from foonkb.query import QueryResult, format_result
    from foonkb.report.paper_table import TABLE_COLUMNS, paper_table_rows, paper_tables

    planner = open_knowledge_base(db_path).planner
    kitchen = planner.kitchen()
    goals = planner.goals()[:limit]
    if not goals:
        raise FoonkbError(f"{db_path}: the knowledge base has no goals (load a goals file with --goals)")
    if output_format != "table":
        rows = paper_table_rows(planner, goals, kitchen)
        click.echo(format_result(QueryResult(TABLE_COLUMNS, rows), output_format), nl=False)
        return
    click.echo(paper_tables(planner, goals, kitchen), nl=False)


def _script_text(path: str) -> tuple[str, str]:
    """A query file by path, or else by its path under queries/ as installed with foonkb."""
    from foonkb.runtime.resources import query_path
    from foonkb.runtime.textfile import read_text_file

    if path == "-":  # standard input, once
        return "<stdin>", sys.stdin.read()
    given = Path(path)
    if given.exists() or given.is_symlink():  # a file; a device, a pipe or a link loop: its own error
        return path, read_text_file(given)
    inside = query_path(path.removeprefix("queries/"))
    if inside.is_file():
        return path, inside.read_text(encoding="utf-8")
    raise FoonkbError(f"{path}: no such query file (nor under foonkb's queries/)")


class _TableFormat(click.Choice):
    """sql's -f/--format, as every command's -f: a value that names a query file is told where
    query files go (sql's -f used to be --file)."""

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, str) and value not in self.choices and (
            value == "-" or value.lower().endswith(".sql") or Path(value).exists()
        ):
            self.fail(f"{value!r} is a query file: -f is --format, as in every foonkb command; give the file with --file {value}", param, ctx)
        return super().convert(value, param, ctx)


@click.command()
@click.argument("query", required=False)
@DB_OPTION
@click.option("--file", "files", multiple=True, type=click.Path(dir_okay=False),
              help="Run this .sql file, - for standard input (repeatable: run in order on one connection, before QUERY).")
@click.option("-p", "--param", "params", multiple=True, metavar="NAME=VALUE",
              help="Bind $NAME (repeatable). VALUE is read as JSON when it parses (42, true, [1, 2]), else as text.")
@click.option("-f", "--format", "output_format", type=_TableFormat(["table", "csv", "json"]), default="table",
              show_default=True, help="table: aligned, for people; csv or json: for pipes.")
@click.option("--write", is_flag=True, help="Open the database for writing (default: read-only).")
@reports_errors
def sql(query: str | None, db_path: str, files: tuple[str, ...], params: tuple[str, ...], output_format: str, write: bool) -> None:
    """Run SQL on the knowledge base and print the last statement's result.

    \b
    foonkb sql "select motion, count(*) n from units group by all order by n desc" --db foon.duckdb
    foonkb sql --file queries/analytics/motion_frequency.sql --db foon.duckdb -f csv
    foonkb sql --file queries/plan/find_goal.sql --db foon.duckdb --param label="greek salad"

    Files under queries/ are found in the installed package too. The database is an ordinary
    DuckDB file: 'duckdb foon.duckdb' or duckdb.connect("foon.duckdb") open it as well.

    Without --write nothing outside the result can change: the database is opened read-only and
    the query gets no file, network or extension access (ATTACH, COPY ... TO, EXPORT, read_csv,
    INSTALL and LOAD are refused) and cannot change settings. With --write the whole script runs
    in one transaction: if any statement fails, nothing of it is kept.
    """
    from foonkb.query import (
        format_result,
        parse_param,
        run_in_transaction,
        run_script,
        sandbox,
    )

    if not files and query is None:
        raise click.UsageError("give a QUERY or --file FILE")
    if files.count("-") > 1:
        raise click.UsageError("--file - reads standard input, which can be read once")
    scripts = [_script_text(path) for path in files] + ([("query", query)] if query is not None else [])
    bound = dict(parse_param(p) for p in params)
    con = open_kb(db_path, read_only=not write)
    if write:
        result = run_in_transaction(con, scripts, bound)
    else:
        sandbox(con)
        result = run_script(con, scripts, bound)
    click.echo(format_result(result, output_format), nl=False)


@click.command()
@DB_OPTION
@click.option("-o", "--output", "out_dir", default="report", show_default=True, type=click.Path(file_okay=False),
              help="Folder for report.md and its PNG plots.")
@click.option("--recipes", multiple=True, type=click.Path(),
              help="Recipe files or folders (ingredient lists) to adapt for a section of their own (repeatable).")
@reports_errors
def report(db_path: str, out_dir: str, recipes: tuple[str, ...]) -> None:
    """Run every analytics query and write a Markdown report with plots.

    Tables: motion, object and state frequency, units per recipe, the most shared intermediate
    objects, recipes per dish; after 'foonkb derive' also which goals the kitchen reaches, the
    depth histogram, the kitchen items most trees need, and task tree sizes per goal and strategy.
    Plots (PNG, matplotlib: from a clone, .venv/bin/pip install -e '.[report]'): motion frequency, depth histogram, tree sizes.
    With --recipes, a section on adapting them (foonkb adapt): per type, trees that replay and cover.
    """
    from foonkb.report.report import write_report

    con = open_kb(db_path)
    path = write_report(con, db_path, out_dir, progress=lambda title: click.echo(f"  {title}", err=True), recipes=recipes)
    click.echo(f"wrote {path}")
