"""The Python API as a notebook uses it: one import, one connection, relations back."""

from __future__ import annotations

import duckdb
import pytest
from conftest import DATA, ENGINES, FOON, need_shared


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_notebook_session_on_the_universal_foon(tmp_path):
    need_shared()
    import foonkb

    kb = foonkb.connect(tmp_path / "universal.duckdb")
    loaded = kb.load(FOON / "universal")
    assert loaded.units == 2376
    derived = kb.derive(engine="duckdb")
    assert derived.counts["reachable"] == 4191
    answer = kb.plan("greek salad", strategy="fewest-units")
    assert answer.status == "valid" and len(answer.steps) == 25 and answer.explanation == []
    steps = answer.to_relation("steps")
    assert steps.columns[:3] == ["step", "unit_id", "motion"]
    joined = kb.sql(
        "select count(*), sum(u.n_inputs) from steps s join units u using (unit_id) where u.motion = s.motion"
    ).fetchall()
    assert joined == [(25, 76)]  # every step is a unit of the FOON; 76 inputs, as fewest-inputs proves
    frame = kb.sql("select rounds, count(*) as objects from depth group by rounds order by rounds").fetchall()
    in_kitchen = kb.sql("select count(distinct object_id) from kitchen_items where in_foon").fetchall()[0][0]
    assert frame[0] == (0, in_kitchen) and sum(n for _, n in frame) == 4191
    assert kb.sql("select label from goals where label = $label", label="ice").fetchall() == [("ice",)]
    # Display in Jupyter: HTML (the summary, the interactive view, the steps); Markdown for other frontends.
    assert answer._repr_markdown_().startswith("**greek salad [fewest-units]: 25 units")
    header = next(line for line in answer._repr_markdown_().splitlines() if line.startswith("| step"))
    assert [cell.strip() for cell in header.strip("|").split("|")] == ["step", "unit", "motion", "inputs", "outputs"]
    assert answer._repr_markdown_().count("\n| ") == 2 + 25  # header, rule, one row per step
    assert kb._repr_markdown_().startswith("**foonkb knowledge base**")
    shown = answer._repr_html_()
    assert shown.startswith("<p><strong>greek salad [fewest-units]: 25 units")
    assert shown.count('<iframe class="foonkb-view" srcdoc="') == 1
    assert shown.count("</tr>") == 1 + 25  # the table: header and one row per step
    import shutil

    if shutil.which("dot"):
        assert answer.draw().lstrip().startswith(("<?xml", "<svg"))
    else:
        with pytest.raises(foonkb.FoonkbError, match="Graphviz"):
            answer.draw()
    kb.close()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_an_unreachable_goal_explains_itself(tmp_path):
    import foonkb

    with foonkb.connect(tmp_path / "sample.duckdb") as kb:
        kb.load(DATA)
        kb.derive()
        answer = kb.plan("lemonade")
        assert answer.status == "cannot be made" and answer.steps == ()
        assert answer.explanation[0].startswith("lemonade")
        assert "juicer" in "\n".join(answer.explanation)
        assert "cannot be made" in answer._repr_markdown_()
        assert "cannot be made" in answer._repr_html_() and "<iframe" not in answer._repr_html_()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_over_a_connection_the_notebook_already_holds(tmp_path):
    """derive and plan run on the notebook's own connection, which stays open and sees the tables."""
    import foonkb

    path = tmp_path / "kb.duckdb"
    foonkb.connect(path).close()  # a file foonkb creates: readable by DuckDB 1.x
    con = duckdb.connect(str(path))
    kb = foonkb.connect(con)
    kb.load(DATA)
    kb.derive()
    assert kb.plan("tea").status == "valid"
    assert con.execute("select count(*) from depth").fetchall()[0][0] > 0
    kb.close()  # not ours to close
    assert con.execute("select count(*) from units").fetchall() == [(20,)]
    con.close()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_appending_through_the_api_equals_one_load(tmp_path):
    from test_load_ownership import split_sample, tables_of

    import foonkb

    first, second = split_sample(tmp_path)
    with foonkb.connect(tmp_path / "appended.duckdb") as kb:
        kb.load(first)
        kb.load(second, append=True)
    with foonkb.connect(tmp_path / "together.duckdb") as kb:
        kb.load(first, second)
    assert tables_of(tmp_path / "appended.duckdb") == tables_of(tmp_path / "together.duckdb")


