"""A user's own Datalog over the knowledge base: `datalog --db`, `derive --rules`, `kb.datalog`.

Inputs come from the knowledge base's tables (matched by name, else by position, types checked at
the declaration's line); outputs go back as tables, replacing only what an earlier `datalog --db`
made, marked stale by a later load or derive. docs/datalog.md's five questions give the same rows as
their SQL twins, on both engines.
"""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import duckdb
import pytest
from conftest import DATA, ENGINES, REPO, VECTORS

QUESTIONS = REPO / "rules" / "questions"
TWINS = REPO / "queries" / "questions"
MOTION_PERCENT = (
    "create view motion_percent as select motion, round(success_rate * 100)::integer as percent "
    "from motions where success_rate is not null"
)

NAMED = """
// goals by label, read from the goals and objects tables by column name
.decl goals(object_id:number)
.input goals
.decl objects(object_id:number, label:symbol)
.input objects
.decl goal_label(goal:number, label:symbol)
goal_label(g, l) :- goals(g), objects(g, l).
.output goal_label
"""


@pytest.fixture
def kb(sample_derived_db, tmp_path) -> Path:
    """A private copy of the derived sample knowledge base."""
    path = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, path)
    return path


def rows(db: Path, query: str) -> list[tuple]:
    con = duckdb.connect(str(db), read_only=True)
    try:
        return con.execute(query).fetchall()
    finally:
        con.close()


def expected_goal_labels(db: Path) -> list[tuple]:
    return rows(db, "select g.object_id, o.label from goals g join objects o using (object_id) order by all")


def program(tmp_path: Path, text: str, name: str = "p.dl") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("engine", ENGINES)
def test_outputs_are_stored_as_tables_with_the_declared_names_and_recorded(run, kb, tmp_path, engine):
    result = run("datalog", program(tmp_path, NAMED), "--db", kb, "--engine", engine)
    assert result.exit_code == 0, result.output
    expected = expected_goal_labels(kb)
    assert expected and rows(kb, "select goal, label from goal_label order by all") == expected
    assert f"  goal_label           {len(expected)}\n" in result.output
    assert rows(kb, "select relation, \"rows\", engine, stale from datalog_outputs") == [("goal_label", len(expected), engine, False)]
    # Run again: the table it made is replaced, not refused, and listed once.
    assert run("datalog", tmp_path / "p.dl", "--db", kb, "--engine", engine).exit_code == 0
    assert rows(kb, "select count(*) from datalog_outputs") == [(1,)]


def test_columns_are_matched_by_position_when_the_names_differ(run, kb, tmp_path):
    text = NAMED.replace("goals(object_id:number)", "goal(g:number)").replace(".input goals", ".input goal")
    text = text.replace("goals(g), objects(g, l).", "goal(g), objects(g, l, _, _, _).")
    text = text.replace("objects(object_id:number, label:symbol)", "objects(o:number, l:symbol, c:symbol, tool:number, f:number)")
    result = run("datalog", program(tmp_path, text), "--db", kb)
    # objects has five columns, but is_bare_tool and in_foon are BOOLEAN: refused at the declaration.
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'p.dl'}:5: objects.tool is declared number"), result.output
    assert "column is_bare_tool is BOOLEAN" in result.output
    text = text.replace("objects(o:number, l:symbol, c:symbol, tool:number, f:number)", "object(o:number, l:symbol, c:symbol)")
    text = text.replace(".input objects", ".input object").replace("objects(g, l, _, _, _).", "object(g, l, _).")
    result = run("datalog", program(tmp_path, text), "--db", kb)  # the rules' base relations `goal`, `object`
    assert result.exit_code == 0, result.output
    assert rows(kb, "select * from goal_label order by all") == expected_goal_labels(kb)


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        (".decl nosuch(x:number)\n.input nosuch\n.output nosuch\n", 2, ".input nosuch: the knowledge base has no table or view named nosuch"),
        (".decl objects(object_id:symbol)\n.input objects\n.output objects_out\n.decl objects_out(x:symbol)\nobjects_out(x) :- objects(x).\n",
         1, "objects.object_id is declared symbol, which reads a VARCHAR column, but table objects's column object_id is INTEGER"),
        (".decl objects(a:number, b:number)\n.input objects\n.decl x(a:number)\nx(a) :- objects(a, _).\n.output x\n",
         1, "objects has 2 attribute(s) (a, b), but table objects has 5 column(s)"),
        (".decl units(u:number)\nunits(1).\n.output units\n", 3, ".output units: units is foonkb's own table"),
        (".decl reachable(u:number)\nreachable(1).\n.output reachable\n", 3, ".output reachable: reachable is foonkb's own table"),
        (".decl datalog_outputs(u:number)\ndatalog_outputs(1).\n.output datalog_outputs\n", 3, "datalog_outputs is foonkb's own table"),
    ],
)
def test_refused_at_the_line_and_nothing_written(run, kb, tmp_path, text, line, words):
    before = hashlib.sha256(kb.read_bytes()).hexdigest()
    result = run("datalog", program(tmp_path, text), "--db", kb)
    assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
    assert result.output.startswith(f"foonkb: {tmp_path / 'p.dl'}:{line}: ") and words in result.output, result.output
    assert hashlib.sha256(kb.read_bytes()).hexdigest() == before


