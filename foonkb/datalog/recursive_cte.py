"""One recursive stratum as one DuckDB recursive query (``WITH RECURSIVE ... USING KEY``).

The statement-per-round loop of :mod:`.evaluate` pays DuckDB's fixed cost per statement in every
semi-naive round, and depth over the universal FOON takes 45 rounds (150 with less careful
rules). Here the whole fixpoint is a single query, so the rounds run inside DuckDB:

* every relation of the stratum lives in one keyed CTE ``s``: a tag, one column per argument
  position and base type (``n0, n1, ...`` numbers, ``s0, ...`` symbols; unused ones are 0 or
  ``''``), and a value column ``v``;
* the non-recursive part is what the relations already hold plus the rules that read no relation
  of the stratum; the recursive part is every semi-naive variant: one body atom read from the
  working table (the previous round's new tuples), the others from ``recurring.s`` (everything so
  far), and a tuple is kept only if ``recurring.s`` has it not already;
* a subsumption of the keyed form ``R(x.., d1) <= R(x.., d2) :- d2 <= d1`` (same variables
  everywhere but one number column, compared with ``<``/``<=``/``>``/``>=``) puts that column in
  ``v`` (negated when the larger wins) and out of the key, so the CTE keeps the least ``v`` per key:
  exactly "drop dominated tuples". Strata with other subsumptions, or nullary relations, are left
  to the loop (:func:`keyed_layout` returns None).
"""

from __future__ import annotations

from dataclasses import dataclass

from . import ast
from .check import Stratum
from .sql import BodyCompiler, table

CTE = "s"


@dataclass(frozen=True)
class RelationLayout:
    tag: int
    columns: tuple[str, ...]  # the CTE column holding each argument
    value: int | None  # the argument kept in ``v`` (subsumed), or None
    larger_wins: bool  # ``v`` holds the negated value


@dataclass(frozen=True)
class Layout:
    relations: dict[str, RelationLayout]
    numbers: int  # how many n<i> columns
    symbols: int  # how many s<i> columns

    @property
    def key(self) -> list[str]:
        return ["tag"] + [f"n{i}" for i in range(self.numbers)] + [f"s{i}" for i in range(self.symbols)]

    @property
    def all_columns(self) -> list[str]:
        return self.key + ["v"]

    def decode(self, relation: str, source: str) -> str:
        """A subquery reading ``relation`` from ``source`` (``s`` or ``recurring.s``) as ``c0, c1, ...``."""
        layout = self.relations[relation]
        columns = []
        for i, column in enumerate(layout.columns):
            if i == layout.value:
                columns.append(f"{'-' if layout.larger_wins else ''}v as c{i}")
            else:
                columns.append(f"{column} as c{i}")
        return f"(select {', '.join(columns)} from {source} where tag = {layout.tag})"

    def encode(self, relation: str, select: str) -> str:
        """Rows of ``select`` (columns ``c0, ...`` of ``relation``) in the CTE's columns."""
        layout = self.relations[relation]
        values = {"tag": str(layout.tag), "v": "0"}
        for i, column in enumerate(layout.columns):
            if i == layout.value:
                values["v"] = f"{'-' if layout.larger_wins else ''}c{i}"
            else:
                values[column] = f"c{i}"
        cells = [values.get(c, "''" if c.startswith("s") else "0") for c in self.all_columns]
        return f"select {', '.join(f'{cell} as {name}' for cell, name in zip(cells, self.all_columns))} from ({select})"


def keyed_subsumption(sub: ast.Subsumption, types: list[str]) -> tuple[int, bool] | None:
    """(value column, larger wins) when ``sub`` is of the keyed form, else None."""
    low, high = sub.dominated.args, sub.dominating.args
    if len(sub.body) != 1 or not isinstance(sub.body[0], ast.Comparison):
        return None
    differing = [i for i, (a, b) in enumerate(zip(low, high)) if a != b]
    if len(differing) != 1 or not all(isinstance(a, ast.Var) for a in low + high):
        return None
    (j,) = differing
    if types[j] != "number" or len({a.name for a in low}) != len(low):  # type: ignore[union-attr]
        return None
    dominated, dominating = low[j].name, high[j].name  # type: ignore[union-attr]
    comparison = sub.body[0]
    sides = (comparison.left, comparison.right)
    if not all(isinstance(x, ast.Var) for x in sides) or {x.name for x in sides} != {dominated, dominating}:  # type: ignore[union-attr]
        return None
    op = comparison.op
    if comparison.left.name == dominated:  # type: ignore[union-attr]
        op = {"<": ">", "<=": ">=", ">": "<", ">=": "<="}.get(op, op)  # read it as "dominating OP dominated"
    if op in ("<", "<="):
        return j, False  # the dominating tuple has the smaller value: keep the least
    if op in (">", ">="):
        return j, True
    return None


