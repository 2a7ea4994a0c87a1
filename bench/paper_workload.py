"""The paper's own workload at 1x, as a user runs it: five separate commands.

``foonkb load`` of the universal FOON, ``foonkb derive``, then ``foonkb plan --all`` under idfs, h1
and h2 (75 trees, each replayed and written). Prints each command's wall time (medians of
--repeat runs, each a new process), the part of it that is starting the process (the median of
``foonkb --help``), the total against issue 12's target of 0.7 s, and the floor under any five
commands: five processes that only import DuckDB and open the knowledge base. The issue measured the
paper's own tool at 2.2 s on this machine (preprocess plus 25 goals x 4 searches); ``--one-process``
runs it beside foonkb.

    python bench/paper_workload.py [--repeat 5]

``--one-process`` (issue 28) runs the same work through the Python API in one process, as a
notebook or a script does: import and connect, ``load`` of the universal FOON, ``derive``, and the
75 paper-mode trees of ``plan_many`` (paper-idfs, paper-h1, paper-h2 over the 25 goals), each
repeat a fresh interpreter; it prints the median of each stage and of the whole process.

Paired with it, in the same run, the paper's tool: ``preprocess.create_graph`` (FOON.txt -> FOON.pkl) then
``search_Main.py`` (25 goals x 4 searches: BFS, IDFS and the greedy H1 and H2), as published in
ryanstapf/FOONSearch, run on ``shared/foon/universal``'s files (the snapshot's FOON.txt, kitchen,
goals, motion rates and utensils are byte for byte those). Its three Python files are read from
``--paper-tool``: a checkout of that repository, or the git directory ``fetch
github:ryanstapf/FOONSearch`` leaves (by default ``../.mirror/ryanstapf+FOONSearch/repo`` beside
the project, when it is there); nothing of it is kept in this repository. foonkb and the tool run
alternately, each repeat in fresh processes; the ratio is the median of the pairs' ratios.
Beside them, in fresh processes of the same run, DuckDB's own share (``FLOOR``): start DuckDB,
create a new file as foonkb does, write the finished knowledge base's tables into it (copied from
one foonkb made before the timing) and checkpoint it; and what 5x the tool leaves past that.
And foonkb's statements alone (``REPLAY``): every statement the workload ran, noted once before
the timing with its parameters, run again one after another in a fresh process with no Python of
foonkb's between them, each stage's share and the whole against a fifth of the tool's time.
Without the tool, the foonkb figures alone are printed, and the line says why. Both run on cached
bytecode, written before the timing starts (``timing.compile_bytecode``), as a second run of either
does.

    python bench/paper_workload.py --one-process [--repeat 5] [--paper-tool DIR]

``derive`` runs on the embedded engine in every run (``ENGINE``), with Soufflé on PATH or not, and
the output says so: ``auto`` would pick Soufflé where it is installed, whose evaluation runs in its
own process and reads a temporary facts folder gone by the time REPLAY runs (replaying such a
derive's statements failed: ``Cannot open file ".../foonkb-souffle-.../facts/unit.facts"``), and
the figures would then be another engine's than those of a machine without it.
"""

from __future__ import annotations

import copy
import functools
import itertools
import sys
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

from timing import FOONKB, command_arguments, compile_bytecode, median_wall

from foonkb.runtime.database import STORAGE_VERSION

ENGINE = "duckdb"  # derive's engine in every run: the embedded one (see the module docs)
ENGINE_LINE = f"derive's engine: {ENGINE} (the embedded one, pinned: Soufflé on PATH or not)"

ONE_PROCESS = """
import json, sys, tempfile, time
from pathlib import Path
started = time.perf_counter()
import foonkb
from foonkb.plan.strategies import PAPER_STRATEGIES
stages = {}
with tempfile.TemporaryDirectory() as tmp:
    kb = foonkb.connect(Path(tmp) / "universal.duckdb")
    stages["import and connect"] = time.perf_counter() - started
    at = time.perf_counter(); kb.load(Path(sys.argv[1]) / "foon" / "universal"); stages["load"] = time.perf_counter() - at
    at = time.perf_counter(); kb.derive(engine=sys.argv[2]); stages["derive"] = time.perf_counter() - at
    at = time.perf_counter()
    trees = [a for s in PAPER_STRATEGIES for a in kb.plan_many(strategy=s)]
    stages[f"{len(trees)} paper-mode plans"] = time.perf_counter() - at
    at = time.perf_counter(); kb.close(); stages["close"] = time.perf_counter() - at
stages["whole process"] = time.perf_counter() - started
print(json.dumps(stages))
"""


