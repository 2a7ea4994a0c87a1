"""What the embedded engine refuses: syntax it does not know, unsupported constructs, bad facts."""

from __future__ import annotations

import pytest
from conftest import ENGINES

from foonkb.datalog import DatalogError, check_program, parse_program, run

DECLS = ".decl e(x:number, y:number)\n.decl p(x:number)\n"


@pytest.mark.parametrize(
    "source,line,words",
    [
        (DECLS + "p(x) :- e(x, _)\n.output p\n", 4, "syntax error"),
        (DECLS + "p(x) :- q(x).\n", 3, "undefined relation q"),
        (DECLS + "p(x) :- e(x, y), x = mean y : { e(y, _) }.\n", 3, "aggregate mean is not supported"),
        (DECLS + "p(x) :- e(x, y), y = foo(x).\n", 3, "unsupported functor foo"),
        (DECLS + "p(x) :- e(y, _), !e(x, y).\n", 3, "ungrounded variable x"),
        (DECLS + "p(x) :- e(y, _), x > y.\n", 3, "ungrounded variable x"),
        (DECLS + "p(x) :- e(x, _), n = count : { e(y, _), y < z }, n > 0.\n", 3, "ungrounded variable z"),
        (DECLS + "p(_) :- e(_, _).\n", 3, "underscore in the head"),
        (".decl f(x:float)\n", 1, "type float is not supported"),
        (DECLS + "p(x) :- e(x, _); e(_, x).\n", 3, "syntax error"),
        (DECLS + ".decl p(z:number)\n", 3, "declared twice"),
        (DECLS + "p(x) :- e(x, _), x = count : { p(_) }.\n", 3, "unable to stratify"),
    ],
)
def test_rejected_with_line(source, line, words):
    with pytest.raises(DatalogError) as caught:
        check_program(parse_program(source, "prog.dl"))
    assert str(caught.value).startswith(f"prog.dl:{line}: ") and words in str(caught.value)


def test_plan_hints_are_accepted_and_ignored(tmp_path):
    program = tmp_path / "p.dl"
    program.write_text(
        ".decl e(x:number, y:number)\n.input e\n.decl t(x:number, y:number)\n"
        "t(x, y) :- e(x, y).\nt(x, z) :- t(x, y), e(y, z).\n.plan 1:(2,1)\n.output t\n"
    )
    (tmp_path / "e.facts").write_text("1\t2\n2\t3\n")
    run(program, tmp_path, tmp_path / "out", engine="duckdb")
    assert set((tmp_path / "out" / "t.csv").read_text().split("\n")) - {""} == {"1\t2", "2\t3", "1\t3"}


def test_bad_fact_file_names_file_and_line(tmp_path):
    program = tmp_path / "p.dl"
    program.write_text(".decl e(x:number)\n.input e\n.output e\n")
    (tmp_path / "e.facts").write_text("1\ntwo\n")
    with pytest.raises(DatalogError, match=r"e.facts:2: 'two' is not a number"):
        run(program, tmp_path, tmp_path / "out", engine="duckdb")


def test_missing_fact_file(tmp_path):
    program = tmp_path / "p.dl"
    program.write_text(".decl e(x:number)\n.input e\n.output e\n")
    with pytest.raises(DatalogError, match="e.facts: cannot open fact file"):
        run(program, tmp_path, tmp_path / "out", engine="duckdb")


def test_souffle_engine_without_binary_says_so(tmp_path, monkeypatch):
    monkeypatch.setenv("FOONKB_SOUFFLE", str(tmp_path / "no-such-souffle"))
    program = tmp_path / "p.dl"
    program.write_text(".decl e(x:number)\n.output e\n")
    with pytest.raises(DatalogError, match="souffle binary is not installed") as caught:
        run(program, tmp_path, tmp_path / "out", engine="souffle")
    assert str(caught.value).startswith("--engine souffle: ")  # about the option, not the program
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("engine", ENGINES)
def test_cli_datalog_reports_errors_in_one_line(tmp_path, run, engine):
    program = tmp_path / "p.dl"
    program.write_text(".decl a(x:number)\n.input a\n.decl b(x:number, y:number)\nb(x, y) :- a(x).\n")
    result = run("datalog", program, "-F", tmp_path, "-D", tmp_path / "out", "--engine", engine)
    assert result.exit_code == 1 and result.stderr.count("\n") == 1
    # Each engine words it its own way (Soufflé: "Ungrounded variable y"); both name the file and line.
    assert result.stderr.lower().strip() == f"foonkb: {program}:4: ungrounded variable y".lower()
    assert not (tmp_path / "out").exists()
