"""Export the base relations as Soufflé ``.facts`` files (TAB-separated, one tuple a line).

Each relation is one query in ``queries/facts/<relation>.facts.sql``; these are exactly the
relations ``rules/`` declares with ``.input``.
"""

from __future__ import annotations

from pathlib import Path

import duckdb

from foonkb.resources import query_path

FACT_RELATIONS = (
    "unit",
    "unit_input",
    "unit_output",
    "object",
    "object_state",
    "object_ingredient",
    "utensil",
    "kitchen",
    "goal",
)


def fact_rows(con: duckdb.DuckDBPyConnection, relation: str) -> list[tuple]:  # type: ignore[type-arg]
    """The tuples of one base relation, sorted (the queries leave order to the caller)."""
    body = fact_query(relation).strip().rstrip(";")
    return con.sql(f"select * from ({body}\n) order by all").fetchall()


def fact_query(relation: str) -> str:
    """The query giving the tuples of one base relation (``queries/facts/<relation>.facts.sql``)."""
    return query_path(f"facts/{relation}.facts.sql").read_text(encoding="utf-8")


def format_fact(row: tuple) -> str:  # type: ignore[type-arg]
    """One tuple as a Soufflé fact line."""
    return "\t".join(str(value) for value in row) + "\n"


def export_facts(con: duckdb.DuckDBPyConnection, out_dir: str | Path) -> dict[str, int]:
    """Write one ``<relation>.facts`` per base relation into ``out_dir``; returns the counts."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    counts = {}
    for relation in FACT_RELATIONS:
        rows = fact_rows(con, relation)
        (out / f"{relation}.facts").write_text("".join(map(format_fact, rows)), encoding="utf-8")
        counts[relation] = len(rows)
    return counts