def test_errors_are_foonkb_errors(tmp_path):
    import foonkb

    with foonkb.connect(tmp_path / "kb.duckdb") as kb:
        with pytest.raises(foonkb.FoonkbError, match="not derived for planning"):
            kb.load(DATA) and kb.plan("tea")
        with pytest.raises(foonkb.FoonkbError, match="^sql: "):
            kb.sql("select * from no_such_table")
        with pytest.raises(foonkb.FoonkbError, match="give one or more"):
            kb.load()
    with pytest.raises(foonkb.FoonkbError, match="no such database"):
        foonkb.connect(tmp_path / "absent.duckdb", read_only=True)


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_change_through_the_notebooks_connection_makes_plans_ask_for_derive(tmp_path):
    import foonkb

    with foonkb.connect(tmp_path / "kb.duckdb") as kb:
        kb.load(DATA)
        kb.derive()
        assert kb.plan("tea").status == "valid"
        kb.sql("delete from kitchen_items where item_id = 0")
        with pytest.raises(foonkb.FoonkbError, match="the derived tables are stale"):
            kb.plan("tea")
        kb.derive()
        assert kb.plan("tea").status in ("valid", "cannot be made")


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_notebook_sees_one_line_per_result():
    """load, derive and plan results print as one line each, not as dataclass dumps."""
    import foonkb

    with foonkb.connect(":memory:") as kb:
        assert repr(kb.load(DATA)) == (
            "<loaded 20 units, 51 objects (50 in the units, 1 only in the kitchen, goals or dishes) from 5 file(s); 0 note(s)>"
        )
        derived = repr(kb.derive(engine="duckdb"))  # auto would be souffle where the binary is
        assert derived.startswith("<derived by duckdb in ") and "reachable 46, depth 46" in derived and "\n" not in derived
        assert repr(kb.plan("tea")) == (
            "<foonkb answer: tea [idfs]: 3 units, 39 lines, success probability 0.378; replays from the kitchen (checked)>"
        )


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_relations_become_pandas_and_polars_frames(tmp_path):
    """The notebook extra: kb.sql(...).df() and .pl() (pandas and polars; the test extra has them)."""
    pytest.importorskip("pandas", reason="pandas is not installed (pip install -e '.[notebook]')")
    pytest.importorskip("polars", reason="polars is not installed (pip install -e '.[notebook]')")
    import foonkb

    with foonkb.connect(":memory:") as kb:
        kb.load(DATA)
        kb.derive()
        query = "select motion, count(*) as n from units group by motion order by n desc, motion"
        rows = kb.sql(query).fetchall()
        frame = kb.sql(query).df()
        polar = kb.sql(query).pl()
        assert list(frame.columns) == ["motion", "n"] and [tuple(r) for r in frame.itertuples(index=False)] == rows
        assert polar.columns == ["motion", "n"] and polar.rows() == rows
        steps = kb.plan("tea").to_relation("steps").df()
        assert list(steps["motion"]) == ["fill", "boil", "pour"]


