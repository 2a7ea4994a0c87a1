"""Timing for the benchmarks: medians of repeated runs, of a function or of a whole command.

The processes a benchmark times run on cached bytecode, as a user's do from the second run on:
``compile_bytecode`` writes it first. These machines set ``PYTHONDONTWRITEBYTECODE``, so a
module edited since its ``.pyc`` was written would otherwise be compiled again in every timed run.
"""

from __future__ import annotations

import argparse
import compileall
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

FOONKB = Path(sys.executable).parent / "foonkb"  # the command line, in the virtualenv running the benchmark


def command_arguments(doc: str | None, repeat: int) -> argparse.ArgumentParser:
    """The options every whole-command benchmark takes: where ``shared/`` is, how many runs."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[1].parent / "shared")
    parser.add_argument("--repeat", type=int, default=repeat)
    return parser


def median_seconds(job: Callable[[], Any], repeat: int) -> float:
    """The median wall time of ``repeat`` calls of ``job``."""
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        job()
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def median_wall(command: list[str], repeat: int, check: bool = False) -> float:
    """The median wall time of ``repeat`` runs of ``command``, each a new process, output discarded."""
    return median_seconds(
        lambda: subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=check), repeat
    )


def compile_bytecode(*folders: Path) -> None:
    """Write the bytecode of every module under ``folders`` (by default foonkb's own packages:
    foonkb, foonkb.loader, foonkb.rules), so that no timed run compiles a module from source."""
    if not folders:
        import foonkb.loader
        import foonkb.rules

        folders = tuple(Path(path) for package in (foonkb, foonkb.loader, foonkb.rules) for path in package.__path__)
    for folder in folders:
        if not compileall.compile_dir(str(folder), quiet=1):
            raise SystemExit(f"{folder}: a module does not compile")
