"""Where the project's own files are: ``rules/*.dl`` and ``queries/**/*.sql``.

They install inside the package (``foonkb.rules``, ``foonkb.queries``) and, in a source checkout,
are the top-level folders of the repository. Their texts are read once per process: a planner
asks for the same few queries on every call.
"""

from __future__ import annotations

import functools
from importlib import resources
from importlib.abc import Traversable
from typing import TYPE_CHECKING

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


def define_backward_closure(con: duckdb.DuckDBPyConnection) -> None:
    """Define the temporary macro ``backward_closure`` (``queries/macros/backward_closure.sql``) on
    ``con``, for the queries that read it; again on every call (cheap), since a rolled-back
    transaction takes a temporary macro with it."""
    con.execute(query_text("macros/backward_closure.sql"))


@functools.cache
def rules_text(name: str) -> str:
    """The text of a rules file under ``rules/`` (``.dl`` for Soufflé, ``.lp`` for clingo)."""
    return rules_dir().joinpath(name).read_text(encoding="utf-8")


@functools.cache
def schema_sql() -> str:
    """The DDL of the base relations (``loader/schema.sql``, installed in ``foonkb.loader``)."""
    return resources.files("foonkb.loader").joinpath("schema.sql").read_text(encoding="utf-8")
