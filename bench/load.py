"""Load benchmark: the universal FOON and a 100x synthetic scale-up, parse → normalise → store.

Prints the median of several runs for 1x, the time for 100x, and the ratio 100x/1x (linear growth
means about 100). Target: the universal FOON in under 0.5 s.

    python bench/load.py [--shared ../shared] [--copies 100] [--repeat 5]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from foonkb.loader import load
from scaleup import write_scaled_foon


def time_load(folder: Path, db: Path) -> float:
    db.unlink(missing_ok=True)
    started = time.perf_counter()
    load([folder], db)
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[1].parent / "shared")
    parser.add_argument("--copies", type=int, default=100)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    universal = args.shared / "foon" / "universal"
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        one = [time_load(universal, work / "1x.duckdb") for _ in range(args.repeat)]
        scaled = write_scaled_foon(universal, args.copies, work / f"{args.copies}x")
        big = [time_load(scaled, work / "big.duckdb") for _ in range(max(1, args.repeat // 2))]
    m1, mb = statistics.median(one), statistics.median(big)
    print(f"load 1x    (2,376 units): median {m1:.3f} s of {len(one)}  (target < 0.5 s)")
    print(f"load {args.copies}x ({2376 * args.copies:,} units): median {mb:.3f} s of {len(big)}")
    print(f"ratio {args.copies}x/1x: {mb / m1:.1f}  (linear: {args.copies})")


if __name__ == "__main__":
    main()
