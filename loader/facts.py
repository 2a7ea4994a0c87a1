"""Export the base relations as Soufflé ``.facts`` files (TAB-separated, one tuple a line).

Each relation is one query in ``queries/facts/<relation>.facts.sql``; these are exactly the
relations ``rules/`` declares with ``.input``.
"""

from __future__ import annotations

from pathlib import Path

import duckdb

from foonkb.runtime.resources import query_path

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


def fact_query(relation: str) -> str:
    """The query giving the tuples of one base relation (``queries/facts/<relation>.facts.sql``)."""
    return query_path(f"facts/{relation}.facts.sql").read_text(encoding="utf-8")


def export_facts(con: duckdb.DuckDBPyConnection, out_dir: str | Path) -> dict[str, int]:
    """Write one ``<relation>.facts`` per base relation into ``out_dir`` (DuckDB's COPY, sorted);
    returns the counts. A label holding a TAB or line break, which the file cannot carry, is an
    error before any file is written."""
    from foonkb.datalog.facts_io import uncarried_symbol, write_fact_file
    from foonkb.runtime.errors import FoonkbError
    from foonkb.runtime.resources import rules_dir

    types = _fact_types(rules_dir())
    out = Path(out_dir)
    selects = {relation: _numbered(fact_query(relation), len(types[relation])) for relation in FACT_RELATIONS}
    for relation, select in selects.items():
        value = uncarried_symbol(con, select, types[relation])
        if value is not None:
            raise FoonkbError(f"{relation}: the label {value[:60]!r} holds a TAB or line break, which a .facts file cannot carry")
    out.mkdir(parents=True, exist_ok=True)
    return {relation: write_fact_file(con, select, out / f"{relation}.facts", types[relation]) for relation, select in selects.items()}


def _numbered(query: str, arity: int) -> str:
    """The fact query with its columns renamed ``c0, c1, ...``."""
    body = query.strip().rstrip(";")
    return f"select * from ({body}\n) as _facts({', '.join(f'c{i}' for i in range(arity))})"


def _fact_types(rules) -> dict[str, list[str]]:  # type: ignore[no-untyped-def]
    from foonkb.datalog import compile_file

    checked = compile_file(Path(str(rules.joinpath("reachability.dl"))))
    return {relation: checked.column_types[relation] for relation in FACT_RELATIONS}
