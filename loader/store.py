"""Write a knowledge base into a DuckDB file, in one transaction, and read one back.

The database is created from ``schema.sql``. A load fills it from the staging tables in SQL
(:func:`normalise_staged`, ``queries/load/normalise.sql``, then :func:`write_normalised`,
``fill.sql``); the Python reference, the test oracle, from its own records
(``tests/oracle/store.py``).
A load replaces foonkb's own tables and nothing else: the base tables of ``schema.sql`` and the
tables ``foonkb derive`` stored (it lists them in ``derivation``), which describe the old
knowledge base and so go with it. Every other table and view in the file is left alone. If
anything fails, the transaction rolls back and the file is left exactly as it was (a file that did
not exist before is removed again). A new file is created in DuckDB 1.0's storage format
(:func:`foonkb.runtime.database.create_database`), so DuckDB 1.x clients open it.

:func:`stage_stored` stages the sources of a stored knowledge base in SQL and :func:`read_back`
reads its kitchen, goals and side files, so that ``load --append`` normalises old and new files
together exactly as one load of all of them would.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import duckdb

from foonkb.foon.model import FoonObject
from foonkb.runtime.database import (
    CommittedDespiteInterrupt,
    absent_files,
    commit_count,
    connect_new,
    expected_columns,
    foreign_tables,
    one_line,
    record_table_problem,
    relations,
    remove_empty_database,
)
from foonkb.runtime.errors import FoonkbError, InputError
from foonkb.runtime.resources import query_text, schema_sql

from .recipe_tables import DishCategory, IngredientMapping
from .stage import insert_columns, transpose

BASE_TABLES = (
    "sources",
    "objects",
    "object_states",
    "object_ingredients",
    "motions",
    "units",
    "unit_inputs",
    "unit_outputs",
    "unit_written",
    "unit_sources",
    "utensils",
    "kitchen_items",
    "goals",
    "load_warnings",
    "dish_types",
    "dishes",
    "default_ingredients",
    "ingredient_mapping",
    "sidecars",
)
DERIVATION_TABLE = "derivation"  # foonkb derive lists every table it stored here


def side_columns(
    utensils: Sequence[str],
    dish_categories: Sequence[tuple[Sequence[str], object]],
    default_ingredients: Sequence[str],
    ingredient_mappings: Sequence[IngredientMapping],
    sidecars: dict[str, str],
) -> dict[str, dict[str, list]]:  # type: ignore[type-arg]
    """The base tables that hold no object ids: utensils, dish types, default ingredients,
    ingredient mappings and the side files' paths. ``dish_categories`` are (types, dishes) pairs."""
    return {
        "utensils": {"label": list(utensils)},
        "dish_types": transpose(
            [(c, p, name) for c, (types, _) in enumerate(dish_categories) for p, name in enumerate(types)],
            ("category_id", "position", "type"),
        ),
        "default_ingredients": {"label": list(default_ingredients)},
        "ingredient_mapping": transpose(
            [(m.object, m.state, m.to_object, m.to_state, m.line) for m in ingredient_mappings],
            ("object", "state", "to_object", "to_state", "line"),
        ),
        "sidecars": transpose(sorted(sidecars.items()), ("role", "path")),
    }


OBJECT_TEXT = "object_text"  # the view schema.sql creates (or replaces) on every load


def _is_our_object_text(con: duckdb.DuckDBPyConnection, kind: str) -> bool:
    """Whether the ``object_text`` relation is the view an earlier load made (by its definition)."""
    if kind != "VIEW":
        return False
    rows = con.execute(query_text("catalog/view_sql.sql"), {"name": OBJECT_TEXT}).fetchall()
    return bool(rows) and "' containing {'" in str(rows[0][0])


LOAD_ADVICE = "rename it, or load into another file"


def owned_tables(con: duckdb.DuckDBPyConnection, advice: str = LOAD_ADVICE) -> list[str]:
    """foonkb's own tables in the file: the base tables and what derive stored (``derivation``).
    A relation of one of their names that is not foonkb's is refused, ending with ``advice``."""
    problem = record_table_problem(con)
    if problem is not None:
        raise FoonkbError(problem)
    found = relations(con)
    owned = [t for t in BASE_TABLES if t in found]
    if found.get(DERIVATION_TABLE) == "BASE TABLE":
        derived = [r for (r,) in con.execute(query_text("catalog/derived_tables.sql")).fetchall()]
        owned += [t for t in derived if t in found and t not in owned] + [DERIVATION_TABLE]
    if OBJECT_TEXT in found and not _is_our_object_text(con, found[OBJECT_TEXT]):
        raise FoonkbError(
            f"the database has a {'view' if found[OBJECT_TEXT] == 'VIEW' else 'table'} named {OBJECT_TEXT!r} that is not foonkb's view of "
            f"readable objects; {advice}"
        )
    for table in owned:
        if found[table] != "BASE TABLE":
            raise FoonkbError(
                f"the database has a {found[table].lower()} named {table!r}, which foonkb keeps as a table; "
                f"{advice}"
            )
    # A table named like one of foonkb's base tables but with other columns is a user's own table
    # (sources(url, note), goals(quarter, target)): never dropped, refused.
    expected = expected_columns()
    base = [t for t in owned if t in expected]
    if base:
        columns = dict(con.execute(query_text("catalog/columns.sql")).fetchall())
        for table in base:
            if columns.get(table) != expected[table]:
                raise FoonkbError(
                    f"the database has a table named {table!r} that is not foonkb's (its columns: "
                    f"{', '.join(columns.get(table) or [])}); {advice}"
                )
    return owned


