"""Compiled programs kept between processes, as Python keeps ``.pyc`` files.

Parsing and checking ``rules/reachability.dl`` takes about 0.07 s, and importing the parser (lark)
0.04 s more: a third of a derive at 1x in a fresh process. :func:`compile_file` keeps what
:func:`~foonkb.datalog.check.check_program` made, pickled, in a private folder of the user's cache
(``$FOONKB_CACHE_DIR``, else ``$XDG_CACHE_HOME/foonkb``, else ``~/.cache/foonkb``), under a key of
the file's path as given (error messages name it), its text, and the text of every source file of
this package: a changed program, or a changed foonkb, is compiled again. Only programs that
compile are kept; one that does not is parsed each time, so its error is the parser's own.

The folder is trusted only when it belongs to the user and nobody else may write to it (a pickle
runs code when read); otherwise, or when the cache cannot be read or written (a read-only home),
the program is compiled as if there were no cache. ``FOONKB_CACHE_DIR=`` (empty) turns it off.
At most :data:`KEPT` programs are kept, the least recently used dropped first; nothing in the
folder but the files named as this module names them (``<key>.foonkb-datalog``) is ever removed.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import os
import pickle
import re
import tempfile
from pathlib import Path

from foonkb.runtime.textfile import read_text_file

from .check import CheckedProgram
from .errors import program_name

KEPT = 64  # compiled programs kept in the cache folder
SUFFIX = ".foonkb-datalog"  # a kept program is <64 hex digits of its key><SUFFIX>
_KEPT_NAME = re.compile(r"[0-9a-f]{64}" + re.escape(SUFFIX))


def cache_folder() -> Path | None:
    """Where compiled programs are kept, or None when the cache is turned off."""
    given = os.environ.get("FOONKB_CACHE_DIR")
    if given is not None:
        return Path(given) if given else None
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "foonkb"


@functools.cache
def _compiler_fingerprint() -> bytes:
    """The text of this package's sources: a foonkb that compiles differently keys differently."""
    digest = hashlib.sha256()
    package = Path(__file__).parent
    for name in sorted(os.listdir(package)):
        if name.endswith((".py", ".lark")):
            digest.update(name.encode() + b"\0" + (package / name).read_bytes() + b"\0")
    return digest.digest()


def _trusted(folder: Path) -> bool:
    """The folder exists (made if need be, private), is the user's, and only the user may write to it."""
    try:
        folder.mkdir(mode=0o700, parents=True, exist_ok=True)
        status = folder.stat()
    except OSError:
        return False
    owner_is_us = not hasattr(os, "getuid") or status.st_uid == os.getuid()
    return owner_is_us and not status.st_mode & 0o022


def compile_file(path: str | Path) -> CheckedProgram:
    """Parse and check a ``.dl`` file, or take what an earlier process made of the same text."""
    from .check import check_program

    path = Path(path)
    name = program_name(path)
    text = read_text_file(path)
    folder = cache_folder()
    kept = None
    if folder is not None and _trusted(folder):
        key = hashlib.sha256(_compiler_fingerprint() + name.encode() + b"\0" + text.encode()).hexdigest()
        kept = folder / f"{key}{SUFFIX}"
        checked = _read_kept(kept)
        if checked is not None:
            return checked
    from .parser import parse_program

    checked = check_program(parse_program(text, name))
    if kept is not None:
        _keep(kept, checked)
    return checked


def _read_kept(kept: Path) -> CheckedProgram | None:
    """The program an earlier process kept there, or None (not kept yet, or unreadable)."""
    try:
        with open(kept, "rb") as file:
            checked = pickle.load(file)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError, TypeError, ValueError):
        return None
    if not isinstance(checked, CheckedProgram):
        return None
    with contextlib.suppress(OSError):  # a folder it cannot touch still gives the program
        os.utime(kept)  # recently used
    return checked


def _keep(kept: Path, checked: CheckedProgram) -> None:
    """Write the compiled program whole (a temporary file renamed), then drop the least recently used."""
    try:
        folder = kept.parent
        descriptor, temporary = tempfile.mkstemp(dir=folder, prefix=".compiling-", suffix=SUFFIX)
        try:
            with os.fdopen(descriptor, "wb") as file:
                pickle.dump(checked, file, protocol=pickle.HIGHEST_PROTOCOL)
            os.replace(temporary, kept)
        except BaseException:
            os.unlink(temporary)
            raise
        # Only files named as this module names them are dropped: a folder given as the cache may
        # hold other files, and they are not the cache's to remove.
        programs = sorted(
            (p for p in folder.iterdir() if _KEPT_NAME.fullmatch(p.name)), key=lambda p: p.stat().st_mtime, reverse=True
        )
        for old in programs[KEPT:]:
            old.unlink(missing_ok=True)
    except (OSError, pickle.PicklingError, RecursionError):
        pass  # a cache that cannot be written is no cache
