"""The paper's own workload at 1x, as a user runs it: five separate commands.

``foonkb load`` of the universal FOON, ``foonkb derive``, then ``foonkb plan --all`` under idfs, h1
and h2 (75 trees, each replayed and written). Prints each command's wall time (medians of
--repeat runs, each a new process), the part of it that is starting the process (the median of
``foonkb --help``), the total against issue 12's target of 0.7 s, and the floor under any five
commands: five processes that only import DuckDB and open the knowledge base. The issue measured the
paper's own tool at 2.2 s on this machine (preprocess plus 25 goals x 4 searches); that tool is not
run here.

    python bench/paper_workload.py [--repeat 5]
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from timing import FOONKB, command_arguments, median_wall  # noqa: E402


def main() -> None:
    parser = command_arguments(__doc__, 5)
    args = parser.parse_args()
    startup = median_wall([str(FOONKB), "--help"], args.repeat)
    with tempfile.TemporaryDirectory() as tmp:
        db, plans = Path(tmp) / "universal.duckdb", Path(tmp) / "plans"
        commands = {
            "load": [str(FOONKB), "load", str(args.shared / "foon" / "universal"), "--db", str(db)],
            "derive": [str(FOONKB), "derive", "--db", str(db)],
        }
        for strategy in ("idfs", "h1", "h2"):
            commands[f"plan --all -s {strategy}"] = [
                str(FOONKB), "plan", "--all", "--db", str(db), "-s", strategy, "-o", str(plans)
            ]
        total = 0.0
        for name, command in commands.items():
            seconds = median_wall(command, args.repeat)
            total += seconds
            print(f"{name:<20} {seconds:6.3f} s (of which starting the process: about {startup:.3f} s)")
        # What any five processes pay before foonkb does anything: start Python, import DuckDB, open
        # the knowledge base (and close it).
        opening = [sys.executable, "-c", "import duckdb, sys; duckdb.connect(sys.argv[1], read_only=True).close()", str(db)]
        floor = median_wall(opening, args.repeat)
    print(f"{'five commands':<20} {total:6.3f} s (target at most 0.7 s; the paper's tool: 2.2 s, as issue 12 measured it)")
    print(f"{'floor':<20} {5 * floor:6.3f} s: five processes that only import DuckDB and open the knowledge base ({floor:.3f} s each)")


if __name__ == "__main__":
    main()
