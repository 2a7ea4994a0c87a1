"""What every command shares: one-line errors and the exit status of a stop, the
knowledge base opened for one command (a :class:`foonkb.api.KnowledgeBase`), the options many
take and their click types."""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import Any, TypeVar

import click

from foonkb.render.outputs import write_file
from foonkb.runtime.errors import CommittedDespiteInterrupt, FoonkbError

F = TypeVar("F", bound=Callable[..., Any])


def stopped(terminated: bool | None = None) -> None:
    """Ctrl-C or SIGTERM stopped the command: say what is on disk, and exit accordingly."""
    from foonkb.runtime.termination import terminated as by_sigterm

    committed = "foonkb.runtime.database" in sys.modules and sys.modules["foonkb.runtime.database"].commit_count() > 0
    what = "stopped (SIGTERM)" if (by_sigterm() if terminated is None else terminated) else "interrupted (Ctrl-C)"
    if committed:  # the changes were committed before the signal came: they are saved
        click.echo(f"foonkb: {what} after the commit, which completed: the changes are saved", err=True)
        sys.exit(0)
    click.echo(f"foonkb: {what}; nothing was committed", err=True)
    sys.exit(143 if what.startswith("stopped") else 130)


def _is_duckdb_error(error: BaseException) -> bool:
    """A DuckDB error other than Ctrl-C's (sys.modules: a command that never imported DuckDB has none)."""
    duckdb = sys.modules.get("duckdb")
    return duckdb is not None and isinstance(error, duckdb.Error) and not _is_interrupt(error)


def _is_interrupt(error: BaseException) -> bool:
    """Ctrl-C, as Python raises it or as DuckDB reports a query it stopped (foonkb.runtime.interrupts):
    an InterruptException, or for some queries a RuntimeError 'Query interrupted'."""
    if isinstance(error, KeyboardInterrupt):
        return True
    import duckdb

    return isinstance(error, duckdb.InterruptException) or (
        isinstance(error, RuntimeError) and str(error) == "Query interrupted"
    )


def reports_errors(command: F) -> F:
    """Turn FoonkbError (and a few OS errors) into one line on stderr and exit status 1."""

    @functools.wraps(command)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return command(*args, **kwargs)
        except FoonkbError as error:
            click.echo(f"foonkb: {error}", err=True)
            sys.exit(1)
        except CommittedDespiteInterrupt as came:
            # The work is on disk: say so, and exit as a command that did its work.
            what = "SIGTERM" if came.terminated else "Ctrl-C"
            click.echo(f"foonkb: {what} came during the commit, which completed: the changes are saved", err=True)
            sys.exit(0)
        except BrokenPipeError:
            sys.stderr.close()  # the reader went away (`| head`): nothing to report
            sys.exit(1)
        except OSError as error:
            where = f"{error.filename}: " if error.filename else ""
            click.echo(f"foonkb: {where}{error.strerror or error}", err=True)
            sys.exit(1)
        except BaseException as error:  # last: anything else that is not Ctrl-C goes on as it was
            if isinstance(error, RuntimeError) and str(error).startswith("Symlink loop from "):
                # pathlib's resolve() on a link that points back at itself, for any path given
                where = str(error).removeprefix("Symlink loop from ").strip("'")
                click.echo(f"foonkb: {where}: a loop of symbolic links; give a file or folder", err=True)
                sys.exit(1)
            if _is_duckdb_error(error):
                # A query of foonkb's that DuckDB refused (a table of the knowledge base dropped
                # or altered by hand, say): one line, not a traceback.
                from foonkb.runtime.database import one_line

                click.echo(f"foonkb: {one_line(error)}", err=True)
                sys.exit(1)
            if not _is_interrupt(error):
                raise
            stopped()

    return wrapper  # type: ignore[return-value]


def open_kb(db_path: str, read_only: bool = True):  # type: ignore[no-untyped-def]
    """Open the knowledge base for this command; it is closed when the command ends, however it
    ends (in one process, a connection left open would block the next one to the same file)."""
    from foonkb.runtime.database import open_database
    from foonkb.runtime.interrupts import watch

    con = watch(open_database(db_path, read_only=read_only))  # Ctrl-C stops its running query
    click.get_current_context().call_on_close(lambda: _close(con))
    return con


