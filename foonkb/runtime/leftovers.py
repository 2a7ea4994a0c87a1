"""What a command made for itself and must not leave behind when the process ends at once.

Staged outputs (:mod:`foonkb.render.outputs`) and private temp folders (:func:`foonkb.runtime.database.private_temp_folder`)
are removed by their own clean-up when a command ends, even by Ctrl-C. One ending runs none of
it: when DuckDB does not stop a query it was told to stop, :mod:`foonkb.runtime.interrupts` ends the process
with ``os._exit``. Each such path is noted here while it exists, and :func:`remove_all` removes
whatever is still noted then. So too DuckDB's own spill files of this process: DuckDB 2.0.1 names
them ``duckdb_temp_<pid>_...`` in a connection's temp directory (``DB.tmp`` beside a file) and
removes them when it closes; a process that ends at once left them there for good (a later
connection to the file does not remove another process's files).

A staged output is noted *before* it is made (:func:`create`), and what is still noted when the
process ends by way of ``sys.exit`` (Ctrl-C, SIGTERM, an error) is removed then too: a signal
that came just as ``mkdtemp`` returned, or between a ``with``'s ``__enter__`` and its block, left
an empty ``.OUT.xxxxxxxx.partial`` folder that no clean-up knew of (1 ``plan --all`` in 12).
"""

from __future__ import annotations

import atexit
import os
import secrets
import shutil
import threading

_lock = threading.Lock()
_paths: set[str] = set()
_spill_folders: dict[str, bool] = {}  # a DuckDB temp directory: whether it was there when noted


def note(path: str | os.PathLike[str]) -> None:
    """``path`` (a file or a folder) is the command's own until :func:`forget`."""
    global _swept_at_exit
    with _lock:
        _paths.add(os.fspath(path))
        if not _swept_at_exit:
            atexit.register(remove_noted, os.getpid())
            _swept_at_exit = True


_swept_at_exit = False


def create(directory: str | os.PathLike[str], prefix: str, suffix: str, folder: bool = False) -> tuple[str, int]:
    """A new file, open for writing (its descriptor), or folder (descriptor -1) in ``directory``,
    named ``prefix``, eight random characters, ``suffix`` as ``tempfile`` names them, and readable
    by its owner only; its absolute path, noted before it is made, so no moment leaves it unknown
    to the clean-up."""
    for _ in range(100):
        path = os.path.abspath(os.path.join(os.fspath(directory), f"{prefix}{secrets.token_hex(4)}{suffix}"))
        note(path)
        try:
            if folder:
                os.mkdir(path, 0o700)
                return path, -1
            return path, os.open(path, os.O_RDWR | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0), 0o600)
        except OSError as error:
            forget(path)  # not made: the name is another's (FileExistsError), or nothing could be
            if not isinstance(error, FileExistsError):
                raise
    raise FileExistsError(f"{directory}: no free name {prefix}XXXXXXXX{suffix} in 100 tries")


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
    remove_noted()


def remove_noted(pid: int | None = None) -> None:
    """Remove every path still noted (as the process ends: ``atexit``), and forget them; given
    ``pid``, only in that process (a forked child's exit leaves its parent's paths alone)."""
    if pid is not None and pid != os.getpid():
        return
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


# ---- what a process that ended at once (kill -9) left ------------------------------------------

# A staged output whose name holds no owner (as foonkb named them before the owner's process id
# was part of the name) is swept once it is this old, in seconds (a day): no command of foonkb's
# leaves a staging folder untouched that long while it runs.
STALE_AFTER = 24 * 3600


def staging_prefix(name: str) -> str:
    """The start of a staged output's name for ``name`` (``.NAME.PID.``, then random characters
    and ``.partial``): hidden, and naming the process that owns it, so a later command can tell a
    staged output of a process that is gone (:func:`sweep_stale`)."""
    return f".{name}.{os.getpid()}."


def staging(directory: str | os.PathLike[str], name: str, folder: bool = False) -> tuple[str, int]:
    """A staged output for ``name`` in ``directory`` (:func:`create`, named by
    :func:`staging_prefix`, ending ``.partial``), after sweeping what a killed command left for
    that name (:func:`sweep_stale`): what :mod:`foonkb.render.outputs` writes a file or a folder into."""
    sweep_stale(directory, name)
    return create(directory, staging_prefix(name), ".partial", folder=folder)


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process: alive
        return True
    return True


def sweep_stale(directory: str | os.PathLike[str], name: str, now: float | None = None) -> list[str]:
    """Remove the staged outputs for ``name`` in ``directory`` that a process which ended at once
    (kill -9, a power cut) left: ``.NAME.PID.XXXXXXXX.partial`` whose process is gone, and
    ``.NAME.XXXXXXXX.partial`` (no owner in the name) older than :data:`STALE_AFTER`. Nothing else
    is touched: not another name's, not a live process's. Returns the paths removed."""
    import re
    import time

    pattern = re.compile(rf"\.{re.escape(name)}\.(?:(\d+)\.)?([A-Za-z0-9_]{{8}})\.partial")
    now = time.time() if now is None else now
    removed = []
    try:
        entries = list(os.scandir(directory))
    except OSError:
        return removed
    for entry in entries:
        found = pattern.fullmatch(entry.name)
        if found is None:
            continue
        try:
            info = entry.stat(follow_symlinks=False)
        except OSError:
            continue
        pid = found.group(1)
        if pid is not None and (int(pid) == 0 or _alive(int(pid))):
            continue
        if pid is None and now - info.st_mtime < STALE_AFTER:
            continue
        if entry.is_dir(follow_symlinks=False):
            shutil.rmtree(entry.path, ignore_errors=True)
        else:
            try:
                os.unlink(entry.path)
            except OSError:
                continue
        removed.append(entry.path)
    return removed