# DuckDB's own share of that work, which no change to foonkb's SQL or Python removes: start
# DuckDB and create a new file as foonkb does (at foonkb's storage version, sys.argv[2], then
# opened plainly), copy into it the finished knowledge base's tables (sys.argv[1], made by foonkb
# before the timing: every base, derived and choice table, in one transaction), and checkpoint and
# close. It imports DuckDB alone, not foonkb.
FLOOR = """
import json, sys, tempfile, time
from pathlib import Path
started = time.perf_counter()
import duckdb
stages = {}
with tempfile.TemporaryDirectory() as tmp:
    path = str(Path(tmp) / "copy.duckdb")
    duckdb.connect(path, config={"storage_compatibility_version": sys.argv[2]}).close()
    con = duckdb.connect(path)
    stages["import and create"] = time.perf_counter() - started
    at = time.perf_counter()
    finished = "'" + sys.argv[1].replace("'", "''") + "'"  # ATTACH takes no parameter: an SQL string
    con.execute(f"attach {finished} as finished (read_only)")
    names = [n for (n,) in con.execute("select table_name from duckdb_tables() where database_name = 'finished'").fetchall()]
    con.execute("begin")
    for name in names:
        con.execute(f'create table "{name}" as select * from finished."{name}"')
    con.execute("commit")
    con.execute("detach finished")
    stages[f"write its {len(names)} tables"] = time.perf_counter() - at
    at = time.perf_counter(); con.close(); stages["checkpoint and close"] = time.perf_counter() - at
stages["whole process"] = time.perf_counter() - started
print(json.dumps(stages))
"""


# foonkb's own statements and nothing else: every statement the workload ran (RecordedConnection
# noted them, with their parameters as they were bound, in a pickle at sys.argv[1]), run again one
# after another in a fresh process on a new file made as foonkb makes it (at sys.argv[2], the
# storage version, sys.argv[3]), with no Python of foonkb's between them: no parsing, no
# normalising in Python, no replays of the trees. Each result is fetched whole, as foonkb fetches
# what it reads. It imports DuckDB alone, not foonkb. What it takes is what the workload's SQL
# costs as written; only less work in DuckDB brings foonkb below it.
REPLAY = """
import json, pickle, sys, time
from pathlib import Path
noted = pickle.loads(Path(sys.argv[1]).read_bytes())
started = time.perf_counter()
import duckdb
stages = {}
duckdb.connect(sys.argv[2], config={"storage_compatibility_version": sys.argv[3]}).close()
connections = {0: duckdb.connect(sys.argv[2])}
stages["import and create"] = time.perf_counter() - started
# A cursor's statements count in the stage that opened it (derive's checkpoint runs in a thread of
# its own while the plans go on, so it may have been noted among theirs); the connection's own in
# the stage under way.
opened_in, spent, stage, each = {0: None}, {}, None, []
for kind, on, text, parameters in noted:
    if kind == "stage":
        stage = text
        spent[stage] = [0.0, 0]
        each.append(0.0)
        continue
    at = time.perf_counter()
    if kind == "cursor":
        connections[parameters] = connections[on].cursor()
        opened_in[parameters] = stage
    elif kind == "close":
        connections.pop(on).close()
    elif kind == "view":
        connections[on].execute(f'create or replace temp view "{text}" as {parameters}')
    elif kind == "executemany":
        connections[on].executemany(text, parameters)
    else:
        connections[on].execute(text, parameters).fetchall()
    seconds = time.perf_counter() - at
    charged = spent[opened_in[on] or stage]
    charged[0] += seconds
    charged[1] += kind in ("execute", "executemany", "view")
    each.append(seconds)
for stage, (seconds, statements) in spent.items():
    stages[f"{stage}: {statements} statements" if statements else stage] = seconds
stages["whole process"] = time.perf_counter() - started
print(json.dumps(stages))
print(json.dumps(each))  # each noted entry's seconds, in order (stage marks: 0)
"""


