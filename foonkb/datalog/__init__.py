"""An embedded Soufflé: run Datalog programs in DuckDB, or on the real ``souffle`` binary.

A library of its own (it runs any program of its Soufflé subset, not only foonkb's rules), in
named stages:

* :mod:`.parser` — source text → syntax tree (``souffle.lark`` grammar);
* :mod:`.compiled` — parsed and checked programs kept between processes;
* :mod:`.check` — declarations, arities, groundedness, stratification;
* :mod:`.sql` — a rule body → a DuckDB ``SELECT``;
* :mod:`.evaluate` — semi-naive fixpoint, stratum by stratum;
* :mod:`.souffle_binary` — the real binary, same files in and out.

``run(program, fact_dir, out_dir, engine="auto")`` is what ``foonkb datalog`` calls.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import TYPE_CHECKING, Any

import duckdb

from .compiled import compile_file
from .errors import DatalogError
from .souffle_binary import NO_SOUFFLE, run_souffle, souffle_path

if TYPE_CHECKING:
    from .check import CheckedProgram, check_program
    from .evaluate import Evaluator
    from .parser import parse_file, parse_program

ENGINES = ("auto", "souffle", "duckdb")

# Imported when first asked for: a derive whose compiled rules are cached (:mod:`.compiled`) never
# loads the parser and lark (0.04 s), and nothing here loads the evaluator before it runs.
_LAZY = {
    "CheckedProgram": "check",
    "check_program": "check",
    "Evaluator": "evaluate",
    "parse_file": "parser",
    "parse_program": "parser",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def output_files(checked: CheckedProgram) -> list[str]:
    """The files the program's ``.output`` directives write, relative to the output folder."""
    return [
        str(d.options.get("filename", f"{d.relation}.csv"))
        for d in checked.program.io("output")
        if str(d.options.get("IO", "file")) == "file"
    ]


def choose_engine(engine: str) -> str:
    """``auto`` is ``souffle`` when the binary is present, else ``duckdb``."""
    if engine not in ENGINES:
        raise DatalogError("--engine", None, f"unknown engine {engine!r} (choose from {', '.join(ENGINES)})")
    if engine == "auto":
        return "souffle" if souffle_path() else "duckdb"
    if engine == "souffle" and souffle_path() is None:
        raise DatalogError("--engine souffle", None, NO_SOUFFLE)
    return engine


def run(
    program: str | Path,
    fact_dir: str | Path,
    out_dir: str | Path,
    engine: str = "auto",
    jobs: int = 1,
    compiled: bool = False,
    time_limit: float | None = None,
    con: duckdb.DuckDBPyConnection | None = None,
) -> str:
    """Run ``program`` like ``souffle -F fact_dir -D out_dir``; returns the engine used.

    ``time_limit``: seconds before the embedded engine stops a program that does not terminate;
    ``con``: the DuckDB connection it evaluates in (default: a new in-memory one).
    """
    used = choose_engine(engine)
    if used == "souffle":
        try:
            outputs: list[str] | None = output_files(compile_file(program))
        except DatalogError:
            outputs = None  # beyond the embedded engine's subset: Soufflé alone judges it
        run_souffle(Path(program), Path(fact_dir), Path(out_dir), jobs, compiled, time_limit, outputs)
        return used
    # The statement loop (see foonkb.derive.kb_datalog.evaluate): outputs may dwarf the inputs.
    from .evaluate import Evaluator

    evaluator = Evaluator(compile_file(program), recursive_query=False, con=con, time_limit=time_limit)
    evaluator.load_fact_dir(fact_dir)
    evaluator.run()
    evaluator.write_outputs(out_dir)
    return used


__all__ = [
    "ENGINES",
    "CheckedProgram",
    "DatalogError",
    "Evaluator",
    "check_program",
    "choose_engine",
    "compile_file",
    "output_files",
    "parse_file",
    "parse_program",
    "run",
    "souffle_path",
]