def test_a_users_own_table_or_view_is_never_replaced(run, kb, tmp_path):
    assert run("sql", "--write", "create table mine(a integer); insert into mine values (7); create view my_view as select 1 as a",
               "--db", kb).exit_code == 0
    for name in ("mine", "my_view", "MINE"):
        result = run("datalog", program(tmp_path, f".decl {name}(a:number)\n{name}(1).\n.output {name}\n"), "--db", kb)
        assert result.exit_code == 1, result.output
        assert "that datalog --db did not make; it is left alone" in result.output
    assert rows(kb, "select * from mine") == [(7,)]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_print_writes_nothing_and_formats(run, kb, tmp_path):
    before = hashlib.sha256(kb.read_bytes()).hexdigest()
    path = program(tmp_path, NAMED)
    expected = expected_goal_labels(kb)
    table = run("datalog", path, "--db", kb, "--print")
    assert table.exit_code == 0 and table.output.startswith(f"goal_label ({len(expected)} rows)\n| goal | label")
    csv = run("datalog", path, "--db", kb, "--print", "--format", "csv")
    assert csv.output.splitlines() == ["goal,label"] + [f"{g},{label}" for g, label in expected]
    printed = json.loads(run("datalog", path, "--db", kb, "--print", "--format", "json").output)
    assert printed == {"goal_label": [{"goal": g, "label": label} for g, label in expected]}
    assert hashlib.sha256(kb.read_bytes()).hexdigest() == before
    assert "datalog_outputs" not in {r for (r,) in rows(kb, "select table_name from information_schema.tables")}
    two = NAMED + ".decl other(g:number)\nother(g) :- goals(g).\n.output other\n"
    refused = run("datalog", program(tmp_path, two, "two.dl"), "--db", kb, "--print", "--format", "csv")
    assert refused.exit_code == 1 and "--format csv prints one relation and the program outputs 2" in refused.output


def test_options_for_files_are_refused_with_db(run, kb, tmp_path):
    path = program(tmp_path, NAMED)
    assert run("datalog", path, "--db", kb, "-F", tmp_path).exit_code == 2
    assert run("datalog", path, "--print").exit_code == 2  # --print needs --db


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_load_and_derive_mark_the_outputs_stale(run, kb, tmp_path):
    assert run("datalog", program(tmp_path, NAMED), "--db", kb).exit_code == 0
    assert rows(kb, "select stale from datalog_outputs") == [(False,)]
    assert run("derive", "--db", kb).exit_code == 0
    assert rows(kb, "select stale from datalog_outputs") == [(True,)]
    assert run("datalog", tmp_path / "p.dl", "--db", kb).exit_code == 0
    assert rows(kb, "select stale from datalog_outputs") == [(False,)]
    assert run("load", DATA, "--db", kb).exit_code == 0
    # The load replaced foonkb's tables and kept the user's result, marked stale.
    assert rows(kb, "select relation, stale from datalog_outputs") == [("goal_label", True)]
    assert rows(kb, "select count(*) from goal_label") == [(len(expected_goal_labels(kb)),)]


