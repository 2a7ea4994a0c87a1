"""The ``foonkb`` command: thin wrappers that parse arguments, call one library function, print.

Every user error is a :class:`foonkb.runtime.errors.FoonkbError`, printed as one line on stderr with
exit status 1 (``FILE:LINE: message`` where a file is at fault); no tracebacks.
"""

from __future__ import annotations

import sys
from typing import Any

import click

from foonkb.cli import adapt, derive, explore, llm, load, plan
from foonkb.cli.common import stopped
from foonkb.runtime.errors import FoonkbError


class _Commands(click.Group):
    """The command group: a Ctrl-C or SIGTERM while click parses a command's options (before its
    own handling begins) is reported as any other stop, not as click's 'Aborted!' with exit 1; an
    option's value its type refuses, as one line with exit 1, as the commands' own errors."""

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            stopped()
        except FoonkbError as error:  # an option's value its click type refused (--time-limit abc)
            click.echo(f"foonkb: {error}", err=True)
            sys.exit(1)


@click.group(cls=_Commands, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="foonkb")
def main() -> None:
    """foonkb: a FOON knowledge base in DuckDB, with Datalog rules and task tree retrieval.

    Typical session: load a FOON, derive what the kitchen reaches, plan a task tree.

    \b
        foonkb load data/ --db foon.duckdb
        foonkb derive --db foon.duckdb
        foonkb plan "scrambled eggs" --db foon.duckdb
        foonkb adapt recipe.json --db foon.duckdb
        foonkb validate tree.txt --db foon.duckdb
        foonkb sql "select * from goals" --db foon.duckdb
        foonkb report --db foon.duckdb -o report/
    """
    from foonkb.runtime.termination import stop_on_sigterm

    stop_on_sigterm()  # SIGTERM stops a command as Ctrl-C does: nothing half-written stays



for command in (
    load.load, load.facts, load.stats, load.lexicon,
    derive.derive, derive.datalog,
    plan.plan, plan.pddl, plan.validate,
    adapt.adapt,
    llm.check, llm.consolidate,
    explore.export, explore.view, explore.sql, explore.report, explore.paper_table,
):
    main.add_command(command)

