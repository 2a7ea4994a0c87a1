"""adapt: task trees for recipes the FOON has never seen."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from foonkb.adapt.folder import (
    ADAPT_FORMATS,
    refuse_json_among_recipes,
    write_adapted_folder,
)
from foonkb.cli.common import (
    DB_OPTION,
    Level,
    Similarity,
    open_knowledge_base,
    reports_errors,
    time_limit_option,
    write_or_print,
)
from foonkb.plan.strategies import (
    ADAPT_DESIGNS,
    DEFAULT_ADAPT_DESIGN,
    DEFAULT_ADAPT_STRATEGY,
    DEFAULT_MAX_ADDED_STEPS,
    DEFAULT_THRESHOLD,
    DEFAULT_TIME_LIMIT,
    PDDL_STRATEGIES,
    STRATEGIES,
)
from foonkb.runtime.errors import InputError


@click.command()
@click.argument("recipes", nargs=-1, required=True, type=click.Path())
@DB_OPTION
@click.option(
    "-s", "--strategy", type=click.Choice([s for s in STRATEGIES if not s.startswith("paper-") and s not in PDDL_STRATEGIES]),
    default=DEFAULT_ADAPT_STRATEGY, show_default=True,
    help="How the trees of the reference dish and of added ingredients are planned.",
)
@click.option(
    "-f", "--format", "output_format", type=click.Choice(list(ADAPT_FORMATS)), default="foon", show_default=True,
    help="foon: the adapted tree as a FOON file ('load --append' reads it), explained in # comments; "
    "json: tree, reference dish, ingredient mapping and verdict; html: an interactive page of the tree "
    "(a folder gets index.html too).",
)
@click.option(
    "-o", "--output", type=click.Path(),
    help="One recipe: write to this file ('-' or none: standard output). Several, or a folder: write one "
    "file per recipe, recipes.csv and summary.csv to this folder (default adapted/).",
)
@click.option(
    "--threshold", type=Similarity(), default=str(DEFAULT_THRESHOLD), show_default=True, metavar="SIMILARITY",
    help="Jaro-Winkler similarity (0-1] at which labels that differ count as matching when the reference "
    "dish is chosen (substitutes are judged by WordNet, never by spelling).",
)
@click.option(
    "--max-added-steps", type=click.IntRange(0, 1000), default=DEFAULT_MAX_ADDED_STEPS, show_default=True,
    help="An ingredient the kitchen lacks is added only if at most this many steps make it, from itself, "
    "the recipe's own and the default ingredients.",
)
@click.option(
    "--kitchen-only", is_flag=True,
    help="Never assume the cook brings a listed ingredient the kitchen cannot have: it is missing. "
    "By default the cook brings it, prepared as the FOON prepares it or its nearest kind of food.",
)
@click.option(
    "--level", type=Level(), default="1", show_default=True,
    help="FOON's level of detail an ingredient must be matched at for a tree to cover the recipe: 1 its "
    "label (or a substitute of its kind) in any state; 2 in the listed state too; 3 as itself, in the "
    "listed state. The verdict says the most detailed level each tree reaches.",
)
@time_limit_option("Optimal strategies: seconds per tree planned.", DEFAULT_TIME_LIMIT)
@click.option(
    "--design", type=click.Choice(ADAPT_DESIGNS), default=DEFAULT_ADAPT_DESIGN, show_default=True,
    help="skeleton (the default): the recipe's own ingredients, prepared, joined on the reference's vessel "
    "line (combine, heat) by role (foonkb/adapt/compose.py); edit (the default before): the reference dish's tree "
    "edited forward.",
)
@reports_errors
def adapt(
    recipes: tuple[str, ...],
    db_path: str,
    strategy: str,
    output_format: str,
    output: str | None,
    threshold: float,
    max_added_steps: int,
    kitchen_only: bool,
    level: int,
    time_limit: float,
    design: str,
) -> None:
    """Adapt task trees to RECIPES the FOON has never seen, given as ingredient lists.

    A recipe is a JSON file {"id", "type", "ingredients": [{"object", "state"}]}; a folder is
    searched for them. For each, the dish of its type whose ingredients match the recipe's best is
    the reference. By default (--design skeleton) the tree is composed of the recipe's own
    ingredients (each from the kitchen, a substitute of the same kind of food with its reason, or
    brought by the cook), each prepared to its listed state and joined by its role on the
    reference's vessel line (combine, heat); with --design edit the reference's tree is planned,
    the ingredients are mapped onto it and the food it does not list is dropped. Either tree is
    replayed from the kitchen and what the cook brings (listed in the output). Needs a knowledge
    base loaded with its dish categories (recipe_category.json) and derived. Exit status: 0 when
    every adapted tree replays from the kitchen, 1 otherwise (the trees are written all the same).
    """
    from foonkb.adapt.adapt import adapt_recipes
    from foonkb.adapt.options import AdaptOptions
    from foonkb.loader.recipes import recipe_paths

    files = recipe_paths(recipes)
    many = len(files) > 1 or any(Path(r).is_dir() for r in recipes)
    if many and output == "-":
        raise click.UsageError("several recipes are written as a folder of files: give -o FOLDER, not standard output")
    if output == "-":
        output = None
    if output_format == "json":
        refuse_json_among_recipes(Path(output or "adapted") if many else (Path(output) if output else None), recipes, many)
    kb = open_knowledge_base(db_path)
    options = AdaptOptions(strategy, threshold, time_limit, max_added_steps, not kitchen_only, level, design)
    adapter = kb.adapter(options)
    problems: list[InputError] | None = [] if many else None
    adaptations = adapt_recipes(adapter, files, progress=many and sys.stderr.isatty(), problems=problems)
    for problem in problems or []:
        click.echo(f"foonkb: {problem} (left out)", err=True)
    if not many:
        (adaptation,) = adaptations
        for line in _adaptation_lines(adaptation):
            click.echo(line, err=True)
        write_or_print(output, adaptation.written(output_format).encode(), [db_path, *files])
        if not adaptation.replays:
            sys.exit(1)
        return
    written = write_adapted_folder(adaptations, output or "adapted", output_format, [db_path, *files], problems or [])
    click.echo(written.summary_table(), nl=False)
    click.echo(f"wrote {written.written} file(s) to {written.folder}/")
    if written.failing:
        click.echo(
            f"foonkb: {len(written.failing)} of {len(adaptations)} adapted tree(s) do not replay from the kitchen "
            "(see recipes.csv)",
            err=True,
        )
        sys.exit(1)  # after the trees are written; recipes left out are told above
    if problems:
        click.echo(f"foonkb: {len(problems)} recipe file(s) left out (above); the others are written", err=True)
        sys.exit(1)


def _adaptation_lines(adaptation) -> list[str]:  # type: ignore[no-untyped-def]
    dish = adaptation.dish
    lines = [
        f"recipe {adaptation.recipe.id} ({adaptation.recipe.type}): "
        + (f"reference dish {dish.dish.describe()}, {dish.matched} ingredient(s) matched" if dish else "no dish")
        + f"; {len(adaptation.steps)} step(s) ({adaptation.reference_steps} before adapting); {adaptation.verdict}"
    ]
    lines.extend(f"  {m.describe()}" for m in adaptation.mappings)
    if adaptation.dropped:
        lines.append(f"  dropped (not in the recipe): {', '.join(adaptation.dropped)}")
    if adaptation.kept:
        lines.append(f"  kept though not in the recipe (the tree does not replay without): {', '.join(adaptation.kept)}")
    if adaptation.brought:
        lines.append(f"  the cook brings (the tree assumes the kitchen and these): {', '.join(o.describe() for o in adaptation.brought)}")
    return lines
