"""FOON text parsed by DuckDB: the fast path of the loader.

Files whose bytes are printable ASCII, TABs and line ends (LF or CRLF) — every text file of
``../shared/foon/`` — are cut into chunks of whole lines and parsed by one SQL script,
``queries/load/text_parse.sql``, into the staging tables (``queries/load/staging.sql``) that the
Python parser's records also go to. The script reads exactly what :mod:`.foon_text` reads. It
does not word errors: a file in which it finds any line or block that is not a well-formed unit
is handed back, and the Python parser reads it again and names the first problem as
``FILE:LINE`` (or skips the bad block, with ``--skip-bad-blocks``). Any other file (UTF-8 beyond
ASCII, control characters) goes to the Python parser too: its lower-casing and trimming are
Python's, which DuckDB's match only on ASCII.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import duckdb

from foonkb.resources import query_text

# What the SQL reads as the Python parser does: printable ASCII and TAB, lines ending in LF or
# CRLF. A CR anywhere else, any other control character or any byte beyond ASCII sends the file to
# the Python parser. (bytes.translate and bytes.count run at memory speed; a regular expression
# over a large file would take most of a second.)
_SQL_READABLE_BYTES = bytes([9, 10, 13, *range(0x20, 0x7F)])

CHUNK_CHARACTERS = 1 << 20  # files are cut into chunks of about 1 MB: no list grows huge, and chunks parse in parallel


def sql_readable(data: bytes) -> bool:
    """Whether the SQL parser reads ``data`` exactly as the Python parser does."""
    return not data.translate(None, _SQL_READABLE_BYTES) and data.count(b"\r") == data.count(b"\r\n")


@dataclass(frozen=True, slots=True)
class TextFile:
    """A FOON text file for the SQL parser: its source id in the load, path, recipe name, text."""

    source_id: int
    path: str
    recipe: str
    text: str


def _chunks(text: str, size: int = CHUNK_CHARACTERS) -> Iterator[tuple[int, str]]:
    """``text`` as (first line number, chunk) pieces of about ``size`` characters: whole lines,
    without the LF after the last one, each piece but the first starting at a separator line
    (``//``), so that no block is cut."""
    start, line = 0, 1
    while True:
        end = text.find("\n//", start + size) if start + size < len(text) else -1
        if end == -1:
            yield line, text[start:]
            return
        piece = text[start:end]
        yield line, piece
        line += piece.count("\n") + 1
        start = end + 1


def stage_text_files(con: duckdb.DuckDBPyConnection, files: Sequence[TextFile]) -> set[int]:
    """Parse ``files`` in SQL into the staging tables; return the source ids it leaves to Python.

    The staging tables must exist (:func:`foonkb.loader.stage.create_staging`). A file it hands
    back has put nothing in them.
    """
    import pyarrow as pa

    ids, firsts, contents = [], [], []
    for file in files:
        for first, chunk in _chunks(file.text):
            ids.append(file.source_id)
            firsts.append(first)
            contents.append(chunk)
    chunks = pa.table(
        {
            "source_id": pa.array(ids, pa.int32()),
            "chunk": pa.array(range(len(ids)), pa.int32()),
            "first_line": pa.array(firsts, pa.int64()),
            "content": pa.array(contents, pa.large_string()),
        }
    )
    named = pa.table(
        {
            "source_id": pa.array([f.source_id for f in files], pa.int32()),
            "path": pa.array([f.path for f in files], pa.string()),
            "recipe": pa.array([f.recipe for f in files], pa.string()),
        }
    )
    con.register("text_chunks", chunks)
    con.register("text_files", named)
    try:
        con.execute(query_text("load/text_parse.sql"))
        con.execute(query_text("load/text_stage.sql"))
        problems = {source_id for (source_id,) in con.execute(query_text("load/text_problems.sql")).fetchall()}
        con.execute(query_text("load/text_drop.sql"))
    finally:
        con.unregister("text_chunks")
        con.unregister("text_files")
    return problems
