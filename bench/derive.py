"""Derive benchmark: rules/reachability.dl per engine at 1x, 10x (and 100x) of the universal FOON.

Loads each scale-up once (bench/scaleup.py), then times `derive` on the embedded engine, and on
Soufflé where the binary is present (printing the ratio). Medians of --repeat runs.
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
from foonkb.derive import derive


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[1].parent / "shared")
    parser.add_argument("--scales", default="1,10")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    engines = ["duckdb"] + (["souffle"] if souffle_path() else [])
    if len(engines) == 1:
        print("souffle: not installed here, embedded engine only")
    universal = args.shared / "foon" / "universal"
    base: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for scale in (int(s) for s in args.scales.split(",")):
            folder = universal if scale == 1 else write_scaled_foon(universal, scale, Path(tmp) / f"{scale}x")
            loaded = Path(tmp) / f"{scale}x.duckdb"
            load([folder], loaded)
            medians = {}
            for engine in engines:
                times = []
                for _ in range(args.repeat):
                    db = Path(tmp) / "run.duckdb"
                    shutil.copy(loaded, db)
                    started = time.perf_counter()
                    derive(db, engine=engine)
                    times.append(time.perf_counter() - started)
                medians[engine] = statistics.median(times)
                base.setdefault(engine, medians[engine])
                growth = medians[engine] / base[engine]
                print(f"{engine:<8} {scale:>4}x ({2376 * scale:>7,} units): median {medians[engine]:.2f} s, {growth:.1f}x the 1x time")
            if "souffle" in medians:
                print(f"         ratio duckdb/souffle at {scale}x: {medians['duckdb'] / medians['souffle']:.1f}")


if __name__ == "__main__":
    main()
