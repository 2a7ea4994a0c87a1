"""A user's own Datalog over the knowledge base: ``.input`` from its tables, ``.output`` back into it.

``foonkb datalog PROGRAM --db KB``, ``foonkb derive --rules FILE`` and ``kb.datalog(program)``
run here. The stages:

* :func:`input_sources` — each ``.input`` relation is read straight from a table or view of the
  knowledge base with its name (base or derived), else from the rules' base relation of that name
  (``unit``, ``kitchen``, ... as ``queries/facts/`` defines them). Columns are matched by the
  declared attribute names, else by position; a declared type that does not fit its column is an
  error at the declaration's line. Keyword inputs (the API's) take the place of a table.
* :func:`evaluate` — the embedded engine evaluates in the knowledge base's own connection
  (temporary tables: nothing is copied out); Soufflé gets the inputs as ``.facts`` files written
  by DuckDB's ``COPY`` and its outputs come back through DuckDB's CSV reader.
* :func:`store_outputs` — every ``.output`` relation becomes a table with the declared column
  names, in one transaction. Only tables an earlier ``datalog --db`` run made (listed in
  ``datalog_outputs``, ``queries/datalog/outputs.sql``) are replaced: never one foonkb's loader or
  derive owns, never a user's own. A later ``load`` or ``derive`` marks them stale.
"""

from __future__ import annotations

import contextlib
import itertools
import tempfile
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import duckdb

from foonkb.datalog import (
    CheckedProgram,
    DatalogError,
    Evaluator,
    check_program,
    choose_engine,
    compile_file,
    output_files,
)
from foonkb.datalog.facts_io import (
    SQL_TYPES,
    read_outputs,
    uncarried_symbol,
    write_fact_file,
)
from foonkb.datalog.sql import table
from foonkb.loader.facts import FACT_RELATIONS, fact_query
from foonkb.runtime.comments import apply as apply_comments
from foonkb.runtime.comments import comment_table, declared_columns, schema_comments
from foonkb.runtime.database import one_line, relations, transaction
from foonkb.runtime.errors import FoonkbError
from foonkb.runtime.freshness import OUTPUTS_TABLE
from foonkb.runtime.resources import query_text

NUMBER_COLUMNS = {"TINYINT", "SMALLINT", "INTEGER", "BIGINT", "UTINYINT", "USMALLINT", "UINTEGER"}
SYMBOL_COLUMNS = {"VARCHAR"}
_runs = itertools.count(1)


@dataclass(frozen=True)
class DatalogRun:
    """What a program computed: the engine, the seconds, and per ``.output`` relation the temporary
    table holding its tuples (columns ``c0, ...``) and their count."""

    engine: str
    seconds: float
    results: dict[str, str]
    counts: dict[str, int]
    checked: CheckedProgram

    def columns(self, relation: str) -> list[str]:
        """The declared attribute names of an output relation."""
        return [a.name for a in self.checked.program.declarations[relation].attributes]

    def named_select(self, relation: str) -> str:
        """``SELECT`` of the relation's tuples with its declared column names."""
        names = self.columns(relation)
        shown = ", ".join(f'c{i} as "{name}"' for i, name in enumerate(names)) or "c0 as present"
        return f"select {shown} from {self.results[relation]}"

    def __repr__(self) -> str:
        shown = ", ".join(f"{name} {rows}" for name, rows in self.counts.items())
        return f"<datalog by {self.engine} in {self.seconds:.2f} s: {shown}>"


def compile_program(program: str | Path) -> tuple[CheckedProgram, str]:
    """A program from a ``.dl`` file (a Path, or a string naming an existing file, or one that looks
    like a path: a missing file is said to be missing, not parsed as Datalog) or from its text;
    with the text (Soufflé is given it)."""
    if isinstance(program, Path) or (isinstance(program, str) and "\n" not in program and (Path(program).is_file() or _looks_like_path(program))):
        from foonkb.runtime.textfile import read_text_file

        path = Path(program)
        return compile_file(path), read_text_file(path)
    from foonkb.datalog.parser import parse_program

    return check_program(parse_program(str(program), "<program>")), str(program)


def _looks_like_path(text: str) -> bool:
    """One line that names a ``.dl`` file, or holds a '/' and no '(' (every rule and fact has one)."""
    line = text.strip()
    return line.lower().endswith(".dl") or ("/" in line and "(" not in line)


