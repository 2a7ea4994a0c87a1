"""The paper's own workload at 1x, as a user runs it: five separate commands.

``foonkb load`` of the universal FOON, ``foonkb derive``, then ``foonkb plan --all`` under idfs, h1
and h2 (75 trees, each replayed and written). Prints each command's wall time (medians of
--repeat runs, each a new process), the part of it that is starting the process (the median of
``foonkb --help``), the total against issue 12's target of 0.7 s, and the floor under any five
commands: five processes that only import DuckDB and open the knowledge base. The issue measured the
paper's own tool at 2.2 s on this machine (preprocess plus 25 goals x 4 searches); that tool is not
run here.

    python bench/paper_workload.py [--repeat 5]
    python bench/paper_workload.py --one-process [--repeat 5]

``--one-process`` (issue 28) runs the same work through the Python API in one process, as a
notebook or a script does: import and connect, ``load`` of the universal FOON, ``derive``, and the
75 paper-mode trees of ``plan_many`` (paper-idfs, paper-h1, paper-h2 over the 25 goals), each
repeat a fresh interpreter; it prints the median of each stage and of the whole process. The
paper's tool is not on this machine (no copy of it is stored here), so the ratio against it
cannot be run: the issue measured it at 2.1-2.3 s here, for a target of at most 0.45 s.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from timing import FOONKB, command_arguments, median_wall  # noqa: E402


ONE_PROCESS = """
import json, sys, tempfile, time
from pathlib import Path
started = time.perf_counter()
import foonkb
from foonkb.strategies import PAPER_STRATEGIES
stages = {}
with tempfile.TemporaryDirectory() as tmp:
    kb = foonkb.connect(Path(tmp) / "universal.duckdb")
    stages["import and connect"] = time.perf_counter() - started
    at = time.perf_counter(); kb.load(Path(sys.argv[1]) / "foon" / "universal"); stages["load"] = time.perf_counter() - at
    at = time.perf_counter(); kb.derive(); stages["derive"] = time.perf_counter() - at
    at = time.perf_counter()
    trees = [a for s in PAPER_STRATEGIES for a in kb.plan_many(strategy=s)]
    stages[f"{len(trees)} paper-mode plans"] = time.perf_counter() - at
    at = time.perf_counter(); kb.close(); stages["close"] = time.perf_counter() - at
stages["whole process"] = time.perf_counter() - started
print(json.dumps(stages))
"""


def one_process(args) -> None:  # type: ignore[no-untyped-def]
    """The workload through the API in one process, --repeat fresh interpreters: each stage's median."""
    import json
    import statistics
    import subprocess

    runs = [
        json.loads(subprocess.run([sys.executable, "-c", ONE_PROCESS, str(args.shared)], capture_output=True, text=True, check=True).stdout)
        for _ in range(args.repeat)
    ]
    for stage in runs[0]:
        times = [run[stage] for run in runs]
        print(f"{stage:<22} {statistics.median(times):6.3f} s (median of {len(times)}; {min(times):.3f}-{max(times):.3f})")
    print("the paper's tool is not on this machine: issue 28 measured it at 2.1-2.3 s here; 5x faster is about 0.45 s")


def main() -> None:
    parser = command_arguments(__doc__, 5)
    parser.add_argument("--one-process", action="store_true", help="the workload through the API in one process (issue 28)")
    args = parser.parse_args()
    if args.one_process:
        one_process(args)
        return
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
