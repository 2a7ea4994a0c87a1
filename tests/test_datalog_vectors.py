"""Soufflé conformance: every case of ../shared/datalog-vectors on each engine.

Outputs must equal Soufflé 2.5's as sets of rows; rejected programs must be rejected with an error
naming the same relation or variable and the same line.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from conftest import VECTORS

from foonkb.datalog import DatalogError, Evaluator, compile_file, run, souffle_path

CASES = sorted(p.name for p in VECTORS.glob("*/") if (p / "program.dl").is_file()) if VECTORS.is_dir() else []


def rows(path: Path) -> set[str]:
    return {line for line in path.read_text(encoding="utf-8").split("\n") if line}


def expected_problem(case: Path) -> tuple[str, int]:
    """The name Soufflé's message is about, and its line."""
    text = (case / "expected" / "error.txt").read_text()
    first = text.splitlines()[0]
    name = re.search(r"relation\(?s?\)? \{?(\w+)|variable (\w+)|relation (\w+)", first)
    assert name, first
    lines = [int(n) for n in re.findall(r"at line (\d+)", text)]
    return next(g for g in name.groups() if g), lines[-1]


def check_case(name: str, out: Path, engine: str) -> None:
    case = VECTORS / name
    code = int((case / "expected" / "exit_code.txt").read_text())
    if code != 0:
        with pytest.raises(DatalogError) as caught:
            run(case / "program.dl", case, out, engine=engine)
        subject, line = expected_problem(case)
        message = str(caught.value)
        assert subject in message and f":{line}:" in message, message
        return
    run(case / "program.dl", case, out, engine=engine)
    expected = sorted((case / "expected").glob("*.csv"))
    assert expected
    for csv in expected:
        assert rows(out / csv.name) == rows(csv), csv.name


@pytest.mark.parametrize("name", CASES)
def test_vector_on_embedded_engine(name, tmp_path):
    check_case(name, tmp_path, "duckdb")


@pytest.mark.parametrize("recursive_query", [True, False], ids=["one-query", "statement-loop"])
@pytest.mark.parametrize("name", CASES)
def test_vector_on_both_embedded_strategies(name, recursive_query, tmp_path):
    """The embedded engine's two ways to run a recursive stratum give Soufflé's answer."""
    case = VECTORS / name
    if int((case / "expected" / "exit_code.txt").read_text()) != 0:
        pytest.skip("a rejected program: rejected before evaluation, the same either way")
    evaluator = Evaluator(compile_file(case / "program.dl"), recursive_query=recursive_query)
    evaluator.load_fact_dir(case)
    evaluator.run()
    evaluator.write_outputs(tmp_path)
    for csv in sorted((case / "expected").glob("*.csv")):
        assert rows(tmp_path / csv.name) == rows(csv), csv.name


@pytest.mark.skipif(souffle_path() is None, reason="the souffle binary is not installed here (not on PATH, FOONKB_SOUFFLE unset)")
@pytest.mark.parametrize("name", CASES)
def test_vector_on_souffle(name, tmp_path):
    check_case(name, tmp_path, "souffle")


def test_vectors_are_there():
    assert len(CASES) == 15, f"expected the 15 shared vectors, found {CASES}"