RULES = """
.decl reachable(object:number)
.input reachable
.decl goal(object:number)
.input goal
.decl reachable_goal(object:number)
reachable_goal(g) :- goal(g), reachable(g).
.output reachable_goal
"""


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_derive_rules_are_stored_with_the_derived_tables(run, kb, tmp_path):
    folder = tmp_path / "mine"
    folder.mkdir()
    program(folder, RULES, "a.dl")
    # A second file reads what the first stored.
    program(folder, ".decl reachable_goal(o:number)\n.input reachable_goal\n.decl n(k:number)\n"
            "n(k) :- k = count : { reachable_goal(_) }.\n.output n\n", "b.dl")
    result = run("derive", "--db", kb, "--rules", folder)
    assert result.exit_code == 0, result.output
    expected = rows(kb, "select object_id from reachable where object_id in (select object_id from goals) order by 1")
    assert expected and rows(kb, "select * from reachable_goal order by 1") == expected
    assert rows(kb, "select * from n") == [(len(expected),)]
    listed = {r for (r,) in rows(kb, "select relation from derivation")}
    assert {"reachable", "reachable_goal", "n"} <= listed
    # A derive without them drops what the earlier --rules stored (it is no longer derived).
    assert run("derive", "--db", kb).exit_code == 0
    tables = {r for (r,) in rows(kb, "select table_name from information_schema.tables")}
    assert "reachable_goal" not in tables and "n" not in tables and "reachable" in tables
    # With them again, then a load: they go with the derivation they belong to.
    assert run("derive", "--db", kb, "--rules", folder / "a.dl").exit_code == 0
    assert run("load", DATA, "--db", kb).exit_code == 0
    assert "reachable_goal" not in {r for (r,) in rows(kb, "select table_name from information_schema.tables")}


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_derive_rules_may_not_replace_a_derived_or_users_table(run, kb, tmp_path):
    before = rows(kb, "select count(*) from reachable")
    for name in ("reachable", "sidecars", "required_input"):  # a rule's output, a base table, a choice table
        bad = program(tmp_path, f".decl {name}(o:number)\n{name}(1).\n.output {name}\n")
        result = run("derive", "--db", kb, "--rules", bad)
        assert result.exit_code == 1 and result.output.endswith(
            f"{bad}:3: .output {name}: derive stores a table of that name itself; name the relation otherwise\n"
        )
    assert run("sql", "--write", "create table mine(a integer)", "--db", kb).exit_code == 0
    mine = program(tmp_path, ".decl mine(o:number)\nmine(1).\n.output mine\n", "mine.dl")
    result = run("derive", "--db", kb, "--rules", mine)
    assert result.exit_code == 1 and "a table or view mine that derive did not store" in result.output
    assert rows(kb, "select count(*) from reachable") == before


def test_the_api_returns_relations_and_takes_inputs(kb, tmp_path):
    import foonkb

    expected = expected_goal_labels(kb)
    knowledge = foonkb.connect(kb)
    try:
        result = knowledge.datalog(program(tmp_path, NAMED))
        assert sorted(result["goal_label"].fetchall()) == expected
        assert result["goal_label"].columns == ["goal", "label"]
        (first, label), *_ = expected
        text = NAMED.replace("// goals by label", "// one goal given")
        assert knowledge.datalog(text, goals=[(first,)])["goal_label"].fetchall() == [(first, label)]
        given = knowledge.sql(f"select {first} as object_id")
        assert knowledge.datalog(text, goals=given)["goal_label"].fetchall() == [(first, label)]
        with pytest.raises(foonkb.FoonkbError, match="declares no relation 'nope'"):
            knowledge.datalog(text, nope=[(1,)])
        # An earlier result is not changed by a later run of the same relation.
        assert sorted(result["goal_label"].fetchall()) == expected
        knowledge.datalog(text, store=True)
        assert knowledge.sql("select count(*) from goal_label").fetchall() == [(len(expected),)]
    finally:
        knowledge.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_soufflés_recorded_outputs_read_back_through_duckdb():
    """What a real Soufflé wrote (symbols with spaces, commas, empty symbols) reads back, through
    DuckDB's CSV reader, to exactly what the embedded engine computes."""
    from foonkb.datalog import Evaluator, compile_file
    from foonkb.datalog.facts_io import read_fact_rows

    for case in ("symbols", "tc", "agg"):
        folder = VECTORS / case
        checked = compile_file(folder / "program.dl")
        evaluator = Evaluator(checked)
        evaluator.load_fact_dir(folder)
        evaluator.run()
        for directive in checked.program.io("output"):
            recorded = read_fact_rows(folder / "expected" / f"{directive.relation}.csv", checked.column_types[directive.relation])
            assert sorted(recorded) == evaluator.rows(directive.relation), (case, directive.relation)


# ---- docs/datalog.md's five questions, on the universal FOON -----------------------------------


