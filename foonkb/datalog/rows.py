"""Rows and counts of relations as SQL: the SELECT that puts given tuples into a relation of
given types (:func:`rows_select`), and the total number of rows of many tables
(:func:`count_sum_sql`), for the evaluator and for a user's program over a knowledge base."""

from __future__ import annotations

from collections.abc import Sequence

from .facts_io import SQL_TYPES

# Tables counted in one query; larger sets are summed in parts through a temp table, so that no
# statement nests deeper than DuckDB allows (1000: a sum of 2,000 counts would).
COUNTS_PER_SUM = 200


def count_sum_sql(tables: Sequence[str]) -> str:
    """SQL whose last statement gives the total number of rows of ``tables``.

    One ``count(*)`` per table under ``union all``: a sum of scalar subqueries
    (``(select count(*) from a) + ...``) costs DuckDB about 5 ms per table to plan, which made
    counting derive's nine inputs 44 ms; this takes 2.5 ms."""
    def part(chunk: Sequence[str]) -> str:
        counts = "\nunion all\n".join(f"select count(*) as n from {t}" for t in chunk)
        return f"coalesce((select sum(n) from ({counts})), 0)::bigint" if chunk else "0"

    if len(tables) <= COUNTS_PER_SUM:
        return f"select {part(tables)}"
    chunks = [tables[i : i + COUNTS_PER_SUM] for i in range(0, len(tables), COUNTS_PER_SUM)]
    statements = ["create or replace temp table _counts (n bigint)"]
    statements += [f"insert into _counts select {part(chunk)}" for chunk in chunks]
    return ";\n".join(statements + ["select sum(n) from _counts"])


def rows_select(
    rows: Sequence[Sequence[object]], types: Sequence[str], names: Sequence[str] | None = None
) -> tuple[str, list[object]]:
    """A SELECT of ``rows`` (tuples of a relation of ``types``) and its parameters, cast to the
    relation's types (:func:`foonkb.runtime.database.unnest_select`; a value that does not fit is DuckDB's
    conversion error). Columns are named ``names`` (default ``c0, c1, ...``); a nullary relation is
    one boolean column ``c0``, one row when ``rows`` has any. A tuple of the wrong length is a
    ValueError."""
    from foonkb.runtime.database import transpose, unnest_select

    if not types:
        return 'select true as "c0" limit $1', [1 if rows else 0]
    for row in rows:
        if len(row) != len(types):
            raise ValueError(f"a tuple of {len(row)} value(s), arity {len(types)}: {tuple(row)!r}")
    names = list(names) if names else [f"c{i}" for i in range(len(types))]
    select = unnest_select([(name, SQL_TYPES[t]) for name, t in zip(names, types)])
    return f"select {select}", list(transpose(rows, len(types)))
