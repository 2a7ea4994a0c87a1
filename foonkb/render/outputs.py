"""Writing outputs whole or not at all, and never over an input.

Every file a command writes goes through here: :func:`write_file` for one file, :class:`OutputFolder`
for a set (``facts --out``, ``datalog -D``, ``plan --all -o``, ``report -o``). Files are written
into a temporary sibling first and renamed into place only when all of them are complete, so a
full disk or an error half way leaves no partial file (and, for a folder, none of the new files).
A destination that is one of the command's inputs (the knowledge base itself, above all) is
refused before anything is written.
"""

from __future__ import annotations

import os
import re
import shutil
import stat
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from foonkb.runtime import leftovers
from foonkb.runtime.errors import FoonkbError

if TYPE_CHECKING:  # Self is typing's from Python 3.11; only the annotations name it
    from typing_extensions import Self


class _Inputs:
    """A command's inputs (and their DuckDB WAL files), resolved once, so that checking a folder
    of a thousand outputs against a thousand inputs costs a thousand lookups, not a million."""

    def __init__(self, inputs: Iterable[str | Path]) -> None:
        self.by_path: dict[Path, Path] = {}
        self.by_inode: dict[tuple[int, int], Path] = {}
        for given in inputs:
            source = Path(given)
            for protected in (source, Path(str(source) + ".wal")):
                self.by_path.setdefault(protected.resolve(), source)
                try:
                    info = protected.stat()
                except OSError:
                    continue
                self.by_inode.setdefault((info.st_dev, info.st_ino), source)

    def refuse(self, destination: Path, option: str) -> None:
        """A one-line error when ``destination`` is one of the inputs (the same path, or the same
        file by another name: a link)."""
        source = self.by_path.get(destination.resolve())
        if source is None:
            try:
                info = destination.stat()
            except OSError:
                return
            source = self.by_inode.get((info.st_dev, info.st_ino))
        if source is not None:
            raise FoonkbError(
                f"{option} {destination}: that is {source}, an input of this command; "
                "writing there would destroy it (choose another name)"
            )


def refuse_inputs(destination: Path, inputs: Iterable[str | Path], option: str = "-o") -> None:
    """A one-line error when ``destination`` is one of ``inputs`` (or one of their DuckDB WAL files)."""
    _Inputs(inputs).refuse(destination, option)


def write_file(path: str | Path, data: bytes, inputs: Iterable[str | Path] = (), option: str = "-o") -> None:
    """Write ``data`` to ``path`` through a temporary sibling, so a failure leaves nothing half-written.

    The file gets the mode an ordinary write would give it: an existing file keeps its own, a new
    one 0666 less the umask. A link is written through (the link stays a link); a file without
    write permission is refused, not replaced."""
    path = Path(path)
    refuse_inputs(path, inputs, option)
    if path.exists() and not path.is_file():  # /dev/stdout, a pipe: write to it, never rename over it
        with _named(path), open(path, "wb") as handle:  # /dev/full: the error names it
            handle.write(data)
        return
    target = path.resolve() if path.is_symlink() else path
    if target.exists():
        mode = stat.S_IMODE(target.stat().st_mode)
        if not mode & 0o222:
            raise FoonkbError(f"{option} {path}: the file is read-only; it was left as it is (choose another name)")
    else:
        mode = 0o666 & ~_umask()
    refuse_missing_parent(target, path, option)
    with _named(path):
        partial, descriptor = leftovers.staging(target.parent, target.name)
    try:
        with _named(path):
            with os.fdopen(descriptor, "wb") as handle:
                handle.write(data)
            os.chmod(partial, mode)
            os.replace(partial, target)
    except BaseException:
        Path(partial).unlink(missing_ok=True)
        raise
    finally:
        leftovers.forget(partial)


def refuse_missing_parent(target: Path, given: Path, option: str) -> None:
    """A one-line error when the folder ``target`` would be written in does not exist: a
    mistyped folder is not created (``given``: the name the user gave, for the message)."""
    parent = target.parent
    if not parent.is_dir():
        what = "is a file, not a folder" if parent.exists() else "does not exist (create it first)"
        raise FoonkbError(f"{option} {given}: {parent} {what}; nothing was written")


