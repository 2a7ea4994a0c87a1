"""Pipeline benchmark: load, derive and plan one goal as separate commands, at growing scale.

For each scale (copies of the universal FOON, bench/scaleup.py: 420 copies are about a million
units, 4,200 about ten million) it runs the commands a user runs, each a new process, and prints
each stage's wall time and peak RSS (from the kernel's accounting of that process alone), then
the end-to-end time against the targets of issue 12: one million units in at most 40 s and 4 GB,
ten million in at most 8 minutes and 16 GB. A stage over its budget is named, with its figures.

    python bench/pipeline.py [--scales 1,100,420] [--goal "greek salad"] [--keep DIR] [--memory-limit 3GB]

With --keep, a scaled FOON already in DIR (DIR/420x/FOON.txt) is used again rather than written.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from scaleup import write_scaled_foon

FOONKB = Path(sys.executable).parent / "foonkb"
UNITS_1X = 2376
TARGETS = {420: (40.0, 4.0), 4200: (480.0, 16.0)}  # scale: (seconds end to end, GiB peak RSS)


def stage(command: list[str]) -> tuple[float, float, int]:
    """Run one command; its wall seconds, its own peak RSS in GiB, and its exit status."""
    started = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    seconds = time.perf_counter() - started
    process.returncode = os.waitstatus_to_exitcode(status)
    if process.returncode not in (0, 1):
        message = process.stderr.read().decode(errors="replace").strip().splitlines() if process.stderr else []
        print(f"      {command[1]} failed ({process.returncode}): {message[-1] if message else ''}")
    return seconds, usage.ru_maxrss / (1024 * 1024), process.returncode


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[1].parent / "shared")
    parser.add_argument("--scales", default="1,100,420")
    parser.add_argument("--goal", default="greek salad")
    parser.add_argument("--keep", type=Path, help="Write the scaled FOONs and databases here (default: a temporary folder).")
    parser.add_argument("--memory-limit", help="Pass --memory-limit to load and derive (DuckDB spills to disk past it).")
    args = parser.parse_args()
    universal = args.shared / "foon" / "universal"
    with tempfile.TemporaryDirectory() as scratch:
        work = args.keep or Path(scratch)
        work.mkdir(parents=True, exist_ok=True)
        limit = ["--memory-limit", args.memory_limit] if args.memory_limit else []
        if limit:
            print(f"load and derive with --memory-limit {args.memory_limit}")
        print(f"{'scale':>6} {'units':>10} | {'load':>14} | {'derive':>14} | {'plan 1 goal':>14} | end to end")
        for scale in (int(s) for s in args.scales.split(",")):
            folder = work / f"{scale}x"
            if scale == 1:
                folder = universal
            elif not (folder / "FOON.txt").is_file():
                write_scaled_foon(universal, scale, folder)
            db = work / f"{scale}x.duckdb"
            db.unlink(missing_ok=True)
            figures = {
                "load": stage([str(FOONKB), "load", str(folder), "--db", str(db)] + limit),
                "derive": stage([str(FOONKB), "derive", "--db", str(db)] + limit),
                "plan": stage([str(FOONKB), "plan", args.goal, "--db", str(db)]),
            }
            total = sum(seconds for seconds, _, _ in figures.values())
            peak = max(rss for _, rss, _ in figures.values())
            cells = " | ".join(f"{s:6.1f} s {r:4.1f} GiB" for s, r, _ in figures.values())
            print(f"{scale:>5}x {UNITS_1X * scale:>10,} | {cells} | {total:6.1f} s, peak {peak:.1f} GiB", flush=True)
            if scale in TARGETS:
                seconds, gib = TARGETS[scale]
                over = [name for name, (s, r, _) in figures.items() if r > gib]
                slowest = max(figures, key=lambda name: figures[name][0])
                verdict = "met" if total <= seconds and not over else "NOT met"
                print(f"       target {seconds:g} s and {gib:g} GiB: {verdict}; the slowest stage is {slowest} "
                      f"({figures[slowest][0]:.1f} s)" + (f"; over the memory budget: {', '.join(over)}" if over else ""))


if __name__ == "__main__":
    main()
