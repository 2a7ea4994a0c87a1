"""Shared fixtures: where the shared corpus is, a CLI runner, loaded databases."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from foonkb.cli import main

REPO = Path(__file__).resolve().parent.parent
SHARED = REPO.parent / "shared"
FOON = SHARED / "foon"
VECTORS = SHARED / "datalog-vectors"
DATA = REPO / "data"


def _souffle_missing() -> bool:
    from foonkb.datalog import souffle_path

    return souffle_path() is None


NO_SOUFFLE = "the souffle binary is not installed here (not on PATH, FOONKB_SOUFFLE unset)"
# Both engines, for the tests of every path that runs a Datalog program (derive, datalog, errors,
# interrupts, time limits, full disks): the souffle case is skipped, saying so, without the binary.
ENGINES = [
    pytest.param("duckdb", id="duckdb"),
    pytest.param("souffle", id="souffle", marks=pytest.mark.skipif(_souffle_missing(), reason=NO_SOUFFLE)),
]


def need_shared() -> None:
    if not FOON.is_dir():
        pytest.skip(f"the shared corpus is not at {SHARED} (clone the repository beside shared/)")


@pytest.fixture
def run():
    """Run the foonkb CLI in-process; returns the click Result."""
    runner = CliRunner()

    def invoke(*args: str):
        return runner.invoke(main, [str(a) for a in args], catch_exceptions=False)

    return invoke


@pytest.fixture(scope="session")
def universal_db(tmp_path_factory) -> Path:
    """The universal FOON with its kitchen, goals, utensils and motions, loaded once."""
    need_shared()
    from foonkb.loader import load

    path = tmp_path_factory.mktemp("universal") / "universal.duckdb"
    load([FOON / "universal"], path)
    return path


@pytest.fixture(scope="session")
def sample_db(tmp_path_factory) -> Path:
    """The bundled data/ corpus, loaded once."""
    from foonkb.loader import load

    path = tmp_path_factory.mktemp("sample") / "sample.duckdb"
    load([DATA], path)
    return path


def _derived_copy(source: Path, tmp_path_factory, name: str) -> Path:
    import shutil

    from foonkb.derive import derive

    path = tmp_path_factory.mktemp(name) / source.name
    shutil.copy(source, path)
    assert derive(path, engine="duckdb").engine == "duckdb"
    return path


@pytest.fixture(scope="session")
def universal_derived_db(universal_db, tmp_path_factory) -> Path:
    """The universal FOON after `foonkb derive` with the embedded engine (derived once)."""
    return _derived_copy(universal_db, tmp_path_factory, "universal-derived")


@pytest.fixture(scope="session")
def sample_derived_db(sample_db, tmp_path_factory) -> Path:
    """The bundled data/ corpus after `foonkb derive`."""
    return _derived_copy(sample_db, tmp_path_factory, "sample-derived")


@pytest.fixture(scope="module")
def universal_con(universal_derived_db):
    """A read-only connection to the derived universal FOON, one per test module."""
    import duckdb

    connection = duckdb.connect(str(universal_derived_db), read_only=True)
    yield connection
    connection.close()