def _columns(con: duckdb.DuckDBPyConnection, name: str) -> list[tuple[str, str]]:
    return [(c, t) for c, t in con.execute(query_text("datalog/columns.sql"), {"name": name}).fetchall()]


def _fits(declared: str, column_type: str) -> bool:
    return column_type in (NUMBER_COLUMNS if declared == "number" else SYMBOL_COLUMNS)


def _matched_select(checked: CheckedProgram, relation: str, source: str, columns: list[tuple[str, str]], described: str) -> str:
    """``SELECT c0, ...`` of ``source`` whose columns are ``columns``, matched to the declaration."""
    declaration = checked.program.declarations[relation]
    path = checked.program.path
    types = checked.column_types[relation]
    by_name = {c.lower(): (c, t) for c, t in columns}
    names = [a.name.lower() for a in declaration.attributes]
    if names and all(n in by_name for n in names):
        chosen = [by_name[n] for n in names]
    elif len(columns) == len(types):
        chosen = columns
    else:
        listed = ", ".join(c for c, _ in columns)
        raise DatalogError(
            path, declaration.line,
            f"{relation} has {len(types)} attribute(s) ({', '.join(a.name for a in declaration.attributes)}), "
            f"but {described} has {len(columns)} column(s) ({listed}) and not all of those names: "
            "name the attributes after its columns, or declare one per column",
        )
    cells = []
    for i, ((column, column_type), declared, attribute) in enumerate(zip(chosen, types, declaration.attributes)):
        if not _fits(declared, column_type):
            wanted = "an integer column" if declared == "number" else "a VARCHAR column"
            raise DatalogError(
                path, declaration.line,
                f"{relation}.{attribute.name} is declared {declared}, which reads {wanted}, but {described}'s "
                f"column {column} is {column_type}: cast it in a view, or declare the attribute as "
                f"{'symbol' if declared == 'number' else 'number'}",
            )
        cells.append(f'"{column}"::{SQL_TYPES[declared]} as c{i}')
    return f"select {', '.join(cells) or 'true as c0'} from {source}"


def input_sources(
    con: duckdb.DuckDBPyConnection, checked: CheckedProgram, inputs: Mapping[str, str] | None = None
) -> dict[str, str]:
    """For each ``.input`` relation, a ``SELECT`` giving its tuples as ``c0, ...`` (see the module docs).
    ``inputs``: relation -> the name of a view or table registered on ``con`` that takes its place."""
    given = dict(inputs or {})
    found = {name.lower(): (name, kind) for name, kind in relations(con).items()}
    path = checked.program.path
    sources: dict[str, str] = {}
    for directive in checked.program.io("input"):
        relation = directive.relation
        io = str(directive.options.get("IO", "file"))
        if io != "file":
            raise DatalogError(path, directive.line, f".input {relation}: IO={io} is not read with --db (the knowledge base's tables are)")
        if relation in given:
            source = given.pop(relation)
            columns = [(row[0], row[1]) for row in con.execute(f'describe "{source}"').fetchall()]
            sources[relation] = _matched_select(checked, relation, f'"{source}"', columns, f"the {relation} given")
        elif relation.lower() in found:
            name, kind = found[relation.lower()]
            described = f"{'view' if kind == 'VIEW' else 'table'} {name}"
            sources[relation] = _matched_select(checked, relation, f'main."{name}"', _columns(con, name), described)
        elif relation in FACT_RELATIONS and "units" in found:
            body = fact_query(relation).strip().rstrip(";")
            query = f"({body}\n) as _facts"
            columns = [(row[0], row[1]) for row in con.execute(f"describe select * from {query}").fetchall()]
            sources[relation] = _matched_select(checked, relation, query, columns, f"the rules' base relation {relation}")
        else:
            raise DatalogError(
                path, directive.line,
                f".input {relation}: the knowledge base has no table or view named {relation} "
                f"(nor is it one of the rules' base relations: {', '.join(FACT_RELATIONS)})",
            )
    if given:
        raise DatalogError(path, None, f"input(s) given for relation(s) the program has no .input for: {', '.join(sorted(given))}")
    return sources


