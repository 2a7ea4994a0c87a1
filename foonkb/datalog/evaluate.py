"""Evaluation stage: run a checked program in DuckDB, stratum by stratum, semi-naively.

Each relation is a table of its own in a private in-memory DuckDB connection. A non-recursive
stratum runs each rule once. A recursive one runs every rule once on the full tables, then repeats
only the semi-naive variants (one body atom of the stratum read from the previous round's delta)
until no round adds a tuple. Each round is sent to DuckDB as one batch of statements. Subsumption
(``<=``) removes dominated tuples after every round. Where it can, a recursive stratum instead
runs as one recursive DuckDB query, the rounds inside DuckDB (:mod:`.recursive_cte`).
"""

from __future__ import annotations

import contextlib
import re
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import duckdb

from foonkb.runtime.database import (
    current_threads,
    one_line,
    scratch_connection,
    set_threads,
)
from foonkb.runtime.errors import time_limit_problem

from . import ast
from .check import CheckedProgram, Stratum
from .closure import ClosureForm, closure_form, closure_statements, fits
from .deadline import Deadline
from .errors import DatalogError
from .facts_io import SQL_TYPES, load_fact_file, uncarried_symbol, write_fact_file
from .prejoin import prejoin
from .recursive_cte import (
    Layout,
    keyed_forms,
    keyed_layout,
    store_statements,
    stratum_query,
)
from .rows import count_sum_sql, rows_select
from .sql import BodyCompiler, delta_table, semi_naive_variants, table
from .wide import split_wide_rules

RECURSIVE_QUERY_LIMIT = 1_000_000
MANY_NEW_TUPLES = 100_000  # a round deriving more goes back to all threads (see Evaluator.run)


@dataclass
class EvaluationStats:
    """What a run did: rounds per recursive stratum and the wall time."""

    rounds: dict[str, int] = field(default_factory=dict)
    seconds: float = 0.0


