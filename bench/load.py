"""Load benchmark: the universal FOON and its 10x and 100x scale-ups, parse → normalise → store.

Prints the median wall time of ``repeat`` loads at each scale (copies whose intermediate objects
are distinct per copy, bench/scaleup.py), the growth ratios 10x/1x and 100x/10x (linear growth:
10), and the targets of issue 12: 100x in at most 4 s, each ratio at most 11. For comparison it
also times the Python reference loader (``tests/oracle/store.py``'s ``read_knowledge_base`` + ``load_database``, what
``foonkb load`` ran before the SQL loader) once at 1x and 10x, and ``load --append`` of the
bundled sample (``data/``) onto each stored scale: the stored sources are staged again in SQL.

    python bench/load.py [--shared ../shared] [--repeat 3] [--keep DIR]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))  # the reference loader: tests/oracle/

from foonkb.loader import load
from foonkb.loader.loading import Sidecars
from oracle.store import load_database, read_knowledge_base
from scaleup import write_scaled_foon

SAMPLE = Path(__file__).resolve().parents[1] / "data"


def time_load(folder: Path, db: Path) -> float:
    db.unlink(missing_ok=True)
    started = time.perf_counter()
    load([folder], db)
    return time.perf_counter() - started


def time_append(stored: Path, db: Path) -> float:
    db.write_bytes(stored.read_bytes())
    started = time.perf_counter()
    load([SAMPLE], db, append=True)
    return time.perf_counter() - started


def time_reference(folder: Path, db: Path) -> float:
    db.unlink(missing_ok=True)
    started = time.perf_counter()
    load_database(read_knowledge_base([folder], Sidecars()), db)
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[1].parent / "shared")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--keep", type=Path, help="Scaled FOONs here (DIR/100x/FOON.txt), used again when present.")
    args = parser.parse_args()
    universal = args.shared / "foon" / "universal"
    with tempfile.TemporaryDirectory() as scratch:
        work = args.keep or Path(scratch)
        medians = {}
        for scale in (1, 10, 100):
            folder = universal if scale == 1 else work / f"{scale}x"
            if scale > 1 and not (folder / "FOON.txt").is_file():
                write_scaled_foon(universal, scale, folder)
            times = [time_load(folder, Path(scratch) / "kb.duckdb") for _ in range(args.repeat)]
            medians[scale] = statistics.median(times)
            print(f"load {scale:>3}x ({2376 * scale:>7,} units): median {medians[scale]:7.3f} s of {len(times)}", flush=True)
            appends = [time_append(Path(scratch) / "kb.duckdb", Path(scratch) / "appended.duckdb") for _ in range(args.repeat)]
            print(f"     {'':>3}  load --append of data/ onto it: median {statistics.median(appends):7.3f} s", flush=True)
            if scale < 100:
                reference = time_reference(folder, Path(scratch) / "reference.duckdb")
                print(f"     {'':>3}  Python reference loader, once: {reference:7.3f} s", flush=True)
    print(f"ratio 10x/1x: {medians[10] / medians[1]:.1f}, 100x/10x: {medians[100] / medians[10]:.1f}  (target: at most 11 each)")
    verdict = "met" if medians[100] <= 4.0 else "NOT met"
    print(f"target 100x in at most 4 s: {verdict} ({medians[100]:.2f} s)")


if __name__ == "__main__":
    main()
