"""The keys loader/schema.sql marks but does not declare (``-- key``) are unique.

The tables that grow with the FOON carry no primary key, so DuckDB does not enforce one: this
checks each marked key on a load of the whole corpus, every form and folder of ../shared/foon
together, and on the bundled sample appended to it.
"""

from __future__ import annotations

import re

import duckdb
import pytest
from conftest import DATA, FOON, need_shared
from foonkb.loader import load

from foonkb.runtime.resources import schema_sql


def marked_keys() -> dict[str, list[str]]:
    """Each table's marked key columns, read from the schema's text (one column a line)."""
    keys: dict[str, list[str]] = {}
    table = None
    for line in schema_sql().splitlines():
        opened = re.match(r"create table (\w+) \($", line)
        if opened:
            table = opened.group(1)
        elif line.startswith(")"):
            table = None
        elif table:
            single = re.match(r"\s*(\w+)\s+\w+ not null,\s+-- key$", line)
            several = re.match(r"\s*-- key: \(([\w, ]+)\)$", line)
            if single:
                keys[table] = [single.group(1)]
            elif several:
                keys[table] = [c.strip() for c in several.group(1).split(",")]
    return keys


EXPECTED_MARKED = {
    "objects": ["object_id"],
    "object_states": ["object_id", "position"],
    "object_ingredients": ["object_id", "position"],
    "units": ["unit_id"],
    "unit_inputs": ["unit_id", "position"],
    "unit_outputs": ["unit_id", "position"],
    "unit_written": ["unit_id", "side", "position"],
    "unit_sources": ["source_id", "block"],
}


def test_the_schema_marks_the_keys_of_the_growing_tables():
    assert marked_keys() == EXPECTED_MARKED


@pytest.fixture(scope="module")
def corpus_db(tmp_path_factory):
    need_shared()
    db = tmp_path_factory.mktemp("keys") / "corpus.duckdb"
    folders = ["universal", "universal-numbered", "universal-2022", "subgraphs/txt", "subgraphs/json", "foon-111"]
    load([FOON / folder for folder in folders], db, skip_bad_blocks=True)
    load([DATA], db, append=True)
    return db


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("table", sorted(EXPECTED_MARKED))
def test_a_marked_key_is_unique(corpus_db, table):
    columns = ", ".join(EXPECTED_MARKED[table])
    con = duckdb.connect(str(corpus_db), read_only=True)
    rows, distinct = con.execute(f"select count(*), count(distinct ({columns})) from {table}").fetchone()
    con.close()
    assert rows > 0
    assert distinct == rows, f"{table}: {rows - distinct} duplicate key(s)"
