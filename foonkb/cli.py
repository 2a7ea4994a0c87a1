"""The ``foonkb`` command: thin wrappers that parse arguments, call one library function, print.

Every user error is a :class:`foonkb.errors.FoonkbError`, printed as one line on stderr with
exit status 1 (``FILE:LINE: message`` where a file is at fault); no tracebacks.
"""

from __future__ import annotations

import functools
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import click

from foonkb.errors import FoonkbError

F = TypeVar("F", bound=Callable[..., Any])


def reports_errors(command: F) -> F:
    """Turn FoonkbError (and a few OS errors) into one line on stderr and exit status 1."""

    @functools.wraps(command)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return command(*args, **kwargs)
        except FoonkbError as error:
            click.echo(f"foonkb: {error}", err=True)
            sys.exit(1)
        except BrokenPipeError:
            sys.stderr.close()  # the reader went away (`| head`): nothing to report
            sys.exit(1)
        except OSError as error:
            where = f"{error.filename}: " if error.filename else ""
            click.echo(f"foonkb: {where}{error.strerror or error}", err=True)
            sys.exit(1)

    return wrapper  # type: ignore[return-value]


DB_OPTION = click.option(
    "--db", "db_path", required=True, type=click.Path(dir_okay=False), help="The knowledge base (a DuckDB file)."
)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="foonkb")
def main() -> None:
    """foonkb: a FOON knowledge base in DuckDB, with Datalog rules and task tree retrieval.

    Typical session: load a FOON, derive what the kitchen reaches, plan a task tree.

        foonkb load data/ --db foon.duckdb

        foonkb stats --db foon.duckdb
    """


@main.command()
@click.argument("paths", nargs=-1, required=True, type=click.Path())
@DB_OPTION
@click.option("--kitchen", type=click.Path(dir_okay=False), help="Kitchen items (JSON list of objects).")
@click.option("--goals", type=click.Path(dir_okay=False), help="Goal objects (JSON list of objects).")
@click.option("--utensils", type=click.Path(dir_okay=False), help="Utensil labels, one a line.")
@click.option("--motions", type=click.Path(dir_okay=False), help="Motion success rates: motion<TAB>rate.")
@click.option(
    "--skip-bad-blocks",
    is_flag=True,
    help="Leave out blocks with no motion or two motions (warned and recorded in load_warnings) "
    "instead of failing.",
)
@reports_errors
def load(
    paths: tuple[str, ...],
    db_path: str,
    kitchen: str | None,
    goals: str | None,
    utensils: str | None,
    motions: str | None,
    skip_bad_blocks: bool,
) -> None:
    """Load FOON files or folders into one universal FOON in the database.

    PATHS are FOON files (.txt in the simple, numbered or lab form; .json subgraphs) or folders
    of them. In a folder, kitchen.json, goal_nodes.json, utensils.txt and motion.txt are taken
    as the side files unless an option names others. The load replaces what the database held,
    in one transaction: on any error the file is left exactly as it was.
    """
    from foonkb.loader import Sidecars, load as load_files

    started = time.perf_counter()
    given = Sidecars(*(Path(p) if p else None for p in (kitchen, goals, utensils, motions)))
    result = load_files(paths, db_path, given, skip_bad_blocks=skip_bad_blocks, progress=True)
    kb, sidecars = result.kb, result.sidecars
    for source in kb.sources:
        for warning in source.skipped:
            click.echo(f"foonkb: warning: skipped block: {warning}", err=True)
    elapsed = time.perf_counter() - started
    click.echo(
        f"loaded {len(kb.units)} units, {kb.foon_object_count} objects from {len(kb.sources)} file(s) "
        f"into {db_path} in {elapsed:.2f} s"
    )
    for role, path in sidecars.__dict__.items():
        click.echo(f"  {role}: {path if path else '(none)'}")


@main.command()
@DB_OPTION
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False), help="Folder for the .facts files.")
@reports_errors
def facts(db_path: str, out_dir: str) -> None:
    """Write the base relations as Soufflé .facts files (TAB-separated), the inputs of rules/."""
    from foonkb.database import open_database
    from foonkb.loader import export_facts

    con = open_database(db_path)
    counts = export_facts(con, out_dir)
    for relation, count in counts.items():
        click.echo(f"{relation}.facts\t{count}")


@main.command()
@DB_OPTION
@reports_errors
def stats(db_path: str) -> None:
    """Counts of units, objects, motions, recipes and kitchen coverage."""
    from foonkb.database import open_database
    from foonkb.resources import query_text

    con = open_database(db_path)
    result = con.execute(query_text("stats.sql"))
    names = [column[0] for column in result.description]
    row = result.fetchall()[0]
    width = max(len(name) for name in names)
    for name, value in zip(names, row):
        click.echo(f"{name.replace('_', ' '):<{width}}  {value}")


ENGINE_OPTION = click.option(
    "--engine",
    type=click.Choice(["auto", "souffle", "duckdb"]),
    default="auto",
    show_default=True,
    help="souffle: the real binary ($FOONKB_SOUFFLE or on PATH); duckdb: the embedded engine; "
    "auto: souffle when present, else duckdb.",
)
JOBS_OPTION = click.option("-j", "--jobs", type=click.IntRange(1), default=1, show_default=True, help="Soufflé threads.")


@main.command()
@click.argument("program", type=click.Path(dir_okay=False))
@click.option("-F", "fact_dir", default=".", show_default=True, type=click.Path(file_okay=False), help="Folder of .facts files.")
@click.option("-D", "out_dir", default=".", show_default=True, type=click.Path(file_okay=False), help="Folder for output .csv files.")
@ENGINE_OPTION
@JOBS_OPTION
@click.option("--compiled", is_flag=True, help="With souffle: compile the program (-c) instead of interpreting it.")
@reports_errors
def datalog(program: str, fact_dir: str, out_dir: str, engine: str, jobs: int, compiled: bool) -> None:
    """Run a Soufflé program like `souffle -F FACTS -D OUT PROGRAM`.

    Reads each .input relation from FACTS/<relation>.facts (TAB-separated) and writes each
    .output relation to OUT/<relation>.csv, with either engine, so switching engines changes no file.
    """
    from foonkb.datalog import run

    started = time.perf_counter()
    used = run(program, fact_dir, out_dir, engine=engine, jobs=jobs, compiled=compiled)
    click.echo(f"engine: {used}; outputs in {out_dir} ({time.perf_counter() - started:.2f} s)", err=True)


@main.command()
@DB_OPTION
@ENGINE_OPTION
@JOBS_OPTION
@reports_errors
def derive(db_path: str, engine: str, jobs: int) -> None:
    """Run rules/ on the knowledge base and store the derived relations as tables.

    Adds reachable, feasible, depth, unit_depth, required, produces, stood_for, bare_tool,
    blocked and missing to the database, ready for SQL.
    """
    from foonkb.derive import derive as run_derive

    result = run_derive(db_path, engine=engine, jobs=jobs)
    click.echo(f"engine: {result.engine}; derived in {result.seconds:.2f} s")
    for relation, count in result.counts.items():
        click.echo(f"  {relation:<12} {count}")


if __name__ == "__main__":
    main()
