"""The whole load: find files, parse, normalise, store — the function behind ``foonkb load``."""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import duckdb

from foonkb.foon.json_form import read_object_list
from foonkb.foon.model import FoonObject
from foonkb.foon.sidecars import read_labels, read_motion_rates, read_utensils
from foonkb.runtime.database import memory_limit as limit_memory
from foonkb.runtime.database import open_database, reported, threads, transaction
from foonkb.runtime.errors import InputError
from foonkb.runtime.progress import step
from foonkb.runtime.resources import query_text

from .read import expand_paths
from .recipe_tables import (
    DishCategory,
    IngredientMapping,
    read_dish_categories,
    read_ingredient_mappings,
)
from .stage import (
    create_staging,
    drop_staging,
    stage_foon_paths,
    stage_listed,
    stage_motion_rates,
)
from .store import (
    NOTHING_STORED,
    Stored,
    new_or_existing,
    normalise_staged,
    read_back,
    side_columns,
    stage_stored,
    write_normalised,
)

# Side files recognised by name in a folder given to `load`; they are not FOON files.
SIDECAR_NAMES = {
    "kitchen": ("kitchen.json",),
    "goals": ("goal_nodes.json", "goals.json"),
    "utensils": ("utensils.txt",),
    "motions": ("motion.txt", "motions.txt"),
    # The lookup tables of recipe adaptation (loader/recipe_tables.py), stored for `foonkb adapt`.
    "dishes": ("recipe_category.json",),
    "default_ingredients": ("default_ingredients.txt",),
    "ingredient_mapping": ("default_ingredient_mapping.json",),
}


# Other files of approximate task tree retrieval (Sakib et al. 2022) that lie beside a FOON, as in
# ../shared/foon/universal-2022/, which foonkb does not need: dish_type.txt repeats the keys of
# recipe_category.json, default_kitchen_item.json holds items kitchen.json already has, and
# object_state_map.json lists the states each label has in the FOON, which the knowledge base
# holds itself (object_states). A folder load leaves them out and says so (LoadResult.ignored),
# instead of failing on them as FOON files.
RETRIEVAL_TABLES = (
    "default_kitchen_item.json",
    "dish_type.txt",
    "object_state_map.json",
)


@dataclass(frozen=True)
class Sidecars:
    """The kitchen, goals, utensils and motion-rate files of a load, and the lookup tables of
    recipe adaptation (any may be absent)."""

    kitchen: Path | None = None
    goals: Path | None = None
    utensils: Path | None = None
    motions: Path | None = None
    dishes: Path | None = None
    default_ingredients: Path | None = None
    ingredient_mapping: Path | None = None

    @classmethod
    def named(cls, **paths: str | os.PathLike[str] | None) -> Sidecars:
        """The side files a load's options name (``kitchen=``, ``goals=``, ...: the CLI's and the
        API's alike), as paths; an option not given (None or empty) is left to the folders."""
        return cls(**{role: Path(path) if path else None for role, path in paths.items()})


def find_sidecars(paths: Sequence[str | Path], given: Sidecars) -> Sidecars:
    """Fill the side files not given explicitly from the folders among ``paths``."""
    found = dict(given.__dict__)
    for path in map(Path, paths):
        if not path.is_dir():
            continue
        for role, names in SIDECAR_NAMES.items():
            for name in names:
                if found[role] is None and (path / name).is_file():
                    found[role] = path / name
    return Sidecars(**found)


def sidecar_files(sidecars: Sidecars) -> set[Path]:
    return {p.resolve() for p in sidecars.__dict__.values() if p is not None}


def retrieval_tables(paths: Sequence[str | Path]) -> list[Path]:
    """The lookup tables of approximate retrieval in the folders among ``paths`` (left out of a load)."""
    return [Path(p) / name for p in paths if Path(p).is_dir() for name in RETRIEVAL_TABLES if (Path(p) / name).is_file()]


def not_foon_files(paths: Sequence[str | Path], sidecars: Sidecars) -> set[Path]:
    """Files in the folders that are not FOON files: side files (found or given) and lookup tables."""
    names = [name for names in SIDECAR_NAMES.values() for name in names] + list(RETRIEVAL_TABLES)
    return sidecar_files(sidecars) | {(Path(p) / name).resolve() for p in paths for name in names}


