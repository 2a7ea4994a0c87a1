"""Shared fixtures: where the shared corpus is, a CLI runner, loaded databases."""

from __future__ import annotations

import atexit
import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import duckdb
import pytest
from click.testing import CliRunner

from foonkb.cli import main

# Compiled Datalog programs (foonkb.datalog.compiled) go to a folder of the test run's own, not the
# user's cache; the commands the tests start inherit it. Set before foonkb compiles anything.
if "FOONKB_CACHE_DIR" not in os.environ:
    os.environ["FOONKB_CACHE_DIR"] = tempfile.mkdtemp(prefix="foonkb-test-cache-")
    atexit.register(shutil.rmtree, os.environ["FOONKB_CACHE_DIR"], True)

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


def signal_and_wait(process: subprocess.Popen[str], number: int, within: float) -> tuple[str, str, float]:
    """Send ``number`` to ``process`` and wait for it to end: its stdout, its stderr and the
    seconds it took. One that runs on past ``within`` seconds is killed (it would outlive the
    test) and fails the test."""
    import time

    sent = time.perf_counter()
    process.send_signal(number)
    try:
        out, err = process.communicate(timeout=within)
    except subprocess.TimeoutExpired:
        process.kill()
        process.communicate()
        raise AssertionError(f"{process.args}: did not end within {within} s of signal {number}") from None
    return out, err, time.perf_counter() - sent


@contextlib.contextmanager
def mounted_tmpfs(mount: Path, options: str) -> Iterator[Path]:
    """A tmpfs mounted at ``mount`` (``size=256k``, ``ro,size=64k``): a real full or read-only
    file system. Needs the right to mount (root, as CI runs); the test skips, saying so, without."""
    mount.mkdir(parents=True, exist_ok=True)
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(mount)], capture_output=True, text=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({done.stderr.strip() or 'not permitted'}): needs root")
    try:
        yield mount
    finally:
        subprocess.run(["umount", str(mount)], check=False)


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

    from foonkb.derive.derive import derive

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


# ---- the misuse tests' helpers (test_faults_and_signals.py, test_time_limits.py, test_output_safety.py, ...)

FOONKB = Path(sys.executable).parent / "foonkb"
FOREVER = "n(0).\nn(x + 1) :- n(x).\n.decl n(x:number)\n.output n\n"


def interrupt_after(seconds: float, *args: str, cwd: Path | None = None) -> tuple[int, str, float]:
    """Run foonkb, send it SIGINT after ``seconds``; its exit status, stderr and how long it took to stop."""
    process = subprocess.Popen([str(FOONKB), *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
    time.sleep(seconds)
    _, err, took = signal_and_wait(process, signal.SIGINT, 30)
    return process.returncode, err, took


@pytest.fixture
def small_disk(tmp_path):
    """A 256 KiB tmpfs: a real full disk."""
    with mounted_tmpfs(tmp_path / "disk", "size=256k") as mount:
        yield mount


@pytest.fixture
def kb_folder(tmp_path, sample_derived_db) -> Path:
    """A folder holding a derived knowledge base and another database beside it."""
    shutil.copy(sample_derived_db, tmp_path / "kb.duckdb")
    con = duckdb.connect(str(tmp_path / "other.duckdb"))
    con.execute("create table precious as select 42 as answer")
    con.close()
    return tmp_path


def kitchen_folder(tmp_path: Path, foon: str | None = None, kitchen: list | None = None) -> Path:
    """A folder with a one-unit FOON.txt and a kitchen.json of ``kitchen`` (one item a line, from line 2)."""
    folder = tmp_path / "kb"
    folder.mkdir(exist_ok=True)
    (folder / "FOON.txt").write_text(foon or "//\nO\twater\nS\tcold\nM\tboil\nO\twater\nS\thot\n//\n")
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    items = kitchen if kitchen is not None else [water]
    (folder / "kitchen.json").write_text("[\n" + ",\n".join(json.dumps(item) for item in items) + "\n]\n")  # line 2, 3, ...
    return folder


# What makes a test slow here (pytest -m "not slow" leaves them out): the universal FOON loaded
# and derived, a real browser, a notebook kernel, and hypothesis's many examples. Modules marked
# by hand (pytestmark = pytest.mark.slow) stay so.
SLOW_FIXTURES = {"universal_db", "universal_derived_db", "universal_con", "browser"}


def pytest_collection_modifyitems(items) -> None:  # type: ignore[no-untyped-def]
    for item in items:
        hypothesis = getattr(getattr(item, "obj", None), "is_hypothesis_test", False)
        if hypothesis or SLOW_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)
