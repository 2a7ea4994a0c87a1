"""What a command made for itself and must not leave behind when the process ends at once.

Staged outputs (:mod:`foonkb.outputs`) and private temp folders (:func:`foonkb.database.private_temp_folder`)
are removed by their own clean-up when a command ends, even by Ctrl-C. One ending runs none of
it: when DuckDB does not stop a query it was told to stop, :mod:`foonkb.interrupts` ends the process
with ``os._exit``. Each such path is noted here while it exists, and :func:`remove_all` removes
whatever is still noted then. So too DuckDB's own spill files of this process: DuckDB 2.0.1 names
them ``duckdb_temp_<pid>_...`` in a connection's temp directory (``DB.tmp`` beside a file) and
removes them when it closes; a process that ends at once left them there for good (a later
connection to the file does not remove another process's files).
"""

from __future__ import annotations

import os
import shutil
import threading

_lock = threading.Lock()
_paths: set[str] = set()
_spill_folders: dict[str, bool] = {}  # a DuckDB temp directory: whether it was there when noted


def note(path: str | os.PathLike[str]) -> None:
    """``path`` (a file or a folder) is the command's own until :func:`forget`."""
    with _lock:
        _paths.add(os.fspath(path))


def forget(path: str | os.PathLike[str]) -> None:
    """``path`` was removed, or moved into place, by its own clean-up."""
    with _lock:
        _paths.discard(os.fspath(path))


def note_spill_folder(folder: str) -> None:
    """``folder`` is a DuckDB connection's temp directory: :func:`remove_all` removes this
    process's spill files in it, and the folder too if it was not there now and is left empty."""
    folder = os.path.abspath(folder)
    with _lock:
        _spill_folders.setdefault(folder, os.path.isdir(folder))


def remove_all() -> None:
    """Remove every path still noted (files and folders; what is gone already is no error), and
    this process's DuckDB spill files."""
    import glob

    with _lock:
        paths = sorted(_paths)
        _paths.clear()
        spills = dict(_spill_folders)
    for folder, was_there in spills.items():
        for spilled in glob.glob(os.path.join(glob.escape(folder), f"duckdb_temp_{os.getpid()}_*")):
            try:
                os.unlink(spilled)
            except OSError:
                pass
        if not was_there:
            try:
                os.rmdir(folder)  # only when empty: another process's files stay
            except OSError:
                pass
    for path in paths:
        if os.path.isdir(path) and not os.path.islink(path):
            shutil.rmtree(path, ignore_errors=True)
        else:
            try:
                os.unlink(path)
            except OSError:
                pass
