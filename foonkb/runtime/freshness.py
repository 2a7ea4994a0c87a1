"""Freshness of what was derived: the base tables' fingerprint and every stale mark, in one place.

Two record tables say what was computed from the base tables: ``derivation`` (what ``foonkb
derive`` stored, with the fingerprint of the base tables it read) and ``datalog_outputs`` (what a
user's ``foonkb datalog --db`` program stored). Whoever changes the base tables marks them here:

* a load (``foonkb.loader``) and a derive mark the ``datalog --db`` outputs stale
  (:func:`mark_outputs_stale`);
* ``foonkb sql --write`` marks the derivation stale when the fingerprint moved
  (:func:`mark_derivation_stale`);
* the planner asks :func:`derivation_stale` before it reads a derived table.
"""

from __future__ import annotations

import duckdb

from foonkb.runtime.database import relations
from foonkb.runtime.resources import query_text

OUTPUTS_TABLE = "datalog_outputs"  # what `foonkb datalog --db` stored (foonkb.derive.kb_datalog)


def base_fingerprint(con: duckdb.DuckDBPyConnection) -> int:
    """The fingerprint of the base tables derive and the planner read (queries/derive/fingerprint.sql)."""
    return con.execute(query_text("derive/fingerprint.sql")).fetchall()[0][0]


def stored_fingerprint(con: duckdb.DuckDBPyConnection) -> tuple[int | None, bool | None]:
    """The fingerprint derive recorded and whether it was marked stale since (``derivation``,
    which must exist); (None, None) when it recorded nothing."""
    stored, stale = con.execute(query_text("derive/stored_fingerprint.sql")).fetchall()[0]
    return stored, stale


def derivation_stale(con: duckdb.DuckDBPyConnection, verify_base: bool, fingerprint: int | None = None) -> bool:
    """Whether the derived tables may not be used: no derivation recorded, marked stale, or (with
    ``verify_base``) made from base tables other than today's (``fingerprint``: today's, when the
    caller has just computed it). The caller has checked that ``derivation`` exists."""
    stored, stale = stored_fingerprint(con)
    current = (fingerprint if fingerprint is not None else base_fingerprint(con)) if verify_base else stored
    return stored is None or bool(stale) or stored != current


def mark_derivation_stale(con: duckdb.DuckDBPyConnection) -> None:
    """After a script changed the base tables (inside its transaction): mark what derive stored as
    stale when the fingerprint moved, so planning asks for derive again. The caller has checked
    that ``derivation`` exists."""
    stored, _ = stored_fingerprint(con)
    try:
        current = base_fingerprint(con)
    except duckdb.Error:  # a base table is gone: certainly stale
        current = None
    if stored is not None and stored != current:
        con.execute(query_text("derive/mark_stale.sql"))


def mark_outputs_stale(con: duckdb.DuckDBPyConnection) -> None:
    """A load or derive changed what a ``datalog --db`` program may have read (inside its transaction)."""
    if OUTPUTS_TABLE in relations(con):
        con.execute(query_text("datalog/mark_stale.sql"))