@dataclass(frozen=True)
class LoadResult:
    """What a load stored, and the side files it took (given or found in the folders)."""

    units: int  # distinct functional units
    objects: int  # rows of objects (count(*)): the units' objects and those no unit mentions
    files: int  # source files, appended ones included
    notes: int  # load_warnings of kind 'note'
    skipped: tuple[InputError, ...]  # blocks --skip-bad-blocks left out
    sidecars: Sidecars
    appended_to: int = 0  # with append: the source files the knowledge base held before
    ignored: tuple[Path, ...] = ()  # lookup tables of approximate retrieval, left out (RETRIEVAL_TABLES)
    objects_in_units: int = 0  # objects the FOON's units mention (objects.in_foon)

    def counted(self) -> str:
        """What was stored, as ``load`` says it: ``2376 units, 4306 objects (4305 in the units, 1
        only in the kitchen, goals or dishes)``; the objects are ``count(*)`` of ``objects``."""
        text = f"{self.units} units, {self.objects} objects"
        if self.objects != self.objects_in_units:
            others = self.objects - self.objects_in_units
            text += f" ({self.objects_in_units} in the units, {others} only in the kitchen, goals or dishes)"
        return text

    def __repr__(self) -> str:
        """One line for a notebook: ``<loaded 2376 units, 4306 objects (...) from 1 file(s); ...>``."""
        extra = f", {len(self.skipped)} block(s) skipped" if self.skipped else ""
        return f"<loaded {self.counted()} from {self.files} file(s); {self.notes} note(s){extra}>"


def _sidecar_paths(sidecars: Sidecars) -> dict[str, str]:
    """Each side file's path, absolute: the table says where it is from wherever it is read."""
    return {role: os.path.abspath(path) for role, path in sidecars.__dict__.items() if path is not None}


@dataclass(frozen=True)
class _SideFiles:
    """What the side files hold (the test oracle's normaliser takes them as they are)."""

    kitchen: list[tuple[FoonObject, int]]
    goals: list[tuple[FoonObject, int]]
    utensils: list[str]
    motion_rates: dict[str, float]
    kitchen_path: str
    goals_path: str
    dish_categories: list[DishCategory]
    dishes_path: str
    default_ingredients: list[str]
    ingredient_mappings: list[IngredientMapping]


def _read_side_files(found: Sidecars, kept: dict[str, Path], base: Stored) -> _SideFiles:
    """Read the side files found; a role in ``kept`` keeps what ``base`` (the stored load) holds."""

    def take(role: str, stored, read):  # type: ignore[no-untyped-def]
        if role in kept:
            return stored
        path = getattr(found, role)
        return read(path) if path is not None else type(stored)()

    def path_of(role: str, stored: str) -> str:
        """Where the file is, absolute (as ``sources.path``), or as stored when kept."""
        path = getattr(found, role)
        return stored if role in kept else (os.path.abspath(path) if path is not None else "")

    return _SideFiles(
        kitchen=take("kitchen", base.kitchen, lambda p: read_object_list(p, "kitchen")),
        goals=take("goals", base.goals, lambda p: read_object_list(p, "goals")),
        utensils=take("utensils", base.utensils, read_utensils),
        motion_rates=take("motions", base.motion_rates, read_motion_rates),
        kitchen_path=path_of("kitchen", base.kitchen_path),
        goals_path=path_of("goals", base.goals_path),
        dish_categories=take("dishes", base.dish_categories, read_dish_categories),
        dishes_path=path_of("dishes", base.dishes_path),
        default_ingredients=take("default_ingredients", base.default_ingredients, read_labels),
        ingredient_mappings=take("ingredient_mapping", base.ingredient_mappings, read_ingredient_mappings),
    )


@dataclass(frozen=True)
class _Staged:
    """A load staged and normalised in temp tables, ready to be written."""

    side_tables: dict[str, dict[str, list]]  # type: ignore[type-arg]
    sidecars: Sidecars
    appended_to: int


def _stage(
    con: duckdb.DuckDBPyConnection,
    paths: Sequence[str | Path],
    sidecars: Sidecars,
    skip_bad_blocks: bool,
    progress: bool,
    append: bool,
) -> _Staged:
    """Stage and normalise, after the sources of the stored knowledge base when appending, into
    temp tables only (the database is not written).

    Side files: the ones given; then, when appending, the ones the knowledge base was loaded with
    (their content as stored); then the ones found in the folders among ``paths``. That is the
    order one load of the old and the new paths together would take them in.
    """
    base = read_back(con) if append else NOTHING_STORED  # a fresh load appends to nothing
    kept = {role: Path(base.sidecars[role]) for role in base.sidecars if getattr(sidecars, role) is None}
    found = find_sidecars(paths, Sidecars(**{**sidecars.__dict__, **kept}))
    create_staging(con)
    if append:
        stage_stored(con)
    stage_foon_paths(
        con, paths, base.source_count, progress=progress, skip_bad_blocks=skip_bad_blocks, exclude=not_foon_files(paths, found)
    )
    side = _read_side_files(found, kept, base)
    stage_listed(con, side.kitchen, side.goals, side.dish_categories, side.kitchen_path, side.goals_path, side.dishes_path)
    stage_motion_rates(con, side.motion_rates)
    with step("normalising", progress):
        normalise_staged(con)
    categories = [(category.types, category.dishes) for category in side.dish_categories]
    side_tables = side_columns(side.utensils, categories, side.default_ingredients, side.ingredient_mappings, _sidecar_paths(found))
    return _Staged(side_tables, found, base.source_count)