@pytest.fixture(scope="module")
def questions_db(universal_derived_db, tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("questions") / "universal.duckdb"
    shutil.copy(universal_derived_db, path)
    con = duckdb.connect(str(path))
    con.execute(MOTION_PERCENT)
    con.close()
    return path


QUESTION_ROWS = {"needs_knife": 14, "unused_kitchen": 189, "shared_subtrees": 300, "unreliable_only": 946, "feeds_closure": 4_343_969}


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("question", sorted(QUESTION_ROWS))
def test_each_question_gives_the_rows_of_its_sql_twin(run, questions_db, question, engine, tmp_path):
    db = tmp_path / "q.duckdb"
    shutil.copy(questions_db, db)
    result = run("datalog", QUESTIONS / f"{question}.dl", "--db", db, "--engine", engine)
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(db), read_only=True)
    try:
        twin = (TWINS / f"{question}.sql").read_text()
        body = "\n".join(line for line in twin.splitlines() if not line.startswith("--")).strip().rstrip(";")
        output = question if question != "shared_subtrees" else "shared_subtree"
        stored = con.execute(f"select count(*) from {output}").fetchall()[0][0]
        assert stored == QUESTION_ROWS[question]
        differ = con.execute(
            f"select count(*) from ((select * from {output} except all ({body})) union all (({body}) except all select * from {output}))"
        ).fetchall()[0][0]
        assert differ == 0
    finally:
        con.close()


# ---- big programs ----------------------------------------------------------------------------------


def wide_programs(tmp_path: Path) -> dict[str, Path]:
    """A rule of 1,000 body atoms two ways: a chain through 1,000 relations, and one relation
    1,000 times over one variable (every atom joined with every other: DuckDB's join-order search
    took all 24 GB of memory on it)."""
    chain = [f".decl e{i}(x:number, y:number)\ne{i}({i}, {i + 1})." for i in range(1000)]
    chain += [".decl r(a:number, b:number)", "r(x0, x1000) :- " + ", ".join(f"e{i}(x{i}, x{i + 1})" for i in range(1000)) + ".", ".output r"]
    same = [".decl e(x:number)", "e(1).", "e(2).", ".decl r(x:number)", "r(x) :- " + ", ".join(["e(x)"] * 1000) + ", x > 1.", ".output r"]
    paths = {"chain": tmp_path / "chain.dl", "same": tmp_path / "same.dl"}
    paths["chain"].write_text("\n".join(chain) + "\n")
    paths["same"].write_text("\n".join(same) + "\n")
    return paths


@pytest.mark.slow  # 1,000 relations, and the same on Soufflé
@pytest.mark.parametrize("engine", ENGINES)
def test_rules_of_a_thousand_body_atoms_evaluate(run, tmp_path, engine):
    expected = {"chain": "0\t1000\n", "same": "2\n"}
    for name, path in wide_programs(tmp_path).items():
        result = run("datalog", path, "-F", tmp_path, "-D", tmp_path / name, "--engine", engine)
        assert result.exit_code == 0, result.output
        assert (tmp_path / name / "r.csv").read_text() == expected[name]


def test_wide_rules_become_chains_of_at_most_sixteen_atoms(tmp_path):
    from foonkb.datalog import compile_file
    from foonkb.datalog.wide import ATOMS_PER_STEP, split_wide_rules

    checked = split_wide_rules(compile_file(wide_programs(tmp_path)["same"]))
    widest = max(sum(isinstance(l, type(rule.heads[0])) for l in rule.body) for rule in checked.program.rules)
    assert widest == ATOMS_PER_STEP + 1  # a step: the previous step's relation and 16 atoms
    steps = [r for r in checked.column_types if r.startswith("_wide")]
    assert len(steps) == -(-1000 // ATOMS_PER_STEP)
    # Each step carries only the variables still needed: here x alone.
    assert {len(checked.column_types[s]) for s in steps} == {1}


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_memory_limit_is_obeyed_and_reported_in_one_line(run, tmp_path):
    (tmp_path / "n.facts").write_text("".join(f"{i}\n" for i in range(3000)))
    (tmp_path / "cross.dl").write_text(
        ".decl n(x:number)\n.input n\n.decl p(x:number, y:number)\np(x, y) :- n(x), n(y).\n.output p\n"
    )
    result = run("datalog", tmp_path / "cross.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb", "--memory-limit", "20MB")
    assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
    assert result.output.startswith(f"foonkb: {tmp_path / 'cross.dl'}:4: evaluating {{p}} failed in DuckDB: Out of Memory Error")
    assert result.output.endswith("(raise --memory-limit, or give DuckDB more memory)\n")
    assert not (tmp_path / "out").exists()
    assert run("datalog", tmp_path / "cross.dl", "-F", tmp_path, "-D", tmp_path / "out", "--engine", "duckdb").exit_code == 0
    assert (tmp_path / "out" / "p.csv").read_text().count("\n") == 9_000_000
