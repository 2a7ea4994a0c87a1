"""Datalog benchmark: a user's programs over the universal FOON, the embedded engine against Soufflé.

Each program runs as a user runs it: `foonkb datalog PROGRAM --db KB` through the API (inputs read
from the knowledge base, the output stored back as a table, both in the time), and on the real
Soufflé 2.5 where `souffle` is on PATH (interpreted, one thread: `souffle -F FACTS -D OUT -j1`,
facts exported beforehand, its own CSV writing in the time). Medians of --repeat runs; Soufflé
runs past --souffle-limit seconds are stopped and reported as such.

Programs (targets on a 2-core machine, from issue 26):
  linear closure   rules/questions/feeds_closure.dl (4,343,969 pairs)      <= 5 s, stored
  doubling closure bench/programs/feeds_closure_doubling.dl (same pairs)   <= 30 s (Soufflé > 300 s)
  same generation  bench/programs/same_generation.dl (11,079,947 pairs)    no slower than Soufflé
rules/reachability.dl at 100x is bench/derive.py --scales 1,100 (it prints its Soufflé ratio).

    python bench/datalog.py [--repeat 3] [--souffle-limit 300] [--only linear,doubling,samegen]
"""

from __future__ import annotations

import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from foonkb.loader import load
from foonkb.loader.facts import export_facts
from timing import command_arguments

from foonkb.datalog import souffle_path
from foonkb.derive.derive import derive
from foonkb.derive.kb_datalog import compile_program, evaluate, store_outputs
from foonkb.runtime.database import open_database

REPO = Path(__file__).resolve().parents[1]
PROGRAMS = {
    "linear": ("linear closure", REPO / "rules" / "questions" / "feeds_closure.dl"),
    "doubling": ("doubling closure", REPO / "bench" / "programs" / "feeds_closure_doubling.dl"),
    "samegen": ("same generation", REPO / "bench" / "programs" / "same_generation.dl"),
}


def embedded(kb: Path, program: Path, scratch: Path) -> tuple[float, dict[str, int]]:
    """Seconds for one `datalog --db` run on a fresh copy of ``kb`` (evaluate and store)."""
    db = scratch / "run.duckdb"
    shutil.copy(kb, db)
    con = open_database(db, read_only=False)
    try:
        started = time.perf_counter()
        checked, text = compile_program(program)
        result = evaluate(con, checked, engine="duckdb", source_text=text)
        counts = store_outputs(con, result, str(program))
        seconds = time.perf_counter() - started
    finally:
        con.close()
    db.unlink()
    return seconds, counts


def souffle(program: Path, facts: Path, scratch: Path, limit: float) -> float | None:
    """Seconds for ``souffle -F facts -D out -j1 program``, or None past ``limit``."""
    out = scratch / "souffle-out"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir()
    started = time.perf_counter()
    try:
        subprocess.run([souffle_path(), "-F", str(facts), "-D", str(out), "-j1", str(program)], check=True, timeout=limit)  # type: ignore[list-item]
    except subprocess.TimeoutExpired:
        return None
    return time.perf_counter() - started


def main() -> None:
    parser = command_arguments(__doc__, repeat=3)
    parser.add_argument("--souffle-limit", type=float, default=300.0)
    parser.add_argument("--only", default=",".join(PROGRAMS))
    args = parser.parse_args()
    binary = souffle_path()
    print(f"souffle: {binary or 'not installed here, embedded engine only'}")
    with tempfile.TemporaryDirectory() as tmp:
        scratch = Path(tmp)
        kb = scratch / "universal.duckdb"
        load([args.shared / "foon" / "universal"], kb)
        derive(kb, engine="duckdb")
        facts = scratch / "facts"
        con = open_database(kb)
        export_facts(con, facts)
        con.close()
        for key in args.only.split(","):
            label, program = PROGRAMS[key]
            runs = [embedded(kb, program, scratch) for _ in range(args.repeat)]
            mine = statistics.median(seconds for seconds, _ in runs)
            rows = ", ".join(f"{r} {n:,}" for r, n in runs[0][1].items())
            line = f"{label:<17} foonkb (duckdb, stored as a table): median {mine:.2f} s of {args.repeat} ({rows})"
            if binary:
                # Soufflé's runs are long: one past the limit ends its series.
                times: list[float] = []
                for _ in range(args.repeat):
                    seconds = souffle(program, facts, scratch, args.souffle_limit)
                    if seconds is None:
                        break
                    times.append(seconds)
                if len(times) < args.repeat:
                    line += f"; souffle -j1: did not finish in {args.souffle_limit:g} s"
                else:
                    theirs = statistics.median(times)
                    line += f"; souffle -j1: median {theirs:.2f} s; ratio foonkb/souffle {mine / theirs:.2f}"
            print(line, flush=True)


if __name__ == "__main__":
    main()
