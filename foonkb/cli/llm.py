"""check and consolidate: task trees a language model wrote, checked and made one."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from foonkb.adapt.folder import ADAPT_FORMATS
from foonkb.cli.common import (
    DB_OPTION,
    open_kb,
    reports_errors,
    write_or_print,
)
from foonkb.plan.strategies import (
    DEFAULT_MAX_ADDED_STEPS,
)
from foonkb.render.outputs import OutputFolder


@click.command()
@click.argument("tree", type=click.Path(dir_okay=False))
@click.option("--recipe", type=click.Path(dir_okay=False),
              help="The recipe the tree was written for: what the cook brings, and what must reach the dish.")
@DB_OPTION
@reports_errors
def check(tree: str, recipe: str | None, db_path: str) -> None:
    """Every defect of the task tree TREE (FOON JSON or text), one line each: step, object, rule.

    Rules (rules/check.dl): an object used that no earlier step made and that neither the kitchen
    holds nor the recipe lists; an ingredient in an output that no input of its step brought; a
    state change the knowledge base never saw for that food (rules/transitions.dl); a motion it
    does not know; a listed ingredient that never reaches the dish. Exit status 0: no defect; 1: some.
    """
    from foonkb.api import KnowledgeBase

    result = KnowledgeBase(open_kb(db_path), db_path, owns_connection=False).check(tree, recipe)
    for line in result.lines():
        click.echo(line)
    sys.exit(0 if result.ok else 1)


@click.command()
@click.argument("recipe", type=click.Path())
@click.argument("candidates", nargs=-1, type=click.Path(dir_okay=False))
@DB_OPTION
@click.option("-f", "--format", "output_format", type=click.Choice(list(ADAPT_FORMATS)), default="foon", show_default=True,
              help="foon: the tree as a FOON file, each step's source in a # line; json: adapt -f json's keys, "
              "kitchen and provenance; html: the interactive page.")
@click.option("-o", "--output", help="Write here (a folder for a folder of candidates); default: standard output.")
@click.option("--recipes", type=click.Path(file_okay=False),
              help="With a folder of candidates (K/ID.json): where the recipes are (TYPE/ID.json).")
@click.option("--motion-cost", type=click.Path(dir_okay=False),
              help="A JSON object of motion: cost (the lab's motion_cost.json); default: 1 - the KB's success rates.")
@click.option("--max-bridge-steps", type=click.IntRange(min=0), default=DEFAULT_MAX_ADDED_STEPS, show_default=True,
              help="On a derived KB, a gap no candidate covers is bridged with the FOON's tree for the object "
              "when it has at most this many steps (0: never).")
@reports_errors
def consolidate(recipe: str, candidates: tuple[str, ...], db_path: str, output_format: str, output: str | None,
                recipes: str | None, motion_cost: str | None, max_bridge_steps: int) -> None:
    """One task tree for RECIPE from the CANDIDATES a language model wrote for it.

    Labels are normalised to the knowledge base's (each merge with its reason), the candidates
    merged by motion and labels, and each candidate in turn repaired forward from the kitchen and
    what the cook brings until check passes; the tree that passes and replays with the fewest
    repairs is written, each step saying which candidates have it and every repair said. Greedy,
    not proven best. Given a folder laid out as K/ID.json (and --recipes), every recipe in it,
    one tree each and a summary table. Exit status 1 when a tree does not pass check and replay.
    """
    from foonkb.llm.consolidate import (
        SUMMARY_COLUMNS,
        Consolidator,
        folder_jobs,
        summary_rows,
    )

    folder = Path(recipe).is_dir()
    if folder and candidates:
        raise click.UsageError("give a folder of candidates alone, or a recipe and its candidate trees")
    if folder and recipes is None:
        raise click.UsageError("a folder of candidates needs --recipes FOLDER (where TYPE/ID.json are)")
    if folder and output == "-":
        raise click.UsageError("a folder of candidates is written as a folder of files: give -o FOLDER")
    con = open_kb(db_path)
    consolidator = Consolidator(con, motion_cost, max_bridge_steps)
    if not folder:
        (result,) = consolidator.consolidate_many([(recipe, candidates)])
        click.echo(f"recipe {result.recipe.id}: {result.verdict}", err=True)
        for repair in result.repairs:
            click.echo(f"  repair {repair.text()}", err=True)
        write_or_print(None if output == "-" else output, result.written(output_format).encode(), [db_path, recipe, *candidates])
        sys.exit(0 if result.passes else 1)
    from foonkb.adapt.batch import write_csv
    from foonkb.render.tables import markdown_table

    jobs, missing = folder_jobs(recipe, recipes or "")
    for line in missing:
        click.echo(f"foonkb: {line} (left out)", err=True)
    results = consolidator.consolidate_many(jobs, skip_unreadable=True)
    for result in results:
        for refused in result.refused:
            click.echo(f"foonkb: {refused} (left out)", err=True)
    destination = Path(output or "consolidated")
    with OutputFolder(destination, inputs=[db_path]) as out:
        for result in results:
            (out.staging / f"{result.recipe.id}{ADAPT_FORMATS[output_format]}").write_text(result.written(output_format), encoding="utf-8")
        write_csv((list(SUMMARY_COLUMNS), summary_rows(results)), out.staging / "summary.csv")
        written = len(out.names())
    click.echo(markdown_table(SUMMARY_COLUMNS, summary_rows(results)), nl=False)
    click.echo(f"wrote {written} file(s) to {destination}/")
    sys.exit(0 if all(r.passes for r in results) and not missing else 1)