class Evaluator:
    """Holds one program's relations in DuckDB; load inputs, :meth:`run`, then read relations.

    ``recursive_query`` True evaluates each recursive stratum it can as one recursive DuckDB query
    (:mod:`.recursive_cte`), False forces the statement-per-round loop everywhere; None (the
    default) chooses by size: the query when the inputs hold under ``RECURSIVE_QUERY_LIMIT``
    tuples. Each recursive-query round scans the whole relations so far, so it wins while they are
    small and loses when they are large (evaluating rules/ on the universal FOON, bench/derive.py:
    1x 0.19 s against 0.73 s, 10x 0.58 s against 1.17 s, 100x 4.15 s against 2.42 s).
    """

    def __init__(
        self,
        checked: CheckedProgram,
        recursive_query: bool | None = None,
        con: duckdb.DuckDBPyConnection | None = None,
        time_limit: float | None = None,
        in_transaction: bool = False,
    ) -> None:
        checked = split_wide_rules(checked)  # rules of hundreds of atoms as chains (:mod:`.wide`)
        self.checked = checked
        # ``in_transaction``: the caller's transaction is open on ``con`` (derive --rules): run
        # inside it, and leave committing or rolling back to the caller.
        self.in_transaction = in_transaction
        self._began = False  # whether the evaluation's own transaction is open
        # A program may never terminate (``n(x + 1) :- n(x).``): past ``time_limit`` seconds the
        # running query is interrupted and :meth:`run` raises a DatalogError saying so.
        problem = time_limit_problem(time_limit) if time_limit is not None else None
        if problem is not None:
            raise DatalogError("--time-limit", None, problem)
        self.time_limit = time_limit
        self._deadline: Deadline | None = None  # the time limit of the running run()
        self._few_threads = False  # run() chose one thread for small inputs
        self._threads_before = 0  # the connection's threads when run() began
        self.recursive_query = recursive_query
        self.program = checked.program
        # Relations are temporary tables, so a caller's connection (``con``) can host them: its
        # tables are then one query away and nothing is written to its database file.
        if con is None:
            con = scratch_connection()
        self.con = con
        self._prejoin_tables = 0
        self._scratch: list[str] = ["_stratum", "_counts"]  # tables of the evaluation's own, for drop()
        # Relations that may hold tuples (filled by an input or a rule): every other one is empty,
        # which spares a query per relation (a program of 2,000 relations spent seconds asking).
        self._filled: set[str] = set()
        self.compiler = BodyCompiler()
        self.stats = EvaluationStats()
        statements = []
        for name, types in checked.column_types.items():
            columns = ", ".join(f"c{i} {SQL_TYPES[t]}" for i, t in enumerate(types)) or "c0 boolean"
            statements.append(f"create or replace temp table {table(name)} ({columns})")
        self.con.execute(";\n".join(statements))

    # --- inputs ----------------------------------------------------------------------------
    def load_rows(self, relation: str, rows: Sequence[Sequence[object]]) -> None:
        """Add tuples to a relation (duplicates are dropped)."""
        try:
            select, params = rows_select(rows, self.checked.column_types[relation])
        except ValueError as error:
            raise DatalogError(self.program.path, None, f"{relation}: {error}") from None
        self.con.execute(self._insert_new(relation, f"select distinct * from ({select})"), params)

    def load_query(self, relation: str, select: str) -> None:
        """Add the rows of a query on the host connection (its columns in the relation's order)."""
        body = select.strip().rstrip(";")
        self.con.execute(self._insert_new(relation, f"select distinct * from ({body}\n)"))

    def load_fact_dir(self, fact_dir: str | Path) -> None:
        """Read every ``.input`` relation from ``<fact_dir>/<relation>.facts`` (TAB-separated)."""
        for directive in self.program.io("input"):
            options = dict(directive.options)
            filename = str(options.pop("filename", f"{directive.relation}.facts"))
            delimiter = str(options.pop("delimiter", "\t"))
            options.pop("IO", None)
            if options:
                raise DatalogError(self.program.path, directive.line, f"unsupported .input option(s): {', '.join(options)}")
            types = self.checked.column_types[directive.relation]
            load_fact_file(self.con, table(directive.relation), Path(fact_dir) / filename, types, delimiter)
            self._filled.add(directive.relation)

    # --- evaluation ------------------------------------------------------------------------
    def run(self, threads: int | None = None) -> EvaluationStats:
        """Evaluate every stratum in order, in one transaction (statements inside one are cheaper).

        ``threads`` defaults to 1 for inputs under 100,000 tuples evaluated by the statement loop:
        its many tiny statements then cost about half what they cost with DuckDB's thread pool.
        Chosen so, the loop goes back to all of DuckDB's threads once a round derives more than
        ``MANY_NEW_TUPLES`` (a program whose small inputs make large outputs). A recursive
        stratum run as one recursive query runs on one thread whatever ``threads`` says (see
        :meth:`_run_recursive_query`: DuckDB may not stop such a query on several).
        """
        started = time.perf_counter()
        tuples = self._tuple_count()
        recursive_query = self.recursive_query
        if recursive_query is None:
            recursive_query = tuples < RECURSIVE_QUERY_LIMIT
        self._few_threads = threads is None and tuples < 100_000 and not recursive_query
        if threads is None:
            threads = 1 if self._few_threads else 0
        # The connection's own number of threads (a notebook's setting), put back however run() ends.
        self._threads_before = current_threads(self.con)
        if threads:
            set_threads(self.con, int(threads))
        try:
            return self._run_timed(recursive_query, started)
        finally:
            with contextlib.suppress(duckdb.Error):  # after a failure, as it was before too
                set_threads(self.con, self._threads_before)

    def _run_timed(self, recursive_query: bool, started: float) -> EvaluationStats:
        deadline = Deadline(self.con, self.time_limit) if self.time_limit else None
        self._deadline = deadline
        try:
            try:
                self._run_strata(recursive_query)
            except RuntimeError as error:  # how DuckDB reports some interrupted queries
                if str(error) != "Query interrupted":
                    raise
                raise duckdb.InterruptException(str(error)) from None
            finally:
                self._deadline = None
                if deadline is not None:
                    deadline.cancel()  # no interrupt reaches the rollback below, nor any later query
        except duckdb.InterruptException:
            self._rollback()
            if deadline is not None and deadline.passed.is_set():
                raise DatalogError(
                    self.program.path,
                    None,
                    f"evaluation stopped at the time limit of {self.time_limit:g} s: the program may never "
                    "terminate (a rule that keeps making new values), or only needs more time: raise --time-limit",
                ) from None
            raise KeyboardInterrupt from None  # Ctrl-C reached DuckDB (foonkb.runtime.interrupts)
        except BaseException:
            # A failed statement (DuckDB's expression depth limit, an overflow) left the
            # transaction aborted: without a rollback every later query of the connection (a
            # notebook's) failed with "Current transaction is aborted".
            self._rollback()
            raise
        self.stats.seconds = time.perf_counter() - started
        return self.stats

    def _rollback(self) -> None:
        """End the evaluation's own transaction (a caller's, derive --rules', is the caller's to end)."""
        if self._began:
            self._began = False
            with contextlib.suppress(duckdb.Error):
                self.con.execute("rollback")

    def _run_strata(self, recursive_query: bool) -> None:
        if not self.in_transaction:
            self.con.execute("begin transaction")
            self._began = True  # (a transaction of the caller's, which made BEGIN fail, is never rolled back here)
        for original in self.checked.strata:
            if not original.rules and not original.subsumptions:
                continue
            if original.recursive:  # whichever way it runs, it may fill them (a rule's insert marks its own)
                self._filled.update(original.relations)
            form = closure_form(original, self.checked.column_types) if original.recursive else None
            if form is not None and self._run_closure(original, form):
                continue
            stratum = self._prejoined(original) if original.recursive else original
            layout = keyed_layout(stratum, self.checked.column_types) if recursive_query else None
            if stratum.recursive and layout is not None:
                self._run_recursive_query(stratum, layout)
            elif stratum.recursive:
                self._run_recursive(stratum)
            else:
                self._run_once(stratum)
        if not self.in_transaction:
            self.con.execute("commit")
            self._began = False

    def _run_closure(self, stratum: Stratum, form: ClosureForm) -> bool:
        """A transitive closure on bitsets (:mod:`.closure`); False, having stored only the base
        rules' tuples, when it is too large for them (the caller then evaluates it as usual)."""
        self._run_once(Stratum(stratum.relations, list(form.base_rules)))
        sql = closure_statements(form, table(form.relation), table(form.edges) if form.edges else "")
        self._execute(sql["setup"], stratum)
        nodes, sources = self._execute(sql["size"], stratum).fetchall()[0]
        if not fits(nodes, sources):
            self._execute(sql["cleanup"], stratum)
            return False
        rounds = 0
        if nodes:
            self._execute(sql["start"].format(last=nodes - 1), stratum)
            total = self._execute(sql["total"], stratum).fetchall()[0][0]
            while True:
                self._execute(sql["round"], stratum)
                rounds += 1
                grown = self._execute(sql["total"], stratum).fetchall()[0][0]
                if grown == total:
                    break
                total = grown
            self._execute(sql["finish"].format(n=nodes), stratum)
        self._execute(sql["cleanup"], stratum)
        self.stats.rounds[form.relation] = rounds
        return True

    def _prejoined(self, stratum: Stratum) -> Stratum:
        """The stratum with the lower-strata parts of its recursive rules joined once (:mod:`.prejoin`)."""
        pre = prejoin(stratum, self.compiler, self._prejoin_tables)
        self._prejoin_tables += len(pre.tables)
        self._scratch.extend(table(n) for n in pre.tables)
        if pre.tables:
            self._execute(
                ";\n".join(f"create or replace temp table {table(n)} as {q}" for n, q in pre.tables.items()), stratum
            )
        return pre.stratum

    def _insert_new(self, relation: str, select: str) -> str:
        """``INSERT`` of the tuples of ``select`` the relation lacks (no comparison while it is empty)."""
        known = f" except select * from {table(relation)}" if relation in self._filled else ""
        self._filled.add(relation)
        return f"insert into {table(relation)} {select}{known}"

    def _tuple_count(self) -> int:
        """How many tuples the inputs hold (only relations filled so far can hold any)."""
        filled = [table(r) for r in self.checked.column_types if r in self._filled]
        return int(self.con.execute(count_sum_sql(filled)).fetchall()[0][0]) if filled else 0

    def _selects(self, rule: ast.Rule, relation: str, variants: Iterable[dict[int, str]] | None = None) -> list[str]:
        heads = [h for h in rule.heads if h.relation == relation]
        if variants is None:
            return [self.compiler.rule_select(rule, h) for h in heads]
        return [self.compiler.rule_select(rule, h, v) for h in heads for v in variants]

    def _subsumptions(self, relation: str, stratum: Stratum) -> list[ast.Subsumption]:
        return [sub for sub in stratum.subsumptions if sub.dominated.relation == relation]

    def _subsume_all(self, relation: str, stratum: Stratum) -> list[str]:
        """Drop every dominated tuple of the relation (after a whole-table evaluation)."""
        return [
            f"create or replace temp table {table(relation)} as select * from {table(relation)} "
            f"except {self.compiler.subsumed_select(sub, table(relation), table(relation))}"
            for sub in self._subsumptions(relation, stratum)
        ]

    def _run_once(self, stratum: Stratum) -> None:
        statements = []
        for relation in stratum.relations:
            selects = [s for rule in stratum.rules for s in self._selects(rule, relation)]
            if selects:
                union = "\nunion\n".join(selects)
                statements.append(self._insert_new(relation, f"select * from ({union})"))
            statements.extend(self._subsume_all(relation, stratum))
        if statements:
            self._execute(";\n".join(statements), stratum)

    def _run_recursive_query(self, stratum: Stratum, layout: Layout) -> None:
        # On one thread: DuckDB 2.0.1 can wait for good when an interrupt (the time limit, Ctrl-C)
        # reaches a recursive query that never ends while it runs on several threads (the caller
        # waits in Executor::CancelTasks for a task that keeps iterating): 1 run in 16-40 here,
        # none in 210 on one thread. Where this way is chosen (below RECURSIVE_QUERY_LIMIT input
        # tuples) it costs little: rules/reachability.dl evaluates at 1x in 0.233 s against 0.220 s
        # on two threads, at 10x in 0.662 against 0.657 s (paired, medians of 7).
        now = current_threads(self.con)
        if now != 1:
            set_threads(self.con, 1)
        try:
            self._execute(stratum_query(stratum, layout, self.compiler), stratum)
        finally:
            if now != 1:
                with contextlib.suppress(duckdb.Error):  # refused in an aborted transaction: run() puts it back
                    set_threads(self.con, now)
        self._execute(";\n".join(store_statements(stratum, layout)), stratum)
        self.stats.rounds[",".join(stratum.relations)] = -1  # inside DuckDB: not counted

    def _run_recursive(self, stratum: Stratum) -> None:
        members = set(stratum.relations)
        # Round 0: every rule on the full tables; everything is new.
        self._run_once(stratum)
        self._execute(
            ";\n".join(
                f"create or replace temp table {delta_table(r, 0)} as select * from {table(r)}" for r in stratum.relations
            ),
            stratum,
        )
        recursive_rules = [
            rule for rule in stratum.rules if any(isinstance(l, ast.Atom) and l.relation in members for l in rule.body)
        ]
        # Rounds read the deltas of one parity and write those of the other, alternately.
        round_sql = [self._round_sql(stratum, recursive_rules, members, parity) for parity in (0, 1)]
        rounds = 0
        while True:
            added = self._execute(round_sql[rounds % 2], stratum).fetchall()[0][0]
            rounds += 1
            if self._few_threads and added > MANY_NEW_TUPLES:
                set_threads(self.con, self._threads_before)
                self._few_threads = False
            if not added:
                break
        self.stats.rounds[",".join(stratum.relations)] = rounds

    def _round_sql(self, stratum: Stratum, rules: list[ast.Rule], members: set[str], parity: int) -> str:
        """One semi-naive round as one batch: new tuples into the other deltas, subsume, insert, count.

        A new tuple is kept only if the relation lacks it (an anti-join, so DuckDB may build its
        hash table on the small new side). With a keyed subsumption (see :mod:`.recursive_cte`)
        the round keeps the best new value per key that beats the stored one and deletes the
        stored tuples of those keys; with any other, a new tuple is kept only if no tuple of the
        relation or of the round dominates it, and the old tuples a new one dominates are deleted.
        """
        statements = []
        keyed = keyed_forms(stratum, self.checked.column_types)
        for relation in stratum.relations:
            out = delta_table(relation, 1 - parity)
            variants = [
                s for rule in rules for s in self._selects(rule, relation, semi_naive_variants(rule, members, parity))
            ]
            body = "\nunion all\n".join(variants) if variants else f"select * from {table(relation)} where false"
            arity = len(self.checked.column_types[relation])
            form = keyed.get(relation)
            if form is not None:
                # Keyed subsumption: keep, per key, the best new value that beats the stored one.
                value, larger_wins = form
                key = [f"c{i}" for i in range(arity) if i != value]
                best = f"{'max' if larger_wins else 'min'}(c{value}) as c{value}"
                columns = ", ".join(best if i == value else f"c{i}" for i in range(arity))
                beaten = f"old.c{value} {'>=' if larger_wins else '<='} new.c{value}"
                match = " and ".join([f"old.{c} = new.{c}" for c in key] + [beaten])
                grouping = f" group by {', '.join(key)}" if key else ""
            else:
                columns = "distinct *"
                match = " and ".join(f"old.c{i} = new.c{i}" for i in range(arity))
                grouping = ""
            statements.append(
                f"create or replace temp table {out} as select {columns} from ({body}) as new "
                f"where not exists (select 1 from {table(relation)} as old where {match}){grouping}"
            )
        for relation in stratum.relations:
            out = delta_table(relation, 1 - parity)
            form = keyed.get(relation)
            if form is not None:
                value, _ = form
                arity = len(self.checked.column_types[relation])
                match = " and ".join(f"{table(relation)}.c{i} = _new.c{i}" for i in range(arity) if i != value)
                statements.append(f"delete from {table(relation)} using {out} as _new where {match or 'true'}")
            else:
                for sub in self._subsumptions(relation, stratum):
                    statements.append(
                        f"create or replace temp table {out} as select * from {out} "
                        f"except {self.compiler.subsumed_select(sub, out, table(relation))} "
                        f"except {self.compiler.subsumed_select(sub, out, out)}"
                    )
                    dominated = self.compiler.subsumed_select(sub, table(relation), out)
                    match = " and ".join(f"{table(relation)}.c{i} = _gone.c{i}" for i in range(len(sub.dominated.args)))
                    statements.append(f"delete from {table(relation)} using ({dominated}) as _gone where {match}")
            statements.append(f"insert into {table(relation)} select * from {out}")
        statements.append(count_sum_sql([delta_table(r, 1 - parity) for r in stratum.relations]))
        return ";\n".join(statements)

    def _execute(self, sql: str, stratum: Stratum) -> duckdb.DuckDBPyConnection:
        if self._deadline is not None and self._deadline.passed.is_set():  # between two statements
            raise duckdb.InterruptException("stopped at the time limit")
        try:
            return self.con.execute(sql)
        except duckdb.InterruptException:
            raise  # not a failure of the program: run() reports it (time limit or Ctrl-C)
        except duckdb.Error as error:
            relations = ", ".join(stratum.relations)
            # The first rule of the stratum names where to look; DuckDB's own advice (SET
            # memory_limit=...) is left out: foonkb's commands take --memory-limit.
            line = min((rule.line for rule in stratum.rules), default=None)
            hint = " (raise --memory-limit, or give DuckDB more memory)" if isinstance(error, duckdb.OutOfMemoryException) else ""
            # DuckDB's advice to SQL users (Use TRY(...), SET ...) does not apply to a Datalog program.
            message = re.sub(r"\. (Use|SET|Consider) .*$", ".", one_line(error))
            raise DatalogError(self.program.path, line, f"evaluating {{{relations}}} failed in DuckDB: {message}{hint}") from None

    def drop(self) -> None:
        """Drop the program's tables from the connection (after its outputs were read)."""
        from foonkb.runtime.resources import query_text

        relations = self.checked.column_types
        names = [table(r) for r in relations] + [delta_table(r, p) for r in relations for p in (0, 1)] + self._scratch
        # Only those that exist: DuckDB takes 0.4 ms a drop, whether the table is there or not.
        present = {name for (name,) in self.con.execute(query_text("catalog/temp_tables.sql")).fetchall()}
        dropped = [n for n in names if n.strip('"') in present]  # some are quoted, the scratch ones not
        if dropped:
            self.con.execute(";\n".join(f"drop table if exists {n}" for n in dropped))

    # --- outputs ---------------------------------------------------------------------------
    def rows(self, relation: str) -> list[tuple]:  # type: ignore[type-arg]
        """The tuples of a relation, sorted."""
        return self.con.execute(f"select * from {table(relation)} order by all").fetchall()

    def write_outputs(self, out_dir: str | Path) -> dict[str, int]:
        """Write each ``.output`` relation as ``<out_dir>/<relation>.csv``, TAB-separated, as Soufflé does."""
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        directives = self.program.io("output")
        for directive in directives:  # every check before the first file is written
            types = self.checked.column_types[directive.relation]
            filename = str(directive.options.get("filename", f"{directive.relation}.csv"))
            value = uncarried_symbol(self.con, f"select * from {table(directive.relation)}", types)
            if value is not None:
                raise DatalogError(
                    self.program.path, directive.line,
                    f"{directive.relation} holds the symbol {value[:60]!r}, whose TAB or line break "
                    f"its TAB-separated {filename} cannot carry (it would read back as other columns or rows)",
                )
        counts = {}
        for directive in directives:
            types = self.checked.column_types[directive.relation]
            filename = str(directive.options.get("filename", f"{directive.relation}.csv"))
            counts[directive.relation] = write_fact_file(self.con, f"select * from {table(directive.relation)}", out / filename, types)
        return counts
