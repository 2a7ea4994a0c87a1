"""Derive stage: run ``rules/reachability.dl`` over a loaded knowledge base, store the outputs.

Every ``.output`` relation becomes a table of the same name in the knowledge base, with the
column names of its ``.decl``; ``derivation`` records what was derived, by which engine, when.
Last, the planner's per-strategy ``choice`` tables are computed from them
(:func:`foonkb.plan.planner.store_choices`). The whole store is one transaction. Queries (``queries/``) only read these tables.
"""

from __future__ import annotations

import contextlib
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import duckdb

from foonkb.datalog import (
    Evaluator,
    choose_engine,
    compile_file,
    output_files,
    run_souffle,
)
from foonkb.datalog.check import CheckedProgram
from foonkb.datalog.facts_io import SQL_TYPES, read_outputs
from foonkb.datalog.sql import table
from foonkb.derive.kb_datalog import (
    compile_program,
    evaluate,
    write_table,
)
from foonkb.loader.facts import FACT_RELATIONS, export_facts, fact_query
from foonkb.loader.store import refuse_unowned
from foonkb.plan.planner import CHOICE_TABLES, store_choices
from foonkb.runtime.database import (
    expected_columns,
    open_database,
    refuse_record_table_impostor,
    relations,
    transaction,
)
from foonkb.runtime.database import memory_limit as limit_memory
from foonkb.runtime.errors import FoonkbError
from foonkb.runtime.freshness import OUTPUTS_TABLE, base_fingerprint, mark_outputs_stale
from foonkb.runtime.resources import query_text, rules_dir, rules_text

RULES_FILE = "reachability.dl"
# The cook's classes of rules/cook_term.facts over the knowledge base's motions, food and places
# (queries/derive/cook_classes.sql), stored after the rules: issue 44's classes, usable from SQL.
COOK_TABLES = ("cook_term", "motion_class", "food_role", "place_class")
# The rules' numbers are ids and round counts, stored as the base tables' ids are (INTEGER), so
# `join ... using (object_id)` joins derived and base tables alike; Soufflé's number is 32-bit too.
_STORED_TYPES = {**SQL_TYPES, "number": "integer"}


@dataclass(frozen=True)
class Derivation:
    """What derive stored: the engine, the seconds it took, the rows of each derived relation."""

    engine: str
    seconds: float
    counts: dict[str, int]

    def __repr__(self) -> str:
        """One line for a notebook: ``<derived by duckdb in 0.36 s: reachable 4191, ...>``."""
        shown = ", ".join(f"{name} {rows}" for name, rows in self.counts.items())
        return f"<derived by {self.engine} in {self.seconds:.2f} s: {shown}>"


def sources_named(checked: CheckedProgram) -> list[str]:
    """The tables derive stores from the rules: their ``.output`` relations."""
    return [d.relation for d in checked.program.io("output")]


def rules_path() -> Path:
    return Path(str(rules_dir().joinpath(RULES_FILE)))


def _evaluate_embedded(con, checked, recursive_query: bool | None, time_limit: float | None) -> dict[str, str]:  # type: ignore[no-untyped-def]
    """Evaluate in the knowledge base's own database (temporary tables of derive's connection): no
    data is copied out."""
    evaluator = Evaluator(checked, recursive_query=recursive_query, con=con, time_limit=time_limit)
    for directive in checked.program.io("input"):
        evaluator.load_query(directive.relation, fact_query(directive.relation))
    evaluator.run()
    return {d.relation: table(d.relation) for d in checked.program.io("output")}


def _evaluate_souffle(con, checked, program: Path, jobs: int, time_limit: float | None) -> dict[str, str]:  # type: ignore[no-untyped-def]
    """Facts out by DuckDB's COPY (``foonkb facts``), outputs back by its CSV reader, into temp tables."""
    with tempfile.TemporaryDirectory(prefix="foonkb-souffle-") as tmp:
        facts, out = Path(tmp) / "facts", Path(tmp) / "out"
        export_facts(con, facts)
        run_souffle(program, facts, out, jobs=jobs, time_limit=time_limit, outputs=output_files(checked))
        return read_outputs(con, checked.program, checked.column_types, out, "_souffle_")