def refuse_unowned(con: duckdb.DuckDBPyConnection, names: Sequence[str], command: str) -> None:
    """Refuse, in one line, when the database holds a table or view named like one of ``names``
    (tables ``command`` is about to create or replace) that foonkb did not make: a user's own
    table, never dropped (:func:`owned_tables` says what is foonkb's, as it does for a load, and
    the mark the command leaves in a table's comment)."""
    owned = {t.lower() for t in owned_tables(con, "rename it")}
    # What the command stored carries its mark in the table's comment ("... (foonkb derive)"), which
    # tells it apart when the record listing it is gone (a derivation table dropped by hand).
    marked = {
        table.lower() for table, comment in con.execute(query_text("catalog/table_comments.sql")).fetchall()
        if (comment or "").endswith(f"(foonkb {command})")
    }
    found = {name.lower(): (name, kind) for name, kind in relations(con).items()}
    for name in names:
        if name.lower() in found and name.lower() not in owned | marked:
            stored, kind = found[name.lower()]
            columns = dict(con.execute(query_text("catalog/columns.sql")).fetchall())
            what = (
                f"a table named {stored!r} that {command} did not store (its columns: {', '.join(columns.get(stored) or [])})"
                if kind == "BASE TABLE" else f"a view named {stored!r} that {command} did not store"
            )
            raise FoonkbError(f"the database has {what}, and {command} stores a table of that name: rename yours")


def normalise_staged(con: duckdb.DuckDBPyConnection) -> None:
    """Identity, deduplication and provenance of the staged load (:mod:`.stage`) in SQL
    (``queries/load/normalise.sql``), into temp tables only: it needs no transaction, and run
    outside one, what it drops is freed at once. Stops, writing nothing, if two distinct objects
    share an identity hash."""
    con.execute(query_text("load/normalise.sql"))
    ((collisions,),) = con.execute(query_text("load/identity_collisions.sql")).fetchall()
    if collisions:
        raise FoonkbError(
            f"{collisions} object(s) share a 64-bit identity hash with a different object; the load "
            "stopped rather than merge them (nothing was written). Please report this."
        )


def write_normalised(
    con: duckdb.DuckDBPyConnection,
    side_tables: dict[str, dict[str, list]],  # type: ignore[type-arg]
) -> None:
    """Replace foonkb's tables by the normalised load (:func:`normalise_staged`; ``fill.sql``)
    and ``side_tables`` (:func:`side_columns`). The caller owns the transaction; every table that
    is not foonkb's is left alone."""
    _replace_schema(con)
    _absolute_source_paths(con)
    con.execute(query_text("load/fill.sql"))
    _insert_columns(con, side_tables)


def _absolute_source_paths(con: duckdb.DuckDBPyConnection) -> None:
    """The staged sources' paths, as given to the load, made absolute from where it runs."""
    given = [path for (path,) in con.execute(query_text("load/staged_paths.sql")).fetchall()]
    con.execute(query_text("load/absolute_paths.sql"), {"given": given, "absolute": [os.path.abspath(p) for p in given]})


def _replace_schema(con: duckdb.DuckDBPyConnection) -> None:
    from foonkb.runtime.comments import apply as apply_comments
    from foonkb.runtime.comments import schema_comments
    from foonkb.runtime.freshness import mark_outputs_stale

    for table in owned_tables(con):
        con.execute(f'drop table "{table}"')
    con.execute(schema_sql())
    con.execute(query_text("load/object_text.sql"))
    # The schema inside the file (foonkb.runtime.comments): the tables' comments and the view's.
    apply_comments(con, schema_comments(schema_sql()) + schema_comments(query_text("load/object_text.sql")))
    mark_outputs_stale(con)  # what a user's `datalog --db` computed came from the old tables


def _insert_columns(con: duckdb.DuckDBPyConnection, tables: dict[str, dict[str, list]]) -> None:  # type: ignore[type-arg]
    for table, values in tables.items():
        insert_columns(con, table, values)