def _result(con: duckdb.DuckDBPyConnection, staged: _Staged, paths: Sequence[str | Path]) -> LoadResult:
    """What the load stored, read back from the tables it wrote."""
    ((units, objects, in_units, files, notes),) = con.execute(query_text("load/counts.sql")).fetchall()
    skipped = tuple(
        InputError(path, line or None, message)
        for path, line, message in con.execute(query_text("load/skipped_blocks.sql")).fetchall()
    )
    return LoadResult(
        units, objects, files, notes, skipped, staged.sidecars, staged.appended_to, tuple(retrieval_tables(paths)), in_units
    )


def load(
    paths: Sequence[str | Path],
    db_path: str | Path,
    sidecars: Sidecars = Sidecars(),
    skip_bad_blocks: bool = False,
    progress: bool = False,
    append: bool = False,
    memory_limit: str | None = None,
) -> LoadResult:
    """Read ``paths`` (files or folders) into one universal FOON and store it in ``db_path``.

    All or nothing: the files are staged in temp tables and the knowledge base is written in one
    transaction, so a bad file changes nothing (a file that did not exist is removed again). With
    ``append``, the files are merged into the knowledge base already in ``db_path`` (identity and
    provenance exactly as one load of all the files together); without, they replace it. Either
    way the tables ``foonkb derive`` stored are dropped with the old knowledge base, so planning
    asks for a new derive. ``memory_limit`` ('3GB') caps DuckDB's memory during the load (it
    spills to disk past it); by default DuckDB's own limit holds (80% of RAM).
    """
    if append:
        con = open_database(db_path, read_only=False)
        try:
            return load_into(con, paths, sidecars, skip_bad_blocks, progress, True, str(db_path), memory_limit)
        finally:
            con.close()
    with new_or_existing(db_path) as con:
        return load_into(con, paths, sidecars, skip_bad_blocks, progress, False, str(db_path), memory_limit)


# Below this many bytes of input, a fresh load runs on one DuckDB thread: its hundred statements
# are small, and waking two threads for each costs more than the second one gives. Paired, medians
# of 5 fresh processes (bench/scaleup.py copies of the universal FOON): 1x (0.5 MB) 0.324 s
# against 0.354 s with both threads, 10x (5.9 MB) 0.938 against 1.010 s; at 30x (18 MB) two
# threads win, 2.29 against 2.34 s, and at 100x (60 MB) 4.41 against 7.21 s.
ONE_THREAD_BELOW = 8_000_000


def _input_bytes(paths: Sequence[str | Path]) -> int:
    """The size of the files :func:`.read.expand_paths` finds in ``paths`` (side files such as
    kitchen.json counted too); 0 when one is missing (the load itself then says which)."""
    try:
        return sum(path.stat().st_size for path in expand_paths(paths))
    except (InputError, OSError):
        return 0


def load_into(
    con: duckdb.DuckDBPyConnection,
    paths: Sequence[str | Path],
    sidecars: Sidecars = Sidecars(),
    skip_bad_blocks: bool = False,
    progress: bool = False,
    append: bool = False,
    where: str = "the database",
    memory_limit: str | None = None,
) -> LoadResult:
    """:func:`load` on an open connection (the Python API's: a notebook may hold it). The
    connection keeps nothing of the load but its tables: no temp table, its memory limit and
    threads as they were. A fresh load of under ``ONE_THREAD_BELOW`` bytes runs on one thread."""
    small = not append and _input_bytes(paths) < ONE_THREAD_BELOW
    with limit_memory(con, memory_limit), threads(con, 1 if small else None):
        try:
            # Staging and normalising fill temp tables only, each statement its own transaction, so
            # that what a step drops (each batch of the parser's work tables) is freed at once:
            # within one transaction DuckDB keeps every table dropped until the commit. The
            # knowledge base is written in one transaction, all or nothing.
            with reported(where):
                staged = _stage(con, paths, sidecars, skip_bad_blocks, progress, append)
            with step("writing", progress), transaction(con, where):
                write_normalised(con, staged.side_tables)
            return _result(con, staged, paths)
        finally:
            drop_staging(con)