class RecordedConnection:
    """A DuckDB connection that notes every statement run on it or on its cursors, for REPLAY:
    (kind, connection number, SQL text, parameters copied as bound), in one list shared with its
    cursors. Only the calls the workload makes are noted; any other goes to DuckDB unnoted."""

    def __init__(self, con: Any, noted: list[tuple[str, int, str | None, Any]], numbers: Any = None, number: int = 0) -> None:
        self._con, self._noted, self._number = con, noted, number
        self._numbers = numbers or itertools.count(1)  # the next cursor's number, shared with the cursors

    def _note(self, kind: str, text: str | None, parameters: Any) -> None:
        self._noted.append((kind, self._number, text, copy.deepcopy(parameters)))  # lists are reused after the call

    def execute(self, query: Any, parameters: Any = None) -> Any:
        # A statement of extract_statements (derive's cook classes) is noted as its SQL text.
        self._note("execute", query if isinstance(query, str) else query.query, parameters)
        return self._con.execute(query, parameters)

    def executemany(self, query: str, parameters: Any = None) -> Any:
        self._note("executemany", query, parameters)
        return self._con.executemany(query, parameters)

    def sql(self, query: str, params: Any = None, **options: Any) -> Any:
        self._note("execute", query, params)
        return self._con.sql(query, params=params, **options)

    def register(self, name: str, relation: Any) -> Any:
        self._note("view", name, relation.sql_query())  # a relation of the connection's, as a view
        return self._con.register(name, relation)

    def cursor(self) -> RecordedConnection:
        number = next(self._numbers)
        self._noted.append(("cursor", self._number, None, number))
        return RecordedConnection(self._con.cursor(), self._noted, self._numbers, number)

    def close(self) -> None:
        self._noted.append(("close", self._number, None, None))
        self._con.close()

    def __getattr__(self, name: str) -> Any:
        return getattr(self._con, name)


COSTLIEST = 10  # how many of the replayed statements --one-process names
STATEMENTS = ("execute", "executemany", "view")  # the noted entries that are statements


def costliest_statements(noted: list[tuple[str, int, str | None, Any]], each: list[list[float]]) -> list[tuple[float, str, str]]:
    """The COSTLIEST statements of the replays ``each`` (each entry's seconds, in ``noted``'s order)
    by their median: (seconds, the stage it ran in, its first line, shortened)."""
    import statistics

    rows, stage = [], ""
    for index, (kind, _, text, _) in enumerate(noted):
        if kind == "stage":
            stage = text or ""
        elif kind in STATEMENTS:
            first = (text or "").strip().splitlines()[0].removeprefix("-- ")
            first = first if len(first) <= 72 else first[:71] + "…"
            rows.append((statistics.median(replay[index] for replay in each), stage, first))
    return sorted(rows, reverse=True)[:COSTLIEST]


def record_workload(foon: Path, folder: Path) -> tuple[Path, Path]:
    """The workload on the FOON folder ``foon`` run once by foonkb (untimed), every statement
    noted: the finished knowledge base, for FLOOR to copy, and the statements, for REPLAY."""
    import pickle

    import foonkb
    from foonkb.plan.strategies import PAPER_STRATEGIES

    path, noted = folder / "finished.duckdb", []
    kb = foonkb.connect(path)
    kb.con = RecordedConnection(kb.con, noted)  # type: ignore[assignment]
    # A stage per strategy: the first reads what the others reuse (objects, steps, the kitchen),
    # so its share is about what one `plan --all` command asks of DuckDB.
    stages: list[tuple[str, Callable[[], Any]]] = [("load", lambda: kb.load(foon)), ("derive", functools.partial(kb.derive, engine=ENGINE))]
    stages += [(f"plans {strategy}", functools.partial(kb.plan_many, strategy=strategy)) for strategy in PAPER_STRATEGIES]
    for stage, work in [*stages, ("close", kb.close)]:
        noted.append(("stage", 0, stage, None))
        work()
    statements = folder / "statements.pickle"
    statements.write_bytes(pickle.dumps(noted))
    return path, statements


PAPER_TOOL_FILES = ("FOON_class.py", "preprocess.py", "search_Main.py")
PAPER_TOOL_DATA = ("FOON.txt", "goal_nodes.json", "kitchen.json", "motion.txt", "utensils.txt")
DEFAULT_PAPER_TOOL = Path(__file__).resolve().parents[1].parent / ".mirror" / "ryanstapf+FOONSearch" / "repo"


