"""Derive benchmark: rules/reachability.dl per engine at 1x, 10x (and 100x) of the universal FOON.

Loads each scale-up once (bench/scaleup.py), then times `derive` on the embedded engine both ways
it runs a recursive stratum (one recursive DuckDB query, or a statement loop per semi-naive
round; by default it picks by size), and on Soufflé where the binary is present (printing the
ratio). Medians of --repeat runs of the evaluation (rules in, relations out) and of the whole call
(which also stores the derived tables and the planner's choices), and each evaluation's growth
against the 1x figure.
Targets on a 2-core machine: embedded 1x under 0.3 s, 100x under 3 s, growing about linearly.

    python bench/derive.py [--scales 1,10,100] [--repeat 3]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from foonkb.loader import load
from scaleup import write_scaled_foon

from foonkb.datalog import souffle_path
from foonkb.derive.derive import derive

# (label, engine, recursive_query)
RUNS = [("duckdb/query", "duckdb", True), ("duckdb/loop", "duckdb", False), ("duckdb/auto", "duckdb", None)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[1].parent / "shared")
    parser.add_argument("--scales", default="1,10")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    runs = RUNS + ([("souffle", "souffle", None)] if souffle_path() else [])
    if not souffle_path():
        print("souffle: not installed here, embedded engine only")
    universal = args.shared / "foon" / "universal"
    base: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for scale in (int(s) for s in args.scales.split(",")):
            folder = universal if scale == 1 else write_scaled_foon(universal, scale, Path(tmp) / f"{scale}x")
            loaded = Path(tmp) / f"{scale}x.duckdb"
            load([folder], loaded)
            medians = {}
            for label, engine, recursive_query in runs:
                evaluation, whole = [], []
                for _ in range(args.repeat):
                    db = Path(tmp) / "run.duckdb"
                    shutil.copy(loaded, db)
                    started = time.perf_counter()
                    result = derive(db, engine=engine, recursive_query=recursive_query)
                    whole.append(time.perf_counter() - started)
                    evaluation.append(result.seconds)
                medians[label] = statistics.median(evaluation)
                base.setdefault(label, medians[label])
                growth = medians[label] / base[label]
                print(
                    f"{label:<13} {scale:>4}x ({2376 * scale:>7,} units): evaluation median {medians[label]:.2f} s "
                    f"({growth:.1f}x the 1x time); whole derive call {statistics.median(whole):.2f} s",
                    flush=True,
                )
            if "souffle" in medians:
                print(f"              ratio duckdb/souffle at {scale}x: {medians['duckdb/auto'] / medians['souffle']:.1f}")


if __name__ == "__main__":
    main()
