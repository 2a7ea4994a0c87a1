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
import shutil
import tempfile
from collections.abc import Iterable
from pathlib import Path

from foonkb.errors import FoonkbError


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
    """Write ``data`` to ``path`` through a temporary sibling, so a failure leaves nothing half-written."""
    path = Path(path)
    refuse_inputs(path, inputs, option)
    if path.exists() and not path.is_file():  # /dev/stdout, a pipe: write to it, never rename over it
        with open(path, "wb") as handle:
            handle.write(data)
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    descriptor, partial = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".partial")
    try:
        with os.fdopen(descriptor, "wb") as handle:
            handle.write(data)
        os.replace(partial, path)
    except BaseException:
        Path(partial).unlink(missing_ok=True)
        raise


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
        if self.folder.exists() and not self.folder.is_dir():
            raise FoonkbError(f"{option} {self.folder}: exists and is not a folder")
        self.staging = Path(".")

    def __enter__(self) -> OutputFolder:
        parent = self.folder.resolve().parent
        parent.mkdir(parents=True, exist_ok=True)
        self.staging = Path(tempfile.mkdtemp(dir=parent, prefix=f".{self.folder.name or 'out'}.", suffix=".partial"))
        return self

    def __exit__(self, kind: type[BaseException] | None, *_: object) -> None:
        try:
            if kind is None:
                self._move_in()
        finally:
            shutil.rmtree(self.staging, ignore_errors=True)

    def names(self) -> list[str]:
        return sorted(p.name for p in self.staging.iterdir())

    def _move_in(self) -> None:
        staged = sorted(self.staging.iterdir())
        for path in staged:
            self.inputs.refuse(self.folder / path.name, self.option)
        self.folder.mkdir(parents=True, exist_ok=True)
        for path in staged:  # a rename within one file system: each file is whole, or still staged
            os.replace(path, self.folder / path.name)