def paper_tool_sources(where: Path | None) -> dict[str, bytes] | None:
    """The tool's Python files from a checkout or from a git directory (HEAD); None when absent."""
    import subprocess

    if where is None or not where.exists():
        return None
    if all((where / name).is_file() for name in PAPER_TOOL_FILES):
        return {name: (where / name).read_bytes() for name in PAPER_TOOL_FILES}
    sources = {}
    for name in PAPER_TOOL_FILES:
        shown = subprocess.run(["git", "--git-dir", str(where), "show", f"HEAD:{name}"], capture_output=True, check=False)
        if shown.returncode != 0:
            raise SystemExit(f"--paper-tool {where}: neither a checkout nor a git directory holding {name}")
        sources[name] = shown.stdout
    return sources


def run_paper_tool(sources: dict[str, bytes], universal: Path) -> dict[str, float]:
    """One run of the tool in a fresh folder: preprocess, then the 25 goals x 4 searches (wall s of each)."""
    import shutil
    import subprocess
    import time

    with tempfile.TemporaryDirectory(prefix="paper-tool-") as tmp:
        for name, text in sources.items():
            (Path(tmp) / name).write_bytes(text)
        for name in PAPER_TOOL_DATA:
            shutil.copyfile(universal / name, Path(tmp) / name)
        compile_bytecode(Path(tmp))  # its modules on cached bytecode too, as foonkb's are (untimed)
        seconds = {}
        # preprocess.py only defines create_graph (the snapshot ships the FOON.pkl it made): call it.
        for stage, command in (
            ("preprocess", ["-c", "from preprocess import create_graph; create_graph('FOON.txt')"]),
            ("searches", ["search_Main.py"]),
        ):
            started = time.perf_counter()
            subprocess.run([sys.executable, *command], cwd=tmp, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, check=True)
            seconds[stage] = time.perf_counter() - started
        trees = len(list(Path(tmp).glob("output_*.txt")))
        if trees != 100:
            raise SystemExit(f"the paper's tool wrote {trees} task-tree files, not 25 goals x 4 searches = 100")
        seconds["whole"] = seconds["preprocess"] + seconds["searches"]
        return seconds


