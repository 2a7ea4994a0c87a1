"""FOON text parsed by DuckDB: the fast path of the loader.

Files whose bytes are printable ASCII, TABs and line ends (LF or CRLF) — every text file of
``../shared/foon/`` — are cut into chunks of whole lines and parsed by one SQL script,
``queries/load/text_parse.sql``, into the staging tables (``queries/load/staging.sql``) that the
Python parser's records also go to. The script reads exactly what :mod:`foonkb.foon.text_form` reads. It
does not word errors: a file in which it finds any line or block that is not a well-formed unit
is handed back, and the Python parser reads it again and names the first problem as
``FILE:LINE`` (or skips the bad block, with ``--skip-bad-blocks``). Any other file (UTF-8 beyond
ASCII, control characters) goes to the Python parser too: its lower-casing and trimming are
Python's, which DuckDB's match only on ASCII.
"""

from __future__ import annotations

import os
import queue
import threading
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

import duckdb

from foonkb.runtime.resources import query_text

# What the SQL reads as the Python parser does: printable ASCII and TAB, lines ending in LF or
# CRLF. A CR anywhere else, any other control character or any byte beyond ASCII sends the file to
# the Python parser. (bytes.translate and bytes.count run at memory speed; a regular expression
# over a large file would take most of a second.)
_SQL_READABLE_BYTES = bytes([9, 10, 13, *range(0x20, 0x7F)])

CHUNK_BYTES = 1 << 20  # files are cut into chunks of about 1 MB: no list grows huge, chunks parse in parallel
BATCH_BYTES = 64 << 20  # and parsed 64 MB at a time, so the text a load holds does not grow with its largest file


def sql_readable(data: bytes) -> bool:
    """Whether the SQL parser reads ``data`` exactly as the Python parser does."""
    if data.translate(None, _SQL_READABLE_BYTES):
        return False
    # Most files have no CR at all: finding none is a memchr, counting CRLF pairs is not.
    return b"\r" not in data or data.count(b"\r") == data.count(b"\r\n")


@dataclass(frozen=True, slots=True)
class TextFile:
    """A FOON text file for the SQL parser: its source id in the load, its path, its recipe name."""

    source_id: int
    path: Path
    recipe: str


def _chunks(handle: BinaryIO, size: int | None = None) -> Iterator[tuple[int, bytes]]:
    """A file as (first line number, chunk) pieces of about ``size`` bytes: whole lines without
    the line end after the last one (LF, or the CRLF of a CRLF file), each piece but the first
    starting at a separator line (``//``), so that no block is cut. Read block by block, not
    mapped: the memory a load holds stays a batch, whatever the file's size."""
    size = size or CHUNK_BYTES
    buffer, line = b"", 1
    while True:
        data = handle.read(size)
        if not data:
            yield line, buffer
            return
        buffer += data
        cut = buffer.rfind(b"\n//")
        if cut < 0:
            continue  # no separator yet: the block goes on
        piece, buffer = buffer[:cut], buffer[cut + 1 :]
        first, line = line, line + piece.count(b"\n") + 1
        yield first, piece.removesuffix(b"\r")


class _Batches:
    """Chunks gathered into batches of about BATCH_BYTES, each parsed by one run of the script."""

    def __init__(self, con: duckdb.DuckDBPyConnection, progress: Callable[[int], None]) -> None:
        self.con = con
        self.progress = progress
        self.rows: dict[str, list] = {"source_id": [], "chunk": [], "first_line": [], "content": []}  # type: ignore[type-arg]
        self.size = 0
        self.chunks = 0
        self.offsets: dict[int, tuple[int, int]] = {}  # source id: blocks and notes staged so far
        self.handed_back: set[int] = set()  # files a batch found a problem in: their later chunks are not parsed

    def add(self, source_id: int, first_line: int, content: str) -> None:
        for column, value in zip(self.rows.values(), (source_id, self.chunks, first_line, content)):
            column.append(value)
        self.chunks += 1
        self.size += len(content)
        if self.size >= BATCH_BYTES:
            self.flush()

    def flush(self) -> None:
        if not self.rows["chunk"]:
            return
        ids = sorted(set(self.rows["source_id"]))
        offsets = {
            "source_ids": ids,
            "blocks": [self.offsets.get(i, (0, 0))[0] for i in ids],
            "notes": [self.offsets.get(i, (0, 0))[1] for i in ids],
        }
        self.con.execute(query_text("load/text_batch.sql"), {
            "source_ids": self.rows["source_id"],
            "chunks": self.rows["chunk"],
            "first_lines": self.rows["first_line"],
            "contents": self.rows["content"],
        })
        for rows in self.rows.values():
            rows.clear()
        self.con.execute(query_text("load/text_offsets.sql"), offsets)
        self.con.execute(query_text("load/text_parse.sql"))
        self.con.execute(query_text("load/text_stage.sql"))
        for source_id, blocks, notes in self.con.execute(query_text("load/text_counts.sql")).fetchall():
            before = self.offsets.get(source_id, (0, 0))
            self.offsets[source_id] = (before[0] + blocks, before[1] + notes)
        self.handed_back.update(source_id for (source_id,) in self.con.execute(query_text("load/text_handed_back.sql")).fetchall())
        self.con.execute(query_text("load/text_drop.sql"))
        self.progress(self.size)
        self.size = 0


