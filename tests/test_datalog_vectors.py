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
REJECTED = [c for c in CASES if int((VECTORS / c / "expected" / "exit_code.txt").read_text()) != 0]
ACCEPTED = [c for c in CASES if c not in REJECTED]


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
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_vector_on_embedded_engine(name, tmp_path):
    check_case(name, tmp_path, "duckdb")


@pytest.mark.parametrize("recursive_query", [True, False], ids=["one-query", "statement-loop"])
@pytest.mark.parametrize("name", ACCEPTED)
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_vector_on_both_embedded_strategies(name, recursive_query, tmp_path):
    """The embedded engine's two ways to run a recursive stratum give Soufflé's answer (rejected
    programs are rejected before evaluation, the same either way: test_vector_on_embedded_engine)."""
    case = VECTORS / name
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
    assert REJECTED == ["err_arity", "err_unbound", "err_unstratified"]


# What a real Soufflé 2.5 printed for each rejected program, read as foonkb reports it (no binary
# needed: the recordings are Soufflé's own text).
SOUFFLE_MESSAGES = {
    "err_arity": "program.dl:5: Mismatching arity of relation edge (expected 2, got 3)",
    "err_unbound": "program.dl:5: Ungrounded variable y",
    "err_unstratified": "program.dl:5: Unable to stratify relation(s) {win}: Relation win (line 4) has cyclic negation (line 5)",
}


@pytest.mark.parametrize("name", REJECTED)
def test_souffles_recorded_errors_read_as_file_line_message(name):
    from foonkb.datalog.souffle_binary import souffle_error

    text = (VECTORS / name / "expected" / "error.txt").read_text()
    error = souffle_error(text, Path("program.dl"))
    assert str(error) == SOUFFLE_MESSAGES[name]
    subject, line = expected_problem(VECTORS / name)
    assert subject in str(error) and error.line == line


def test_a_number_variable_in_a_symbol_column_is_a_type_error(tmp_path):
    """Soufflé rejects this as a type error; the embedded checker does too, with the line."""
    (tmp_path / "p.dl").write_text(".decl a(x:number)\n.decl b(y:symbol)\na(1).\nb(x) :- a(x).\n.output b\n")
    with pytest.raises(DatalogError) as caught:
        compile_file(tmp_path / "p.dl")
    assert str(caught.value) == f"{tmp_path / 'p.dl'}:4: type error: variable x is a number, but column 1 of b holds symbols"
    (tmp_path / "q.dl").write_text('.decl a(x:number)\na("one").\n')
    with pytest.raises(DatalogError, match=r"q.dl:2: type error: the value is a symbol, but column 1 of a holds numbers"):
        compile_file(tmp_path / "q.dl")