def one_process(args) -> None:  # type: ignore[no-untyped-def]
    """The workload through the API in one process, --repeat fresh interpreters: each stage's median,
    paired with the paper's tool when it is at hand."""
    import json
    import pickle
    import statistics
    import subprocess

    tool = paper_tool_sources(args.paper_tool)
    runs, tool_runs, floors, replays, each = [], [], [], [], []
    with tempfile.TemporaryDirectory(prefix="paper-workload-") as tmp:
        finished, statements = record_workload(args.shared / "foon" / "universal", Path(tmp))
        for repeat in range(args.repeat):
            runs.append(json.loads(subprocess.run(
                [sys.executable, "-c", ONE_PROCESS, str(args.shared), ENGINE], capture_output=True, text=True, check=True
            ).stdout))
            floors.append(json.loads(subprocess.run(
                [sys.executable, "-c", FLOOR, str(finished), STORAGE_VERSION], capture_output=True, text=True, check=True
            ).stdout))
            replayed = str(Path(tmp) / f"replayed-{repeat}.duckdb")
            printed = subprocess.run(
                [sys.executable, "-c", REPLAY, str(statements), replayed, STORAGE_VERSION], capture_output=True, text=True, check=True
            ).stdout.splitlines()
            replays.append(json.loads(printed[0]))
            each.append(json.loads(printed[1]))
            if tool is not None:
                tool_runs.append(run_paper_tool(tool, args.shared / "foon" / "universal"))
        noted = pickle.loads(statements.read_bytes())
    print(ENGINE_LINE)
    for stage in runs[0]:
        times = [run[stage] for run in runs]
        print(f"{stage:<26} {statistics.median(times):6.3f} s (median of {len(times)}; {min(times):.3f}-{max(times):.3f})")
    print("DuckDB's own share (the floor): a new file holding the finished tables, in the same run")
    for stage in floors[0]:
        times = [floor[stage] for floor in floors]
        print(f"  {stage:<24} {statistics.median(times):6.3f} s (median of {len(times)}; {min(times):.3f}-{max(times):.3f})")
    counted = sum(kind in STATEMENTS for kind, *_ in noted)
    print(f"foonkb's {counted} statements alone: every one the workload ran, replayed one after another in a fresh process")
    for stage in replays[0]:
        times = [replay[stage] for replay in replays]
        print(f"  {stage:<32} {statistics.median(times):6.3f} s (median of {len(times)}; {min(times):.3f}-{max(times):.3f})")
    print(f"  the {COSTLIEST} costliest (medians), each named by its first line:")
    for seconds, stage, text in costliest_statements(noted, each):
        print(f"    {seconds:6.3f} s  {stage:<17} {text}")
    if tool is None:
        print(f"the paper's tool: not run (no copy at {args.paper_tool}; fetch github:ryanstapf/FOONSearch and pass "
              "--paper-tool); issue 28 measured it at 2.1-2.3 s here")
        return
    ratios = [paper["whole"] / run["whole process"] for run, paper in zip(runs, tool_runs)]
    budgets = [paper["whole"] / 5 - floor["whole process"] for floor, paper in zip(floors, tool_runs)]
    rest = [run["whole process"] - floor["whole process"] for run, floor in zip(runs, floors)]
    for stage, what in (("preprocess", "FOON.txt -> FOON.pkl"), ("searches", "25 goals x 4 searches"), ("whole", "both")):
        times = [paper[stage] for paper in tool_runs]
        label = f"paper's tool: {stage}"
        print(f"{label:<26} {statistics.median(times):6.3f} s (median of {len(times)}; {min(times):.3f}-{max(times):.3f}): {what}")
    print(f"{'ratio':<26} {statistics.median(ratios):6.2f}x faster than the paper's tool (median of the {len(ratios)} "
          f"pairs; {min(ratios):.2f}-{max(ratios):.2f}); target at least 5x. Issue 28 measured the tool at 2.1-2.3 s: "
          "5x that is about 0.45 s")
    print(f"{'5x leaves, past the floor':<26} {statistics.median(budgets):6.3f} s (the tool's fifth less the floor, median of the "
          f"pairs) for parsing, normalising, the rules, the choices and 75 trees with their replays; foonkb spends "
          f"{statistics.median(rest):.3f} s on them")
    fifths = [paper["whole"] / 5 for paper in tool_runs]
    alone = [replay["whole process"] for replay in replays]
    fifth, sql_alone = statistics.median(fifths), statistics.median(alone)
    verdict = (
        "so even with no Python of foonkb's at all the target is missed: only less work in DuckDB reaches it"
        if sql_alone > fifth else "so the SQL as written leaves room for the target: the rest is foonkb's Python"
    )
    print(f"{'5x, and the SQL alone':<26} {fifth:6.3f} s is a fifth of the tool's time (median of the pairs); foonkb's "
          f"statements alone take {sql_alone:.3f} s ({sql_alone / fifth:.2f} times that), foonkb {statistics.median(r['whole process'] for r in runs):.3f} s: {verdict}")


def main() -> None:
    parser = command_arguments(__doc__, 5)
    parser.add_argument("--one-process", action="store_true", help="the workload through the API in one process (issue 28)")
    parser.add_argument("--paper-tool", type=Path, default=DEFAULT_PAPER_TOOL,
                        help="the paper's tool (ryanstapf/FOONSearch): a checkout or a fetched git directory")
    args = parser.parse_args()
    compile_bytecode()
    if args.one_process:
        one_process(args)
        return
    startup = median_wall([str(FOONKB), "--help"], args.repeat)
    with tempfile.TemporaryDirectory() as tmp:
        db, plans = Path(tmp) / "universal.duckdb", Path(tmp) / "plans"
        commands = {
            "load": [str(FOONKB), "load", str(args.shared / "foon" / "universal"), "--db", str(db)],
            "derive": [str(FOONKB), "derive", "--db", str(db), "--engine", ENGINE],
        }
        for strategy in ("idfs", "h1", "h2"):
            commands[f"plan --all -s {strategy}"] = [
                str(FOONKB), "plan", "--all", "--db", str(db), "-s", strategy, "-o", str(plans)
            ]
        total = 0.0
        print(ENGINE_LINE)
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