def _comment_derived(con: duckdb.DuckDBPyConnection, counts: dict[str, int], user: list[tuple[str, str, CheckedProgram, str]]) -> None:
    """``COMMENT ON`` the tables derive stored: the rules' comments above each ``.decl``, the
    header of the SQL that makes the choice tables and ``derivation``, and for your own rules,
    the file and its columns (:mod:`foonkb.runtime.comments`)."""
    from foonkb.runtime import comments

    comments.apply(con, comments.rules_comments(rules_text(RULES_FILE), counts))
    comments.apply(con, comments.schema_comments(query_text("plan/choice.sql"), " (foonkb derive)"))
    comments.apply(con, comments.schema_comments(query_text("derive/derivation.sql")))
    comments.apply(con, comments.schema_comments(query_text("derive/cook_classes.sql"), " (foonkb derive)"))
    for relation, path, checked, text in user:
        comments.comment_table(con, relation, f"made by foonkb derive --rules from {path}")
        attributes = [(a.name, a.type) for a in checked.program.declarations[relation].attributes]
        comments.apply(con, comments.declared_columns(relation, attributes, text, path))


def user_rule_files(rules: str | Path | Sequence[str | Path]) -> list[Path]:
    """The ``.dl`` files of ``--rules``: files as given, folders by their ``*.dl`` files in name order."""
    given = [rules] if isinstance(rules, (str, Path)) else list(rules)
    files: list[Path] = []
    for item in map(Path, given):
        if item.is_dir():
            found = sorted(item.glob("*.dl"))
            if not found:
                raise FoonkbError(f"--rules {item}: the folder holds no .dl file")
            files += found
        elif item.is_file():
            files.append(item)
        else:
            raise FoonkbError(f"--rules {item}: no such file or folder")
    return files


def _compile_user_rules(
    files: Sequence[Path], reserved: set[str], before: Sequence[str], present: dict[str, str]
) -> list[tuple[Path, CheckedProgram, str]]:
    """Every user program parsed and checked, and its outputs' names checked, before any evaluation.

    ``reserved``: names no user rule may output (base tables, rules/ outputs, choice tables).
    An existing table (``present``: the main schema's, by name) may be replaced only when an
    earlier derive stored it (``before``)."""
    found = {name.lower(): name for name in present}
    earlier = {r.lower() for r in before}
    compiled, outputs = [], {}
    for path in files:
        checked, text = compile_program(path)
        for directive in checked.program.io("output"):
            key = directive.relation.lower()
            where = f"{path}:{directive.line}"
            if key in reserved:
                raise FoonkbError(f"{where}: .output {directive.relation}: derive stores a table of that name itself; name the relation otherwise")
            if key in outputs:
                raise FoonkbError(f"{where}: .output {directive.relation}: {outputs[key]} outputs it too")
            if key in found and key not in earlier:
                raise FoonkbError(
                    f"{where}: .output {directive.relation}: the knowledge base has a table or view "
                    f"{found[key]} that derive did not store; it is left alone: name the relation otherwise"
                )
            outputs[key] = str(path)
        compiled.append((path, checked, text))
    return compiled


def _derived_before(con: duckdb.DuckDBPyConnection, present: dict[str, str]) -> list[str]:
    if present.get("derivation") != "BASE TABLE":
        return []
    return [r for (r,) in con.execute(query_text("catalog/derived_tables.sql")).fetchall()]


def derive(
    db_path: str | Path,
    engine: str = "auto",
    jobs: int = 1,
    recursive_query: bool | None = None,
    time_limit: float | None = None,
    rules: str | Path | Sequence[str | Path] = (),
) -> Derivation:
    """Run the rules on the knowledge base in ``db_path`` and store the derived relations.

    ``recursive_query`` picks how the embedded engine runs recursive strata (see
    :class:`foonkb.datalog.Evaluator`; None: by size). Past ``time_limit`` seconds the evaluation
    stops with an error and nothing is stored.
    """
    con = open_database(db_path, read_only=False)
    try:
        return derive_into(con, engine, jobs, recursive_query, time_limit, rules=rules)
    finally:
        con.close()


def derive_into(
    con: duckdb.DuckDBPyConnection,
    engine: str = "auto",
    jobs: int = 1,
    recursive_query: bool | None = None,
    time_limit: float | None = None,
    memory_limit: str | None = None,
    rules: str | Path | Sequence[str | Path] = (),
    progress: Callable[[str], None] | None = None,
) -> Derivation:
    """:func:`derive` on an open connection (the Python API's: a notebook may hold it).
    ``memory_limit`` ('12GB') caps DuckDB's memory while it runs, and is put back after.
    ``rules``: a user's ``.dl`` files or folders, run after ``rules/`` on the tables it stored
    (their ``.input`` relations read as ``foonkb datalog --db`` reads them) and stored with them:
    listed in ``derivation``, replaced by the next derive, dropped by a load. ``progress`` is told
    each stage as it starts (the command line shows them on a terminal)."""
    # The evaluation's temp tables live on a connection of their own (a cursor of con: the same
    # database, settings and memory), so they go with it, all at once, however derive ends; on the
    # caller's connection they stayed until it closed (a notebook's: the whole evaluation).
    work = con.cursor()
    try:
        with limit_memory(work, memory_limit):
            return _derive_into(work, engine, jobs, recursive_query, time_limit, user_rule_files(rules) if rules else [], progress)
    finally:
        with contextlib.suppress(duckdb.Error):
            work.close()