class _named:
    """An OSError in the block names ``path``, what the user gave, not a hidden staging name, nor
    nothing at all (a failed write, on a full disk, carries no file name)."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def __enter__(self) -> None:
        return None

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None, _tb: object) -> None:
        if isinstance(error, OSError) and not isinstance(error, (BrokenPipeError, InterruptedError)):
            raise OSError(error.errno, error.strerror, str(self.path)) from None


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current


class OutputFolder:
    """Files for one folder, staged in a temporary sibling and moved in together at the end.

        with OutputFolder("facts/", inputs=[db]) as out:
            (out.staging / "unit.facts").write_text(...)
        # here every file is in facts/; had anything failed, none of them would be

    Files of the folder that this command does not write are left as they are.
    """

    def __init__(self, folder: str | Path, inputs: Iterable[str | Path] = (), option: str = "-o") -> None:
        self.folder = Path(folder)
        self.inputs = _Inputs(inputs)
        self.option = option
        if str(folder) == "-":
            raise FoonkbError(f"{option} -: this command writes a folder of files, not standard output (give a folder name)")
        if self.folder.exists() and not self.folder.is_dir():
            raise FoonkbError(f"{option} {self.folder}: exists and is not a folder")
        self.staging = Path(".")

    def __enter__(self) -> Self:
        parent = self.folder.resolve().parent
        refuse_missing_parent(self.folder.resolve(), self.folder, self.option)
        with _named(self.folder):
            staging, _ = leftovers.staging(parent, self.folder.name or "out", folder=True)
        self.staging = Path(staging)
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None, _tb: object) -> None:
        try:
            if kind is None:
                with _named(self.folder):
                    self._move_in()
        finally:
            shutil.rmtree(self.staging, ignore_errors=True)
            leftovers.forget(self.staging)
        # A write into the staging folder that failed (a full disk): name the folder the user gave.
        if isinstance(error, OSError) and (error.filename is None or str(self.staging) in str(error.filename)):
            raise OSError(error.errno, error.strerror, str(self.folder)) from None

    def names(self) -> list[str]:
        return sorted(p.name for p in self.staging.iterdir())

    def _move_in(self) -> None:
        staged = sorted(self.staging.iterdir())
        for path in staged:
            self.inputs.refuse(self.folder / path.name, self.option)
        self.folder.mkdir(exist_ok=True)
        for path in staged:  # a rename within one file system: each file is whole, or still staged
            os.replace(path, self.folder / path.name)


# File name stems: at most this many bytes (file systems allow 255; a suffix and an extension follow).
MAX_STEM_BYTES = 120


def safe_stem(name: str, fallback: str) -> str:
    """``name`` as a file name stem: characters other than letters, digits, '.', '-' and '_'
    become '_', it starts with none of '.', '-' and '_' (a hidden file, or one a command reads as
    an option: ``-rf``), and it is cut to :data:`MAX_STEM_BYTES` bytes of UTF-8 (``fallback`` if
    nothing is left)."""
    stem = re.sub(r"[^\w.-]+", "_", name, flags=re.UNICODE).lstrip("._-").rstrip("_")
    stem = stem.encode("utf-8")[:MAX_STEM_BYTES].decode("utf-8", errors="ignore").rstrip("_")
    return stem or fallback


def unique_stems(stems: Sequence[str], taken: Iterable[str] = ()) -> list[str]:
    """``stems`` made unique, in order: a stem met again gets -2, -3, ..., never one that is
    itself among ``stems`` (x, x and x-2 become x, x-3 and x-2), so no file overwrites another's.
    A stem among ``taken`` (the stems of the folder's own files: ``index`` for its index page, in
    any case) gets a suffix too (index becomes index-2)."""
    reserved = set(stems)
    own = {stem.casefold() for stem in taken}
    used: set[str] = set()
    unique = []
    for stem in stems:
        chosen, n = stem, 2
        while chosen in used or chosen.casefold() in own or (chosen != stem and chosen in reserved):
            chosen, n = f"{stem}-{n}", n + 1
        used.add(chosen)
        unique.append(chosen)
    return unique


INDEX_STEM = "index"  # the index page of a folder of HTML pages (index.html)


def goal_file_names(goals, taken: Iterable[str] = ()) -> dict[int, str]:  # type: ignore[no-untyped-def]
    """A file name stem per goal (``plan --all``, ``report``): its label made safe (and short
    enough for any file system); goals whose labels give the same stem get their object id added,
    and a stem that still meets another (a goal labelled ice_cream-2) or one of ``taken`` (the
    folder's own files: :data:`INDEX_STEM`) a further suffix, so no file overwrites another's."""
    from collections import Counter

    stems = {goal.object_id: safe_stem(goal.label, "goal") for goal in goals}
    sharing = Counter(stems.values())
    wanted = [stem if sharing[stem] == 1 else f"{stem}-{object_id}" for object_id, stem in stems.items()]
    return dict(zip(stems, unique_stems(wanted, taken)))
