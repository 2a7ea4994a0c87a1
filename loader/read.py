"""Find and parse FOON files: files or folders in, unit occurrences and their sources out.

:func:`foonkb.loader.stage.stage_foon_paths` is the loader's way: each text file that DuckDB reads
as the Python parser does goes to the SQL parser (:mod:`.text_sql`), every other file (JSON, text
beyond ASCII, text the SQL finds a problem in) to the Python parsers here, and both write the same
staging tables (:mod:`.stage`). :func:`read_foon_paths` parses everything in Python: the reference
the SQL path is tested against, and what tools that want records (``bench/scaleup.py``) use.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from pathlib import Path

from foonkb.foon.json_form import parse_foon_json
from foonkb.foon.model import UnitOccurrence
from foonkb.foon.text_form import BadBlockError, parse_foon_text, source_comments
from foonkb.runtime.errors import InputError
from foonkb.runtime.textfile import read_text_file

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
    notes: tuple[InputError, ...] = ()  # kept, but worth knowing (load_warnings, kind 'note')


def expand_paths(paths: Iterable[str | Path], exclude: AbstractSet[Path] = frozenset()) -> list[Path]:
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
    """Parse one FOON file by its extension: ``.json`` subgraph, anything else FOON text.

    What no input form may hold, checked here for all of them: a file with no functional unit is
    an error; a unit with no input objects (it would make something from nothing) is a bad block,
    skipped with ``skip_bad_blocks``. Kept, as notes: a unit with no outputs (it makes nothing),
    and an output that is a bare tool the unit did not take in (bare tools are never made, so the
    kitchen must have it).
    """
    skipped: list[BadBlockError] = []
    if path.suffix.lower() == ".json":
        form, comments, parsed = "json", (), parse_foon_json(path)
    else:
        text = read_text_file(path)
        form, comments = "text", tuple(source_comments(text))
        parsed = parse_foon_text(text, str(path), skipped if skip_bad_blocks else None)
    units, notes = [], []
    for unit in parsed:
        if not unit.inputs:
            error = BadBlockError(str(path), unit.line, "unit has no input objects: it would make its outputs from nothing")
            if not skip_bad_blocks:
                raise error
            skipped.append(error)
            continue
        units.append(unit)
        notes.extend(unit_notes(unit, str(path)))
    if not units:
        detail = f" ({len(skipped)} block(s) skipped)" if skipped else ""
        raise InputError(path, None, f"holds no functional unit{detail}; an empty FOON file is not a knowledge base")
    return SourceFile(str(path), form, path.stem, comments, tuple(units), tuple(skipped), tuple(notes))


def unit_notes(unit: UnitOccurrence, path: str) -> list[InputError]:
    """What is worth knowing about a unit that is kept as it is."""
    if not unit.outputs:
        return [InputError(path, unit.line, f"unit ({unit.motion}) has no output objects: it makes nothing")]
    had = {obj.key for obj in unit.inputs}
    return [
        InputError(path, unit.line, f"output {obj.label!r} is a bare tool (no state, ingredient or container) the "
                   "unit did not take in: bare tools are never made, so the kitchen must have it")
        for obj in unit.outputs
        if obj.is_bare_tool and obj.key not in had
    ]


def read_foon_paths(
    paths: Sequence[str | Path],
    progress: bool = False,
    skip_bad_blocks: bool = False,
    exclude: AbstractSet[Path] = frozenset(),
) -> list[SourceFile]:
    """Parse every FOON file under ``paths``; a progress bar appears when it takes over a second."""
    files = expand_paths(paths, exclude)
    if not files:
        raise InputError(", ".join(map(str, paths)), None, "no FOON files found (.txt, .foon or .json)")
    from foonkb.runtime.progress import progress_bar, ticking

    with ticking(progress_bar(progress, total=len(files), desc="parsing", unit="file")) as bar:
        parsed = []
        for path in files:
            parsed.append(read_foon_file(path, skip_bad_blocks))
            bar.update(1)
    return parsed