def _read_chunks(files: Sequence[TextFile]) -> Iterator[tuple[int, int, str | None]]:
    """(source id, first line, chunk) for every chunk of ``files`` the SQL reads, in order, and
    (source id, 0, None) for a file it leaves to Python: one that cannot be opened, is empty or
    not a regular file (a pipe could block forever), or has bytes the script does not read."""
    for file in files:
        try:
            if not file.path.is_file():
                raise OSError
            handle = file.path.open("rb")
        except OSError:
            yield file.source_id, 0, None
            continue
        with handle:
            if os.fstat(handle.fileno()).st_size == 0:
                yield file.source_id, 0, None
                continue
            for first_line, content in _chunks(handle):
                if not sql_readable(content):
                    yield file.source_id, 0, None
                    break
                yield file.source_id, first_line, content.decode("ascii")


_END = object()


def _read_ahead(items: Iterator, depth: int) -> Iterator:  # type: ignore[type-arg]
    """``items``, produced by a thread of their own up to ``depth`` ahead: reading and checking the
    next chunks goes on while DuckDB (which lets go of Python's lock) parses a batch. An error in
    the thread is raised here; leaving early (an error, Ctrl-C) stops the thread."""
    ahead: queue.Queue = queue.Queue(maxsize=depth)  # type: ignore[type-arg]
    stop = threading.Event()

    def put(item: object) -> bool:
        while not stop.is_set():
            try:
                ahead.put(item, timeout=0.05)
                return True
            except queue.Full:
                continue
        return False

    def produce() -> None:
        try:
            for item in items:
                if not put(item):
                    return
            put(_END)
        except BaseException as error:  # noqa: BLE001 -- handed to the consumer, which raises it
            put(error)
        finally:
            close = getattr(items, "close", None)  # a generator's: its open file is closed
            if close is not None:
                close()

    thread = threading.Thread(target=produce, name="foonkb-read-ahead", daemon=True)
    thread.start()
    try:
        while True:
            item = ahead.get()
            if item is _END:
                return
            if isinstance(item, BaseException):
                raise item
            yield item
    finally:
        stop.set()
        thread.join()


def stage_text_files(
    con: duckdb.DuckDBPyConnection, files: Sequence[TextFile], progress: Callable[[int], None] = lambda size: None
) -> set[int]:
    """Parse ``files`` in SQL into the staging tables; return the source ids it leaves to Python.

    The staging tables must exist (:func:`foonkb.loader.stage.create_staging`). A file it hands
    back has put nothing in them. ``progress`` is told how many bytes each batch parsed.
    """
    con.execute(query_text("load/text_begin.sql"))
    batches = _Batches(con, progress)
    unreadable: set[int] = set()
    for source_id, first_line, content in _read_ahead(_read_chunks(files), depth=2 * BATCH_BYTES // CHUNK_BYTES):
        if content is None:
            unreadable.add(source_id)
        elif source_id in batches.handed_back:
            progress(len(content))  # the Python parser reads the whole file again: the rest is not parsed here
        elif source_id not in unreadable:
            batches.add(source_id, first_line, content)
    batches.flush()
    files_sent = {
        "source_ids": [f.source_id for f in files],
        "paths": [str(f.path) for f in files],
        "recipes": [f.recipe for f in files],
        "unreadable": [f.source_id in unreadable for f in files],
    }
    try:
        con.execute(query_text("load/text_files.sql"), files_sent)
        con.execute(query_text("load/text_finish.sql"))
        return {source_id for (source_id,) in con.execute(query_text("load/text_handed_back.sql")).fetchall()}
    finally:
        con.execute(query_text("load/text_end.sql"))