@contextlib.contextmanager
def new_or_existing(db_path: str | Path) -> Iterator[duckdb.DuckDBPyConnection]:
    """A connection to ``db_path`` for one load; if the block fails, a file that did not exist
    before is removed again (the load's transaction has undone the work in one that did)."""
    path = Path(db_path)
    remove_empty_database(path)  # a 0-byte file a killed load left: a new file is made in its place
    existed = path.exists()
    made = [] if existed else absent_files(path)  # removed again if the load fails
    try:
        # A new file is created in DuckDB 1.0's format on this very connection (nothing else has
        # the file open yet, so its configuration cannot clash with another's); one that DuckDB
        # fails to create (a full disk) is removed there.
        con = duckdb.connect(str(path)) if existed else connect_new(path)
    except duckdb.Error as error:
        raise InputError(path, None, f"cannot open database: {one_line(error)}") from None
    commits = commit_count()
    try:
        yield con
    except CommittedDespiteInterrupt:
        con.close()
        raise
    except BaseException:
        with contextlib.suppress(duckdb.Error):  # the block's own error is what to report
            con.close()
        # Removed only when nothing was committed to it: a Ctrl-C after the commit leaves the new
        # knowledge base, and the command says it is saved.
        if commit_count() == commits:
            for made_file in made:
                made_file.unlink(missing_ok=True)
        raise
    con.close()


# ---- reading a stored knowledge base back ----------------------------------------------------


@dataclass(frozen=True)
class Stored:
    """What ``load --append`` takes of a stored knowledge base besides its sources (staged in SQL)."""

    source_count: int  # sources of the stored knowledge base: the new files' ids start here
    kitchen: list[tuple[FoonObject, int]]
    goals: list[tuple[FoonObject, int]]
    kitchen_path: str
    goals_path: str
    utensils: list[str]
    motion_rates: dict[str, float]
    sidecars: dict[str, str]
    dish_categories: list[DishCategory] = field(default_factory=list)
    dishes_path: str = ""
    default_ingredients: list[str] = field(default_factory=list)
    ingredient_mappings: list[IngredientMapping] = field(default_factory=list)


NOTHING_STORED = Stored(0, [], [], "", "", [], {}, {})  # what a fresh load appends to


def read_back(con: duckdb.DuckDBPyConnection) -> Stored:
    """The kitchen, goals and side files a knowledge base was loaded from, and how many sources.

    The sources themselves are not rebuilt here: :func:`stage_stored` stages them in SQL.
    """
    problem = foreign_tables(con)
    if problem:
        raise FoonkbError(f"not a foonkb knowledge base to append to ({problem}); load it without --append")
    con.execute(query_text("append/stored_objects.sql"))
    objects = {
        object_id: FoonObject(label, tuple(states), tuple(ingredients), container)
        for object_id, label, states, ingredients, container in con.execute(
            query_text("append/listed_objects.sql")
        ).fetchall()
    }
    ((source_count,),) = con.execute(query_text("append/source_count.sql")).fetchall()

    def listed(name: str) -> tuple[list[tuple[FoonObject, int]], str]:
        rows = con.execute(query_text(f"append/{name}.sql")).fetchall()
        return [(objects[o], line) for o, line, _ in rows], (rows[0][2] if rows else "")

    kitchen, kitchen_path = listed("kitchen_items")
    goals, goals_path = listed("goals")
    utensils = [label for (label,) in con.execute(query_text("append/utensils.sql")).fetchall()]
    rates = dict(con.execute(query_text("append/motion_rates.sql")).fetchall())
    sidecars = dict(con.execute(query_text("append/sidecars.sql")).fetchall())
    categories = [
        DishCategory(tuple(types), tuple((objects[d["object_id"]], d["line"]) for d in dishes), 0)
        for types, dishes in con.execute(query_text("append/dish_categories.sql")).fetchall()
    ]
    defaults = [label for (label,) in con.execute(query_text("append/default_ingredients.sql")).fetchall()]
    mappings = [IngredientMapping(*row) for row in con.execute(query_text("append/ingredient_mapping.sql")).fetchall()]
    return Stored(
        source_count,
        kitchen,
        goals,
        kitchen_path,
        goals_path,
        utensils,
        rates,
        sidecars,
        categories,
        sidecars.get("dishes", ""),
        defaults,
        mappings,
    )


def stage_stored(con: duckdb.DuckDBPyConnection) -> None:
    """Stage the sources of the stored knowledge base (``queries/append/stage_stored.sql``):
    every block with its unit's objects as first written, and the warnings of its load."""
    con.execute(query_text("append/stored_objects.sql"))
    con.execute(query_text("append/stage_stored.sql"))