def keyed_forms(stratum: Stratum, column_types: dict[str, list[str]]) -> dict[str, tuple[int, bool] | None]:
    """For each relation of the stratum with subsumptions: (value column, larger wins) when they
    are all of one keyed form, else None."""
    forms: dict[str, set[tuple[int, bool] | None]] = {}
    for sub in stratum.subsumptions:
        relation = sub.dominated.relation
        forms.setdefault(relation, set()).add(keyed_subsumption(sub, column_types[relation]))
    return {r: next(iter(f)) if len(f) == 1 else None for r, f in forms.items()}


def keyed_layout(stratum: Stratum, column_types: dict[str, list[str]]) -> Layout | None:
    """The CTE layout of a stratum, or None when the stratum needs the statement loop."""
    subsumed = keyed_forms(stratum, column_types)
    if None in subsumed.values():
        return None
    numbers = symbols = 0
    relations = {}
    for tag, relation in enumerate(stratum.relations):
        types = column_types[relation]
        if not types:
            return None
        value, larger_wins = subsumed.get(relation) or (None, False)
        columns = []
        for i, kind in enumerate(types):
            columns.append(f"n{i}" if kind == "number" else f"s{i}")
            if kind == "number":
                numbers = max(numbers, i + 1)
            else:
                symbols = max(symbols, i + 1)
        relations[relation] = RelationLayout(tag, tuple(columns), value, larger_wins)
    return Layout(relations, numbers, symbols)


def stratum_query(stratum: Stratum, layout: Layout, compiler: BodyCompiler) -> str:
    """``CREATE TEMP TABLE _stratum AS WITH RECURSIVE s ... SELECT * FROM s``."""
    members = set(stratum.relations)
    key = ", ".join(layout.key)
    base: list[str] = [layout.encode(r, f"select * from {table(r)}") for r in stratum.relations]
    step: list[str] = []
    for rule in stratum.rules:
        positions = [i for i, lit in enumerate(rule.body) if isinstance(lit, ast.Atom) and lit.relation in members]
        for head in rule.heads:
            if head.relation not in members:
                continue
            if not positions:
                base.append(layout.encode(head.relation, compiler.rule_select(rule, head, distinct=False)))
                continue
            for delta in positions:
                sources = {
                    i: layout.decode(rule.body[i].relation, CTE if i == delta else f"recurring.{CTE}")  # type: ignore[union-attr]
                    for i in positions
                }
                step.append(layout.encode(head.relation, compiler.rule_select(rule, head, sources, distinct=False)))
    base_union = "\nunion all\n".join(base)
    seed = f"select {key}, min(v) as v from (\n{base_union}\n) group by {key}"
    if not step:
        return f"create or replace temp table _stratum as {seed}"
    step_union = "\nunion all\n".join(step)
    match = " and ".join(f"old.{c} = new.{c}" for c in layout.key)
    recursive = (
        f"select {key}, min(v) as v from (\n{step_union}\n) as new\n"
        f"where not exists (select 1 from recurring.{CTE} as old where {match} and old.v <= new.v)\n"
        f"group by {key}"
    )
    columns = ", ".join(layout.all_columns)
    return (
        f"create or replace temp table _stratum as\n"
        f"with recursive {CTE}({columns}) using key ({key}) as (\n{seed}\nunion\n{recursive}\n)\n"
        f"select * from {CTE}"
    )


def store_statements(stratum: Stratum, layout: Layout) -> list[str]:
    """Replace each relation's table by its tuples in ``_stratum``."""
    return [
        f"create or replace temp table {table(r)} as select distinct * from {layout.decode(r, '_stratum')}"
        for r in stratum.relations
    ]