def evaluate(
    con: duckdb.DuckDBPyConnection,
    checked: CheckedProgram,
    engine: str = "auto",
    jobs: int = 1,
    time_limit: float | None = None,
    inputs: Mapping[str, str] | None = None,
    source_text: str | None = None,
    in_transaction: bool = False,
    scratch: str | None = None,
) -> DatalogRun:
    """Run the program on the knowledge base in ``con``; the outputs stay in temporary tables.
    ``source_text``: the program's text, which Soufflé is given (:func:`compile_program`).
    ``scratch``: the folder Soufflé's fact and output files go under (default: the system temp
    directory), for a connection that may reach that folder alone (:func:`foonkb.query.sandbox`)."""
    used = choose_engine(engine)
    sources = input_sources(con, checked, inputs)
    started = time.perf_counter()
    if used == "souffle":
        results = _evaluate_souffle(con, checked, sources, jobs, time_limit, source_text, scratch)
    else:
        # The statement loop, not the one-query form: a user's program may make far more tuples than
        # its inputs hold (same generation: 11 million from 11,600), where the query form is 4x slower.
        evaluator = Evaluator(checked, recursive_query=False, con=con, time_limit=time_limit, in_transaction=in_transaction)
        try:
            for relation, select in sources.items():
                evaluator.load_query(relation, select)
            evaluator.run()
        except BaseException:  # stopped or failed: its tables would stay in a notebook's connection
            with contextlib.suppress(duckdb.Error):
                evaluator.drop()
            raise
        results = _keep(con, {d.relation: table(d.relation) for d in checked.program.io("output")})
        evaluator.drop()
    seconds = time.perf_counter() - started
    counts = {r: int(con.execute(f"select count(*) from {t}").fetchall()[0][0]) for r, t in results.items()}
    return DatalogRun(used, seconds, results, counts, checked)


def _keep(con: duckdb.DuckDBPyConnection, tables: Mapping[str, str]) -> dict[str, str]:
    """The output tables renamed to names of their own (no copy), so a later run does not change them."""
    run = next(_runs)
    kept = {}
    for relation, source in tables.items():
        name = f"datalog_{run}_{relation}"
        con.execute(f'drop table if exists "{name}"; alter table {source} rename to "{name}"')
        kept[relation] = f'"{name}"'
    return kept


def _evaluate_souffle(
    con: duckdb.DuckDBPyConnection,
    checked: CheckedProgram,
    sources: Mapping[str, str],
    jobs: int,
    time_limit: float | None,
    source_text: str | None,
    scratch: str | None = None,
) -> dict[str, str]:
    from foonkb.datalog import run_souffle

    program = checked.program
    with tempfile.TemporaryDirectory(prefix="foonkb-souffle-", dir=scratch) as tmp:
        facts, out = Path(tmp) / "facts", Path(tmp) / "out"
        facts.mkdir()
        source_path = Path(str(program.path))
        if not source_path.is_file():  # a program given as text: Soufflé reads it from a file
            if source_text is None:
                raise DatalogError(program.path, None, "Soufflé needs the program's text")
            source_path = Path(tmp) / "program.dl"
            source_path.write_text(source_text, encoding="utf-8")
        for directive in program.io("input"):
            types = checked.column_types[directive.relation]
            filename = str(directive.options.get("filename", f"{directive.relation}.facts"))
            delimiter = str(directive.options.get("delimiter", "\t"))
            value = uncarried_symbol(con, sources[directive.relation], types, delimiter)
            if value is not None:
                raise DatalogError(
                    program.path, directive.line,
                    f"{directive.relation} holds the symbol {value[:60]!r}, whose delimiter or line break a "
                    "Soufflé fact file cannot carry: run it with --engine duckdb",
                )
            write_fact_file(con, sources[directive.relation], facts / filename, types, delimiter)
        run_souffle(source_path, facts, out, jobs=jobs, time_limit=time_limit, outputs=output_files(checked), shown_as=program.path)
        return read_outputs(con, program, checked.column_types, out, f"datalog_{next(_runs)}_")


