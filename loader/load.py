"""The whole load: find files, parse, normalise, store — the function behind ``foonkb load``."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from .foon_json import read_object_list
from .normalise import KnowledgeBase, build_knowledge_base
from .read import read_foon_paths
from .sidecars import read_motion_rates, read_utensils
from .store import load_database

# Side files recognised by name in a folder given to `load`; they are not FOON files.
SIDECAR_NAMES = {
    "kitchen": ("kitchen.json",),
    "goals": ("goal_nodes.json", "goals.json"),
    "utensils": ("utensils.txt",),
    "motions": ("motion.txt", "motions.txt"),
}


@dataclass(frozen=True)
class Sidecars:
    """The kitchen, goals, utensils and motion-rate files of a load (any may be absent)."""

    kitchen: Path | None = None
    goals: Path | None = None
    utensils: Path | None = None
    motions: Path | None = None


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


def read_knowledge_base(
    paths: Sequence[str | Path], sidecars: Sidecars, skip_bad_blocks: bool = False, progress: bool = False
) -> KnowledgeBase:
    """Parse and normalise everything; touches no database."""
    exclude = sidecar_files(sidecars) | {
        (Path(p) / name).resolve() for p in paths for names in SIDECAR_NAMES.values() for name in names
    }
    sources = read_foon_paths(paths, progress=progress, skip_bad_blocks=skip_bad_blocks, exclude=exclude)
    return build_knowledge_base(
        sources,
        kitchen=read_object_list(sidecars.kitchen, "kitchen") if sidecars.kitchen else (),
        goals=read_object_list(sidecars.goals, "goals") if sidecars.goals else (),
        utensils=read_utensils(sidecars.utensils) if sidecars.utensils else (),
        motion_rates=read_motion_rates(sidecars.motions) if sidecars.motions else {},
        kitchen_path=str(sidecars.kitchen or ""),
        goals_path=str(sidecars.goals or ""),
    )


@dataclass(frozen=True)
class LoadResult:
    """What a load stored, and the side files it took (given or found in the folders)."""

    kb: KnowledgeBase
    sidecars: Sidecars


def load(
    paths: Sequence[str | Path],
    db_path: str | Path,
    sidecars: Sidecars = Sidecars(),
    skip_bad_blocks: bool = False,
    progress: bool = False,
) -> LoadResult:
    """Read ``paths`` (files or folders) into one universal FOON and store it in ``db_path``.

    Everything is parsed before the database is opened, so a bad file changes nothing.
    """
    sidecars = find_sidecars(paths, sidecars)
    kb = read_knowledge_base(paths, sidecars, skip_bad_blocks, progress)
    load_database(kb, db_path)
    return LoadResult(kb, sidecars)
