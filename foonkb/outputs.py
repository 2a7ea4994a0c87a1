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


def _same_file(a: Path, b: Path) -> bool:
    if a.resolve() == b.resolve():
        return True
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def refuse_inputs(destination: Path, inputs: Iterable[str | Path], option: str = "-o") -> None:
    """A one-line error when ``destination`` is one of ``inputs`` (or one of their DuckDB WAL files)."""
    for given in inputs:
        source = Path(given)
        for protected in (source, Path(str(source) + ".wal")):
            if _same_file(destination, protected):
                raise FoonkbError(
                    f"{option} {destination}: that is {source}, an input of this command; "
                    "writing there would destroy it (choose another name)"
                )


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
        self.inputs = list(inputs)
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
            refuse_inputs(self.folder / path.name, self.inputs, self.option)
        self.folder.mkdir(parents=True, exist_ok=True)
        for path in staged:  # a rename within one file system: each file is whole, or still staged
            os.replace(path, self.folder / path.name)