def open_knowledge_base(db_path: str, read_only: bool = True):  # type: ignore[no-untyped-def]
    """The command's knowledge base (:class:`foonkb.api.KnowledgeBase`) on :func:`open_kb`'s
    connection: its planner reads the stale mark, not the fingerprint (only foonkb writes to it
    during the command), as the commands did before they went through the API."""
    from foonkb.api import KnowledgeBase

    return KnowledgeBase(open_kb(db_path, read_only), db_path, owns_connection=False, command=True)


def _close(con) -> None:  # type: ignore[no-untyped-def]
    """Close the command's connection with Ctrl-C held (it checkpoints the file): a Ctrl-C that came
    meanwhile is reported by what is on disk, not as click's 'Aborted!'."""
    import signal

    from foonkb.runtime.database import close_holding_interrupts

    received = close_holding_interrupts(con)
    if received:
        stopped(terminated=signal.SIGTERM in received)


DB_OPTION = click.option(
    "--db", "db_path", required=True, type=click.Path(dir_okay=False), help="The knowledge base (a DuckDB file)."
)
MEMORY_LIMIT_OPTION = click.option(
    "--memory-limit",
    metavar="SIZE",
    help="Cap DuckDB's memory for this command (e.g. 3GB); past it DuckDB spills to DB.tmp beside the "
    "database instead of growing. Default: DuckDB's own limit, 80% of RAM.",
)


def write_or_print(output: str | None, data: bytes, inputs: list) -> None:  # type: ignore[type-arg]
    """A command's one output: to the file ``-o`` names (written whole, never over an input), or
    to standard output without ``-o`` or with ``-o -``."""
    if output is None or output == "-":
        click.echo(data, nl=False)  # bytes go to the binary stream
        return
    write_file(output, data, inputs=inputs)
    click.echo(f"wrote {output}", err=True)


def parse_seconds(text: str, option: str) -> float:
    """A positive, finite number of seconds, or a one-line error naming the option."""
    import math

    from foonkb.runtime.errors import time_limit_problem

    try:
        seconds = float(text)
    except ValueError:
        raise FoonkbError(f"{option}: {text!r} is not a number of seconds") from None
    if not (math.isfinite(seconds) and seconds > 0):
        raise FoonkbError(f"{option}: give a positive number of seconds, not {text}")
    problem = time_limit_problem(seconds)
    if problem is not None:
        raise FoonkbError(f"{option}: {problem}")
    return seconds


class Seconds(click.ParamType):
    """A positive, finite number of seconds (``--time-limit``); a bad one is the one-line error
    :func:`parse_seconds` gives (exit status 1, as every FoonkbError; the group prints it)."""

    name = "seconds"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> float:
        if isinstance(value, float):
            return value
        return parse_seconds(str(value), param.opts[0] if param is not None else "seconds")


class Similarity(click.ParamType):
    """A similarity above 0 and at most 1 (adapt's ``--threshold``), or a one-line error."""

    name = "similarity"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> float:
        if isinstance(value, float):
            return value
        try:
            similarity = float(value)
        except ValueError:
            raise FoonkbError(f"--threshold: {value!r} is not a number") from None
        if not 0 < similarity <= 1:
            raise FoonkbError(f"--threshold: give a similarity above 0 and at most 1, not {value}")
        return similarity


class Probability(click.ParamType):
    """A probability exactly as written, a decimal or a fraction such as 9/10 (plan's ``--success``,
    above 0; ``--human-rate``, from 0): a :class:`fractions.Fraction`, or the one-line error of
    :func:`foonkb.plan.human_helper.probability` (exit status 1; the group prints it)."""

    name = "probability"

    def __init__(self, what: str, zero: bool) -> None:
        self.what = what
        self.zero = zero

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        from fractions import Fraction

        from foonkb.plan.human_helper import probability

        if isinstance(value, Fraction):
            return value
        return probability(value, self.what, self.zero)


class Level(click.Choice):
    """FOON's level of detail (1, 2, 3), shown as a choice and given to the command as an int."""

    def __init__(self) -> None:
        super().__init__(["1", "2", "3"])

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> int:
        return value if isinstance(value, int) else int(super().convert(value, param, ctx))


def time_limit_option(help: str, default: float | None = None) -> Callable[[F], F]:
    """``--time-limit SECONDS``, declared once for plan, adapt, derive and datalog (``time_limit``:
    a float, or None when the option has no default and is not given)."""
    return click.option(
        "--time-limit", "time_limit", type=Seconds(), metavar="SECONDS", help=help,
        default=None if default is None else str(default), show_default=default is not None,
    )