def test_goals_are_a_relation_whose_ids_plan(sample_derived_db):
    import foonkb

    kb = foonkb.connect(sample_derived_db, read_only=True)
    try:
        goals = kb.goals()
        assert goals.columns == ["goal_id", "object_id", "label", "states", "ingredients", "container", "in_foon"]
        rows = goals.fetchall()
        expected = kb.sql("select goal_id, object_id, label from goals order by goal_id").fetchall()
        assert [r[:3] for r in rows] == expected and rows
        first = rows[0]
        answer = kb.plan(first[1])
        assert answer.tree.goal.object_id == first[1] and answer.tree.goal.obj.label == first[2]
        assert list(answer.tree.goal.obj.states) == first[3]
    finally:
        kb.close()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_planner_stays_warm_while_nothing_changes_and_not_after(tmp_path):
    """Issue 28: one connection's planner, and what it read (objects, steps, the kitchen, fewest
    additions), is kept from one call to the next; a changed kitchen and a new derive make a new one."""
    import foonkb

    with foonkb.connect(tmp_path / "kb.duckdb") as kb:
        kb.load(DATA)
        kb.derive()
        first = {a.tree.goal.label: (a.status, str(a)) for a in kb.plan_many(strategy="idfs")}
        planner = kb.planner
        assert kb.planner is planner
        again = {a.tree.goal.label: (a.status, str(a)) for a in kb.plan_many(strategy="idfs")}
        assert again == first and first["lemonade"][0] == "cannot be made"
        assert kb.planner is planner
        juicer = kb.sql("select object_id from objects where label = 'juicer'").fetchall()[0][0]
        kb.sql(
            "insert into kitchen_items select max(item_id) + 1, $juicer, true, 0, 'test' from kitchen_items",
            juicer=juicer,
        )
        kb.derive()
        assert kb.planner is not planner
        assert kb.plan("lemonade").status == "valid"
        assert any(o.label == "juicer" for o in kb.planner.kitchen().objects)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_sql_after_a_load_and_derive_with_a_memory_limit(tmp_path):
    """DuckDB 2's fetchone() leaves its result open, and the next relation on the connection then
    fails ('unfinished result from execute()'): the memory limit's check did that, so kb.sql broke
    after kb.load(..., memory_limit=...)."""
    import foonkb

    with foonkb.connect(tmp_path / "kb.duckdb") as kb:
        kb.load(DATA, memory_limit="1GB")
        assert kb.sql("select count(*) from units").fetchall() == [(20,)]
        kb.derive(memory_limit="1GB")
        assert kb.sql("select count(*) from reachable").fetchall()[0][0] > 0
        kb.plan("tea")
        assert kb.sql("select count(*) from goals").fetchall() == [(5,)]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_small_load_runs_on_one_thread_and_every_stage_leaves_the_notebooks_threads(tmp_path, monkeypatch):
    """A fresh load under loader.loading.ONE_THREAD_BELOW bytes runs on one DuckDB thread (its
    small statements cost more on a pool); load, derive and an evaluation stopped at its time
    limit all leave the connection's own number of threads as they found it."""
    from foonkb.loader import loading

    import foonkb
    from foonkb.datalog import DatalogError, Evaluator, compile_file

    seen = []
    writing = loading.write_normalised

    def watched(con, *args, **kwargs):  # type: ignore[no-untyped-def]
        seen.append(con.execute("select current_setting('threads')").fetchall()[0][0])
        return writing(con, *args, **kwargs)

    monkeypatch.setattr(loading, "write_normalised", watched)
    con = duckdb.connect(str(tmp_path / "kb.duckdb"))
    con.execute("set threads = 3")
    kb = foonkb.connect(con)
    kb.load(DATA)
    assert seen == [1]
    assert con.execute("select current_setting('threads')").fetchall() == [(3,)]
    monkeypatch.setattr(loading, "ONE_THREAD_BELOW", 0)  # as a large corpus: the threads it had
    kb.load(DATA)
    assert seen == [1, 3]
    kb.derive()
    assert con.execute("select current_setting('threads')").fetchall() == [(3,)]
    forever = tmp_path / "forever.dl"
    forever.write_text(".decl n(x:number)\nn(0).\nn(x + 1) :- n(x).\n.output n\n")
    for one_query in (True, False):  # the loop runs on one thread, which it gave back before too
        with pytest.raises(DatalogError, match="time limit"):
            Evaluator(compile_file(forever), recursive_query=one_query, con=con, time_limit=0.5).run()
        assert con.execute("select current_setting('threads')").fetchall() == [(3,)]
    kb.close()
    con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_derive_leaves_nothing_of_its_own_in_the_notebooks_connection(tmp_path):
    """The evaluation's temp tables (every relation, its deltas), the candidates views and a user
    rule's outputs go with derive's own connection (a cursor) when it ends, stored or stopped at
    its time limit: a notebook's connection held them all until it closed. The user's own temp
    table stays."""
    import foonkb
    from foonkb.runtime.errors import FoonkbError

    temp = (
        "select table_name from duckdb_tables() where database_name = 'temp'"
        " union all select view_name from duckdb_views() where database_name = 'temp' order by all"
    )
    rules = tmp_path / "mine.dl"
    rules.write_text(".decl reachable(o:number)\n.input reachable\n.decl again(o:number)\nagain(o) :- reachable(o).\n.output again\n")
    with foonkb.connect(tmp_path / "kb.duckdb") as kb:
        kb.load(DATA)
        kb.sql("create temp table mine as select 1 as x")
        kb.derive()
        assert kb.con.execute(temp).fetchall() == [("mine",)]
        kb.derive(rules=[rules])
        assert kb.con.execute(temp).fetchall() == [("mine",)]
        assert kb.sql("select count(*) = (select count(*) from reachable) from again").fetchall() == [(True,)]
        with pytest.raises(FoonkbError, match="time limit"):
            kb.derive(time_limit=1e-9)
        assert kb.con.execute(temp).fetchall() == [("mine",)]
        assert kb.plan("tea").status == "valid"  # the derivation before the stopped one stands


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("engine", ENGINES)
def test_a_notebooks_derive_stops_never_ending_rules_at_its_time_limit(tmp_path, engine):
    """kb.derive(rules=..., time_limit=...) as ``derive --rules --time-limit``: a user's rule that
    never ends stops there with a FoonkbError in one line, and the knowledge base keeps the
    derivation it had: the same tables, the user's earlier outputs among them, the same plans."""
    import time

    import foonkb
    from foonkb.runtime.errors import FoonkbError

    kept = tmp_path / "kept.dl"
    kept.write_text(".decl reachable(o:number)\n.input reachable\n.decl again(o:number)\nagain(o) :- reachable(o).\n.output again\n")
    forever = tmp_path / "forever.dl"
    forever.write_text(".decl n(x:number)\nn(0).\nn(x + 1) :- n(x).\n.output n\n")
    with foonkb.connect(tmp_path / "kb.duckdb") as kb:
        kb.load(DATA)
        kb.derive(rules=[kept], engine=engine)
        tables = kb.sql("select table_name, estimated_size from duckdb_tables() order by all").fetchall()
        plans = [(a.tree.goal.label, a.status, a.steps) for a in kb.plan_many(strategy="h1")]
        started = time.perf_counter()
        with pytest.raises(FoonkbError, match="stopped at the time limit of 0.5 s") as stopped:
            kb.derive(rules=[forever], time_limit=0.5, engine=engine)
        assert time.perf_counter() - started < 10 and "\n" not in str(stopped.value)
        assert kb.sql("select table_name, estimated_size from duckdb_tables() order by all").fetchall() == tables
        assert "again" in [name for name, _ in tables] and "n" not in [name for name, _ in tables]
        assert [(a.tree.goal.label, a.status, a.steps) for a in kb.plan_many(strategy="h1")] == plans
        with pytest.raises(FoonkbError, match="time-limit"):
            kb.derive(time_limit=0)  # refused before anything runs, as the command refuses it


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_derive_checkpoints_the_file_while_planning_goes_on(tmp_path):
    """Issue 28: after derive, a knowledge base that opened its file checkpoints it in a thread of
    its own (the write-ahead log empties before close, while plans run); close waits for it, and
    the file then holds everything. A connection you passed is left alone: its log stays."""
    import time

    import foonkb

    path = tmp_path / "kb.duckdb"
    log = tmp_path / "kb.duckdb.wal"
    kb = foonkb.connect(path)
    kb.load(DATA)
    assert log.stat().st_size > 0  # the load is committed in the log, not yet in the file
    kb.derive()
    answers = [(a.tree.goal.label, a.status, len(a.steps)) for a in kb.plan_many(strategy="h1")]
    waited = time.monotonic() + 30
    while log.exists() and log.stat().st_size > 0 and time.monotonic() < waited:
        time.sleep(0.02)
    assert not log.exists() or log.stat().st_size == 0  # checkpointed before close
    kb.close()
    with foonkb.connect(path, read_only=True) as again:
        assert [(a.tree.goal.label, a.status, len(a.steps)) for a in again.plan_many(strategy="h1")] == answers
    con = duckdb.connect(str(tmp_path / "theirs.duckdb"))
    theirs = foonkb.connect(con)
    theirs.load(DATA)
    theirs.derive()
    time.sleep(0.5)
    assert (tmp_path / "theirs.duckdb.wal").stat().st_size > 0  # no checkpoint on a connection you passed
    con.close()
