"""Timing for the benchmarks: medians of repeated runs, of a function or of a whole command."""

from __future__ import annotations

import argparse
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