def _derive_into(
    con: duckdb.DuckDBPyConnection,
    engine: str,
    jobs: int,
    recursive_query: bool | None,
    time_limit: float | None,
    user_rules: Sequence[Path] = (),
    progress: Callable[[str], None] | None = None,
) -> Derivation:
    say = progress or (lambda _stage: None)
    present = relations(con)  # the main schema's tables and views, read once: nothing else changes them meanwhile
    if "units" not in present:
        raise FoonkbError("derive: no FOON is loaded here (no units table); run 'foonkb load' first")
    refuse_record_table_impostor(con, "derive")
    program = rules_path()
    checked = compile_file(program)
    missing = {d.relation for d in checked.program.io("input")} - set(FACT_RELATIONS)
    assert not missing, f"rules read relations the loader does not export: {missing}"
    used = choose_engine(engine)
    # The base tables as loader/schema.sql declares them (foonkb.loader.store's BASE_TABLES, without importing the loader)
    reserved = {r.lower() for r in [*expected_columns(), *sources_named(checked), *CHOICE_TABLES, *COOK_TABLES, "derivation",
                                    OUTPUTS_TABLE]}
    # A table or view of yours named like one derive stores (reachable, choice, ...) is refused, never replaced.
    refuse_unowned(con, [*sources_named(checked), *CHOICE_TABLES, *COOK_TABLES], "derive")
    before = _derived_before(con, present)
    compiled = _compile_user_rules(user_rules, reserved, before, present)
    fingerprint = base_fingerprint(con)
    started = time.perf_counter()
    say(f"evaluating {program.name} ({used})")
    if used == "souffle":
        sources = _evaluate_souffle(con, checked, program, jobs, time_limit)
    else:
        sources = _evaluate_embedded(con, checked, recursive_query, time_limit)
    seconds = time.perf_counter() - started
    say("storing the derived tables")
    with transaction(con, "derive"):
        counts = {}
        for relation, source in sources.items():
            names = [a.name for a in checked.program.declarations[relation].attributes]
            types = [_STORED_TYPES[t] for t in checked.column_types[relation]]
            columns = ", ".join(f'c{i}::{t} as "{name}"' for i, (name, t) in enumerate(zip(names, types)))
            # DuckDB answers a create ... as select with the number of rows it wrote
            ((counts[relation],),) = con.execute(f'create or replace table "{relation}" as select {columns} from {source}').fetchall()
        say("the planner's choices for every strategy")
        store_choices(con)
        say("the cook's classes (rules/cook_term.facts)")
        facts = {"facts": str(rules_dir().joinpath("cook_term.facts"))}
        for statement in con.extract_statements(query_text("derive/cook_classes.sql")):
            con.execute(statement, {k: v for k, v in facts.items() if k in statement.named_parameters})
        mark_outputs_stale(con)  # a user's `datalog --db` outputs may have read the old tables
        # Every table derive stored, the choice tables included: a load drops exactly these.
        choices = {t: con.execute(f'select count(*) from "{t}"').fetchall()[0][0] for t in (*CHOICE_TABLES, *COOK_TABLES)}
        records = [(r, n, used, seconds, fingerprint) for r, n in counts.items()]
        records += [(t, n, "sql", None, fingerprint) for t, n in choices.items()]
        for path, user_checked, text in compiled:  # a later file reads what an earlier one stored
            say(f"your rules: {path}")
            run = evaluate(con, user_checked, engine=used, jobs=jobs, time_limit=time_limit, source_text=text, in_transaction=True)
            for relation in run.results:
                write_table(con, run, relation)
                counts[relation] = run.counts[relation]
                records.append((relation, run.counts[relation], run.engine, run.seconds, fingerprint))
        # What an earlier derive --rules stored and this one did not: dropped, not left unlisted.
        kept = {r.lower() for r, *_ in records}
        for relation in before:
            if relation.lower() not in kept and relation in present:
                con.execute(f'drop table main."{relation}"')
        con.execute(query_text("derive/derivation.sql"))
        con.executemany(query_text("derive/record.sql"), records)
        _comment_derived(con, counts, [(r, str(p), c, t) for p, c, t in compiled for r in sources_named(c)])
    return Derivation(used, seconds, counts)
