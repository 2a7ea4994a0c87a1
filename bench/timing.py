"""Timing for the benchmarks: medians of repeated runs, of a function or of a whole command."""

from __future__ import annotations

import statistics
import subprocess
import time
from collections.abc import Callable
from typing import Any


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
