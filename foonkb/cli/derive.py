"""derive and datalog: the rules run on a knowledge base, or a Soufflé program on files or on it."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import click

from foonkb.cli.common import (
    DB_OPTION,
    MEMORY_LIMIT_OPTION,
    open_kb,
    open_knowledge_base,
    reports_errors,
    time_limit_option,
)
from foonkb.render.outputs import OutputFolder
from foonkb.runtime.errors import FoonkbError

ENGINE_OPTION = click.option(
    "--engine",
    type=click.Choice(["auto", "souffle", "duckdb"]),
    default="auto",
    show_default=True,
    help="souffle: the real binary ($FOONKB_SOUFFLE or on PATH); duckdb: the embedded engine; "
    "auto: souffle when present, else duckdb.",
)
JOBS_OPTION = click.option("-j", "--jobs", type=click.IntRange(1), default=1, show_default=True, help="Soufflé threads.")
DATALOG_TIME_LIMIT = time_limit_option(
    help="Stop the evaluation after this long, with an error, in case the program never terminates "
    "(default: no limit; Ctrl-C stops it too).",
)


@click.command()
@click.argument("program", type=click.Path(dir_okay=False))
@click.option("-F", "fact_dir", type=click.Path(file_okay=False), help="Folder of .facts files.  [default: .]")
@click.option("-D", "out_dir", type=click.Path(file_okay=False), help="Folder for output .csv files.  [default: .]")
@click.option(
    "--db", "db_path", type=click.Path(dir_okay=False),
    help="Run on this knowledge base instead of files: .input relations are read from its tables and "
    "views, .output relations are stored back as tables (or printed with --print).",
)
@click.option("--print", "print_outputs", is_flag=True, help="With --db: print the outputs instead of storing them.")
@click.option("-f", "--format", "output_format", type=click.Choice(["table", "csv", "json"]), default="table", show_default=True,
              help="With --print: how to print them (csv: one relation only).")
@ENGINE_OPTION
@JOBS_OPTION
@click.option("--compiled", is_flag=True, help="With souffle: compile the program (-c) instead of interpreting it.")
@DATALOG_TIME_LIMIT
@MEMORY_LIMIT_OPTION
@reports_errors
def datalog(
    program: str, fact_dir: str | None, out_dir: str | None, db_path: str | None, print_outputs: bool, output_format: str,
    engine: str, jobs: int, compiled: bool, time_limit: float | None, memory_limit: str | None,
) -> None:
    """Run a Soufflé program like `souffle -F FACTS -D OUT PROGRAM`, or on a knowledge base.

    Reads each .input relation from FACTS/<relation>.facts (TAB-separated) and writes each
    .output relation to OUT/<relation>.csv, with either engine, so switching engines changes no file.

    With --db KB, each .input relation is read from KB's table or view of that name (base or
    derived; unit, kitchen and the rules' other base relations too), its columns matched by the
    declared attribute names, else by position. Each .output relation is stored as a table with
    the declared column names, in one transaction; only tables an earlier `datalog --db` made are
    replaced (listed in datalog_outputs, marked stale by a later load or derive).

    \b
        foonkb datalog needs_knife.dl --db foon.duckdb
        foonkb datalog needs_knife.dl --db foon.duckdb --print --format csv
    """
    from foonkb.runtime.interrupts import watch

    started = time.perf_counter()
    if db_path is None:
        if print_outputs or output_format != "table":
            raise click.UsageError("--print and --format go with --db")
        from foonkb.datalog import run
        from foonkb.runtime.database import memory_limit as limit_memory
        from foonkb.runtime.database import scratch_connection

        fact_dir, out_dir = fact_dir or ".", out_dir or "."
        inputs = [program, *Path(fact_dir).glob("*.facts")]
        con = watch(scratch_connection())
        with OutputFolder(out_dir, inputs=inputs, option="-D") as out, limit_memory(con, memory_limit):
            used = run(
                program, fact_dir, out.staging, engine=engine, jobs=jobs, compiled=compiled,
                time_limit=time_limit, con=con,
            )
        click.echo(f"engine: {used}; outputs in {out_dir} ({time.perf_counter() - started:.2f} s)", err=True)
        return
    if fact_dir is not None or out_dir is not None:
        raise click.UsageError("-F and -D are for files; with --db the knowledge base's tables are read and written")
    if compiled:
        raise click.UsageError("--compiled is not taken with --db")
    from foonkb.derive.kb_datalog import (
        compile_program,
        evaluate,
        store_outputs,
        writable,
    )
    from foonkb.runtime.database import memory_limit as limit_memory

    checked, text = compile_program(Path(program))
    if not checked.program.io("output"):
        raise click.UsageError(f"{program} has no .output relation: nothing to store or print")
    con = open_kb(db_path, read_only=print_outputs)
    scratch = None
    if print_outputs:  # read-only as `sql` is: a view of yours reaches no file (read_text) either
        from foonkb.query import sandbox
        from foonkb.runtime.database import private_temp_folder

        scratch = private_temp_folder("foonkb-datalog-")
        sandbox(con, allowed=scratch, lock=False)  # no SQL of yours runs; the evaluation sets threads
    else:
        writable(con, checked)
    import duckdb

    with limit_memory(con, memory_limit):
        try:
            result = evaluate(con, checked, engine=engine, jobs=jobs, time_limit=time_limit, source_text=text, scratch=scratch)
        except duckdb.PermissionException as error:  # the sandbox of --print
            from foonkb.runtime.database import one_line

            raise FoonkbError(
                f"{program}: {one_line(error)}; with --print, datalog reads no file (a view of yours calling "
                "read_text or read_csv, say): store the outputs without --print to allow it"
            ) from None
        if print_outputs:
            _print_datalog(con, result, output_format)
        else:
            store_outputs(con, result, program)
    if not print_outputs:
        click.echo(f"engine: {result.engine}; evaluated in {result.seconds:.2f} s; stored in {db_path}:")
        for relation, count in result.counts.items():
            click.echo(f"  {relation:<20} {count}")


def _print_datalog(con, result, output_format: str) -> None:  # type: ignore[no-untyped-def]
    """Each output relation as a table (titled), CSV (one relation) or JSON (an object of relations)."""
    import json

    from foonkb.query import QueryResult, format_result

    def rows_of(relation: str) -> QueryResult:
        fetched = con.execute(f"{result.named_select(relation)} order by all")
        return QueryResult([d[0] for d in fetched.description], fetched.fetchall())

    relations = list(result.results)
    if output_format == "csv":
        if len(relations) != 1:
            raise FoonkbError(
                f"--format csv prints one relation and the program outputs {len(relations)} "
                f"({', '.join(relations)}): print them as table or json, or store them without --print"
            )
        click.echo(format_result(rows_of(relations[0]), "csv"), nl=False)
    elif output_format == "json":
        click.echo(json.dumps({r: json.loads(format_result(rows_of(r), "json")) for r in relations}, indent=1))
    else:
        for relation in relations:
            click.echo(f"{relation} ({result.counts[relation]} rows)")
            click.echo(format_result(rows_of(relation), "table"), nl=False)


@click.command()
@DB_OPTION
@ENGINE_OPTION
@JOBS_OPTION
@DATALOG_TIME_LIMIT
@MEMORY_LIMIT_OPTION
@click.option(
    "--rules", "user_rules", multiple=True, type=click.Path(exists=True), metavar="FILE_OR_DIR",
    help="Your own .dl rules (a file, or a folder's *.dl files in name order), run after rules/ and "
    "stored with its tables; their .input relations are read from the knowledge base as by "
    "`datalog --db`. Repeatable.",
)
@reports_errors
def derive(db_path: str, engine: str, jobs: int, time_limit: float | None, memory_limit: str | None, user_rules: tuple[str, ...]) -> None:
    """Run rules/ on the knowledge base and store the derived relations as tables.

    Adds reachable, feasible, depth, unit_depth, required, produces, stood_for, bare_tool,
    blocked and missing to the database, ready for SQL, and the planner's per-strategy choice
    tables (choice, required_input). Replaces what an earlier derive stored, in one transaction
    (tables an earlier --rules stored that this run does not are dropped).

    \b
        foonkb derive --db foon.duckdb --rules my_rules/
    """
    started = time.perf_counter()
    kb = open_knowledge_base(db_path, read_only=False)
    click.echo(f"deriving {db_path} ...", err=True)
    # Stages on a terminal only (the progress policy: nothing is drawn into a redirected file).
    stages = (lambda stage: click.echo(f"  {stage} ...", err=True)) if sys.stderr.isatty() else None
    result = kb.derive(engine=engine, jobs=jobs, time_limit=time_limit, memory_limit=memory_limit, rules=user_rules, progress=stages)
    click.echo(f"engine: {result.engine}; evaluated in {result.seconds:.2f} s; {time.perf_counter() - started:.2f} s in all")
    for relation, count in result.counts.items():
        click.echo(f"  {relation:<12} {count}")
