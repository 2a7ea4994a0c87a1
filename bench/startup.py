"""Startup benchmark: how long the command takes from process start to exit.

Prints medians of --repeat runs, each a new process, on the machine it runs on:
* ``foonkb --help`` (target at most 0.15 s: heavy modules are imported only where a command needs them);
* ``foonkb plan GOAL`` on a derived 1x knowledge base, the tree written to /dev/null (target at
  most 0.3 s wall).

    python bench/startup.py [--repeat 7] [--goal "greek salad"]
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from timing import FOONKB, command_arguments, compile_bytecode, median_wall


def main() -> None:
    parser = command_arguments(__doc__, 7)
    parser.add_argument("--goal", default="greek salad")
    args = parser.parse_args()
    compile_bytecode()
    print(f"foonkb --help: median {median_wall([str(FOONKB), '--help'], args.repeat, check=True):.3f} s (target <= 0.15 s)")
    with tempfile.TemporaryDirectory() as tmp:
        db = Path(tmp) / "universal.duckdb"
        subprocess.run([str(FOONKB), "load", str(args.shared / "foon" / "universal"), "--db", str(db)], check=True,
                       capture_output=True)
        subprocess.run([str(FOONKB), "derive", "--db", str(db)], check=True, capture_output=True)
        plan = median_wall([str(FOONKB), "plan", args.goal, "--db", str(db)], args.repeat, check=True)
        print(f"foonkb plan {args.goal!r} (1x, derived): median {plan:.3f} s wall (target <= 0.3 s)")


if __name__ == "__main__":
    main()
