"""Where the project's own files are: ``rules/*.dl`` and ``queries/**/*.sql``.

They install inside the package (``foonkb.rules``, ``foonkb.queries``) and, in a source checkout,
are the top-level folders of the repository. Their texts are read once per process: a planner
asks for the same few queries on every call.
"""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Mapping
from importlib import resources
from importlib.abc import Traversable
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import duckdb


def rules_dir() -> Traversable:
    """The folder of the Datalog rules."""
    return resources.files("foonkb.rules")


def query_path(name: str) -> Traversable:
    """A query file by its path under ``queries/``, e.g. ``facts/unit.facts.sql``."""
    path = resources.files("foonkb.queries")
    for part in name.split("/"):
        path = path.joinpath(part)
    return path


@functools.cache
def query_text(name: str) -> str:
    """The SQL text of a query file under ``queries/``."""
    return query_path(name).read_text(encoding="utf-8")


def closure_rows(con: duckdb.DuckDBPyConnection, name: str, params: Mapping[str, Any]) -> list[tuple[Any, ...]]:
    """The rows of the query file ``name``, which reads the temporary macro ``backward_closure``
    (``queries/macros/backward_closure.sql``): defined on ``con`` for the query and dropped after it
    (``macros/drop_backward_closure.sql``), so that a notebook's connection keeps nothing of it."""
    import duckdb

    con.execute(query_text("macros/backward_closure.sql"))
    try:
        return con.execute(query_text(name), dict(params)).fetchall()
    finally:
        with contextlib.suppress(duckdb.Error):  # an aborted transaction takes the macro with it
            con.execute(query_text("macros/drop_backward_closure.sql"))


@functools.cache
def rules_text(name: str) -> str:
    """The text of a rules file under ``rules/`` (``.dl`` for Soufflé, ``.lp`` for clingo)."""
    return rules_dir().joinpath(name).read_text(encoding="utf-8")


@functools.cache
def schema_sql() -> str:
    """The DDL of the base relations (``loader/schema.sql``, installed in ``foonkb.loader``)."""
    return resources.files("foonkb.loader").joinpath("schema.sql").read_text(encoding="utf-8")
