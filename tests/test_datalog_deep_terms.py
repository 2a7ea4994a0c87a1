"""Deeply nested Datalog expressions parse and run, or are one line (issue 45, 6).

A sum of 500 terms, or 500 nested minus signs, is a syntax tree 500 deep, which lark's recursive
Transformer could not walk: a RecursionError traceback from `foonkb datalog` and `kb.datalog`.
The parser's transformer is lark's non-recursive one; past MAX_NESTING levels (where the later
stages, which walk expressions recursively, would exhaust the stack) the rule is refused at its line."""

from __future__ import annotations

import pytest

import foonkb
from foonkb.datalog import DatalogError, check_program, parse_program
from foonkb.datalog.parser import MAX_NESTING

HEAD = ".decl a(x:number)\n.output a\n"


def sum_of(terms: int) -> str:
    return HEAD + "a(" + "+".join(["1"] * terms) + ").\n"


def minus_signs(count: int) -> str:
    # on a constant (folded as it is read) and on a variable (a chain of negations)
    return HEAD + ".decl b(x:number)\nb(3).\na(" + "-" * count + "1).\na(y) :- b(x), y = " + "-" * count + "x.\n"


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_cli_runs_a_sum_of_500_terms_and_500_minus_signs(run, tmp_path):
    for name, text, rows in (("sum", sum_of(500), ["500"]), ("even", minus_signs(500), ["1", "3"]), ("odd", minus_signs(501), ["-1", "-3"])):
        program = tmp_path / f"{name}.dl"
        program.write_text(text)
        out = tmp_path / name
        result = run("datalog", program, "-D", out, "--engine", "duckdb")
        assert result.exit_code == 0, result.output
        assert sorted((out / "a.csv").read_text().split()) == sorted(rows)


def test_kb_datalog_runs_them_too(sample_db):
    with foonkb.connect(sample_db, read_only=True) as kb:
        assert kb.datalog(sum_of(500))["a"].fetchall() == [(500,)]
        assert sorted(kb.datalog(minus_signs(500))["a"].fetchall()) == [(1,), (3,)]


def test_parentheses_nested_500_deep_parse():
    program = parse_program(HEAD + "a(" + "(" * 500 + "1" + ")" * 500 + ").\n", "p.dl")
    check_program(program)
    assert len(program.rules) == 1


RIGHT_NESTED = HEAD + ".decl b(x:number)\nb(3).\na(y) :- b(x), y = " + "x-(" * 2_000 + "x" + ")" * 2_000 + ".\n"


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(("text", "levels"), [(sum_of(2_000), 2_001), (RIGHT_NESTED, 2_002)])
def test_deeper_than_the_limit_is_one_line_at_the_rule(run, tmp_path, text, levels):
    program = tmp_path / "deep.dl"
    program.write_text(text)
    line = text.count("\n")  # the rule is the last line
    result = run("datalog", program, "-D", tmp_path / "out", "--engine", "duckdb")
    assert result.exit_code == 1
    assert result.output == (
        f"foonkb: {program}:{line}: an expression nested {levels} levels deep (at most {MAX_NESTING}): "
        "compute it in steps, over several rules\n"
    )
    with pytest.raises(DatalogError, match=f"^<program>:{line}: an expression nested {levels} levels deep"):
        parse_program(text)


def test_just_under_the_limit_is_duckdbs_one_line_not_a_traceback(run, tmp_path):
    program = tmp_path / "deep.dl"
    program.write_text(sum_of(MAX_NESTING - 2))
    result = run("datalog", program, "-D", tmp_path / "out", "--engine", "duckdb")
    assert result.exit_code == 1
    assert result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {program}:3: ") and "Max expression depth" in result.output


def test_after_duckdbs_refusal_the_notebooks_connection_still_works(sample_db):
    """The failed evaluation's transaction is rolled back: before, every later call on the
    connection failed with "Current transaction is aborted"."""
    with foonkb.connect(sample_db, read_only=True) as kb:
        with pytest.raises(DatalogError, match="^<program>:3: evaluating {a} failed in DuckDB: Parser Error: Max expression depth"):
            kb.datalog(sum_of(501))
        assert kb.datalog(sum_of(3))["a"].fetchall() == [(3,)]
        assert kb.sql("select count(*) from units").fetchall() == [(20,)]