def writable(con: duckdb.DuckDBPyConnection, checked: CheckedProgram) -> None:
    """Refuse, at its ``.output`` line, an output whose table the program may not replace (called
    before evaluating, and again before storing)."""
    from foonkb.loader.store import owned_tables

    found = {name.lower(): (name, kind) for name, kind in relations(con).items()}
    owned = {t.lower() for t in owned_tables(con)} | {OUTPUTS_TABLE}
    made = set()
    if OUTPUTS_TABLE in found:
        made = {r.lower() for (r, *_) in con.execute(query_text("datalog/made.sql")).fetchall()}
    path = checked.program.path
    for directive in checked.program.io("output"):
        name, key = directive.relation, directive.relation.lower()
        if key in owned:
            raise DatalogError(
                path, directive.line, f".output {name}: {found.get(key, (name,))[0]} is foonkb's own table; name the relation otherwise"
            )
        if key in found and key not in made:
            kind = "view" if found[key][1] == "VIEW" else "table"
            raise DatalogError(
                path, directive.line,
                f".output {name}: the knowledge base has a {kind} {found[key][0]} that datalog --db did not make; "
                "it is left alone: name the relation otherwise",
            )


def write_table(con: duckdb.DuckDBPyConnection, run: DatalogRun, relation: str) -> None:
    """Replace the main-schema table ``relation`` by the run's tuples, with the declared column
    names (the caller checked it may: :func:`writable`, or derive's own check)."""
    con.execute(f'create or replace table main."{relation}" as {run.named_select(relation)}')


def _program_text(program: str) -> str | None:
    """The text of a program given as a path (its ``// column`` lines name its columns), else None."""
    path = Path(program)
    try:
        return path.read_text(encoding="utf-8") if path.is_file() else None
    except (OSError, UnicodeDecodeError):
        return None


def store_outputs(con: duckdb.DuckDBPyConnection, run: DatalogRun, program: str) -> dict[str, int]:
    """Write every output relation as a table with its declared column names, one transaction."""
    writable(con, run.checked)
    with transaction(con, "datalog --db"):
        con.execute(query_text("datalog/outputs.sql"))
        apply_comments(con, schema_comments(query_text("datalog/outputs.sql")))
        for relation in run.results:
            write_table(con, run, relation)
            comment_table(con, relation, f"made by foonkb datalog --db from {program}")
            attributes = [(a.name, a.type) for a in run.checked.program.declarations[relation].attributes]
            apply_comments(con, declared_columns(relation, attributes, _program_text(program), program))
            for statement in con.extract_statements(query_text("datalog/record.sql")):
                wanted = set(statement.named_parameters)
                values = {"relation": relation, "program": program, "rows": run.counts[relation],
                          "engine": run.engine, "seconds": run.seconds}
                con.execute(statement, {k: v for k, v in values.items() if k in wanted})
    return dict(run.counts)


def registered_inputs(con: duckdb.DuckDBPyConnection, checked: CheckedProgram, given: Mapping[str, Any]) -> dict[str, str]:
    """The API's keyword inputs registered on ``con``: rows (tuples), a DuckDB relation, or
    anything ``con.register`` takes (pandas, polars, Arrow); relation -> registered name."""
    from foonkb.datalog.rows import rows_select

    names = {}
    for relation, value in given.items():
        if relation not in checked.column_types:
            raise FoonkbError(f"datalog: the program declares no relation {relation!r}")
        name = f"_datalog_input_{relation}"
        try:
            if isinstance(value, (list, tuple, set, frozenset)):
                types = checked.column_types[relation]
                rows = [tuple(row) if isinstance(row, (list, tuple)) else (row,) for row in value]
                decl = checked.program.declarations[relation]
                select, params = rows_select(rows, types, [a.name for a in decl.attributes])
                value = con.sql(select, params=params)
            try:
                con.register(name, value)
            except duckdb.InvalidInputException:
                if not isinstance(value, duckdb.DuckDBPyRelation):
                    raise
                # A relation of another connection: copied over as Arrow (which needs pyarrow).
                con.register(name, value.to_arrow_table())
        except ModuleNotFoundError as error:
            raise FoonkbError(
                f"datalog: the {relation} given is a relation of another DuckDB connection; copying it needs "
                f"{error.name} (pip install pyarrow), or pass a relation of the knowledge base's connection (kb.sql(...))"
            ) from None
        except (duckdb.Error, TypeError, ValueError) as error:
            raise FoonkbError(f"datalog: the {relation} given cannot be read ({one_line(error)})") from None
        names[relation] = name
    return names
