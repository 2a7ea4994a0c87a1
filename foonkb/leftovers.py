"""What a command made for itself and must not leave behind when the process ends at once.

Staged outputs (:mod:`foonkb.outputs`) and private temp folders (:func:`foonkb.database.private_temp_folder`)
are removed by their own clean-up when a command ends, even by Ctrl-C. One ending runs none of
it: when DuckDB does not stop a query it was told to stop, :mod:`foonkb.interrupts` ends the process
with ``os._exit``. Each such path is noted here while it exists, and :func:`remove_all` removes
whatever is still noted then.
"""

from __future__ import annotations

import os
import shutil
import threading

_lock = threading.Lock()
_paths: set[str] = set()


def note(path: str | os.PathLike[str]) -> None:
    """``path`` (a file or a folder) is the command's own until :func:`forget`."""
    with _lock:
        _paths.add(os.fspath(path))


def forget(path: str | os.PathLike[str]) -> None:
    """``path`` was removed, or moved into place, by its own clean-up."""
    with _lock:
        _paths.discard(os.fspath(path))


def remove_all() -> None:
    """Remove every path still noted (files and folders; what is gone already is no error)."""
    with _lock:
        paths = sorted(_paths)
        _paths.clear()
    for path in paths:
        if os.path.isdir(path) and not os.path.islink(path):
            shutil.rmtree(path, ignore_errors=True)
        else:
            try:
                os.unlink(path)
            except OSError:
                pass
