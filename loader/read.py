"""Find and parse FOON files: files or folders in, unit occurrences and their sources out."""

from __future__ import annotations

from collections.abc import Iterable, Sequence, Set
from dataclasses import dataclass
from pathlib import Path

from tqdm import tqdm

from foonkb.errors import InputError
from foonkb.textfile import read_text_file

from .foon_json import parse_foon_json
from .foon_text import BadBlockError, parse_foon_text, source_comments
from .model import UnitOccurrence

FOON_SUFFIXES = (".txt", ".foon", ".json")


@dataclass(frozen=True, slots=True)
class SourceFile:
    """One parsed file: where it is, its form, and the units it holds in file order."""

    path: str
    form: str  # "text" or "json"
    recipe: str  # file name without its extension
    urls: tuple[str, ...]
    units: tuple[UnitOccurrence, ...]
    skipped: tuple[BadBlockError, ...] = ()


def expand_paths(paths: Iterable[str | Path], exclude: Set[Path] = frozenset()) -> list[Path]:
    """Files as given; folders as their FOON files (``.txt``, ``.foon``, ``.json``), sorted.

    Files in ``exclude`` (resolved paths of side files such as ``kitchen.json``) are skipped.
    """
    found: list[Path] = []
    for given in paths:
        path = Path(given)
        if path.is_dir():
            found.extend(
                sorted(
                    p
                    for p in path.rglob("*")
                    if p.is_file() and p.suffix.lower() in FOON_SUFFIXES and p.resolve() not in exclude
                )
            )
        elif path.exists():
            found.append(path)
        else:
            raise InputError(path, None, "no such file or folder")
    return found


def read_foon_file(path: Path, skip_bad_blocks: bool = False) -> SourceFile:
    """Parse one FOON file by its extension: ``.json`` subgraph, anything else FOON text."""
    if path.suffix.lower() == ".json":
        return SourceFile(str(path), "json", path.stem, (), tuple(parse_foon_json(path)))
    text = read_text_file(path)
    skipped: list[BadBlockError] | None = [] if skip_bad_blocks else None
    units = parse_foon_text(text, str(path), skipped)
    return SourceFile(str(path), "text", path.stem, tuple(source_comments(text)), tuple(units), tuple(skipped or ()))


def read_foon_paths(
    paths: Sequence[str | Path],
    progress: bool = False,
    skip_bad_blocks: bool = False,
    exclude: Set[Path] = frozenset(),
) -> list[SourceFile]:
    """Parse every FOON file under ``paths``; a progress bar appears when it takes over a second."""
    files = expand_paths(paths, exclude)
    if not files:
        raise InputError(", ".join(map(str, paths)), None, "no FOON files found (.txt, .foon or .json)")
    bar = tqdm(files, desc="parsing", unit="file", delay=1.0, disable=not progress, leave=False)
    return [read_foon_file(path, skip_bad_blocks) for path in bar]
