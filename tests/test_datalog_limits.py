"""Big Datalog programs: two thousand relations evaluate, a recursive rule too wide for semi-naive
evaluation is refused at its line, a symbol its CSV cannot carry is refused, not split.

From the hostile round of issue 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import pytest

# ---- 5. big programs --------------------------------------------------------------------------------

@pytest.mark.slow  # 2,000 relations evaluated
def test_a_program_of_two_thousand_relations_evaluates(tmp_path):
    """A sum of 2,000 counts was one expression, past DuckDB's depth limit: a ParserException."""
    from foonkb.datalog import run

    lines = [".decl r0(x:number)", "r0(1)."]
    for i in range(1, 2000):
        lines += [f".decl r{i}(x:number)", f"r{i}(x) :- r{i - 1}(x)."]
    (tmp_path / "chain.dl").write_text("\n".join(lines + [".output r1999"]) + "\n")
    assert run(tmp_path / "chain.dl", tmp_path, tmp_path / "out", engine="duckdb") == "duckdb"
    assert (tmp_path / "out" / "r1999.csv").read_text() == "1\n"


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_recursive_rule_too_wide_for_semi_naive_evaluation_is_refused_at_its_line(run, tmp_path):
    """200 atoms of its own relation: 200 joins of 200 atoms a round, memory past 24 GB, no time limit."""
    body = ", ".join(["a(1)"] * 200)
    (tmp_path / "wide.dl").write_text(f".decl a(x:number)\na(1).\na(1) :- {body}.\n.output a\n")
    result = run("datalog", tmp_path / "wide.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'wide.dl'}:3: a rule with 200 atoms of its own recursive relations")
    # As wide as the engine takes, it evaluates (and the same width of other relations is no recursion).
    body = ", ".join(["a(1)"] * 64)
    (tmp_path / "wide.dl").write_text(f".decl a(x:number)\na(1).\na(1) :- {body}.\n.output a\n")
    assert run("datalog", tmp_path / "wide.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb").exit_code == 0


def test_a_symbol_its_csv_cannot_carry_is_refused_not_split(run, tmp_path):
    (tmp_path / "tab.dl").write_text('.decl s(x:symbol)\ns("a\\tb").\n.output s\n')
    result = run("datalog", tmp_path / "tab.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'tab.dl'}:3: s holds the symbol 'a\\tb'")
    assert not (tmp_path / "out").exists()
