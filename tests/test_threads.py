"""Calls from several threads on one knowledge base take turns, every one of them (issue 45, 7).

DuckDB 2.0.1 refuses a second call on a connection that is busy ("connection is busy with
another call"), and the relations kb.sql, kb.goals and kb.datalog return run when they are
fetched, after the call has given its turn up: 8 threads fetching them beside kb.plan failed.
The thread that made the knowledge base works on kb.con; every other thread on a cursor of its own."""

from __future__ import annotations

import shutil
import threading

import pytest

import foonkb
from foonkb.runtime.errors import FoonkbError

PROGRAM = ".decl a(x:number)\n.output a\na(1).\na(2).\n"


@pytest.fixture
def kb(sample_derived_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    knowledge_base = foonkb.connect(db)
    yield knowledge_base
    knowledge_base.close()


def in_threads(count: int, work) -> list[BaseException]:  # type: ignore[no-untyped-def]
    """Run ``work(i)`` in ``count`` threads started together; the exceptions they raised."""
    failures: list[BaseException] = []
    start = threading.Barrier(count)

    def run(i: int) -> None:
        start.wait()
        try:
            work(i)
        except BaseException as error:
            failures.append(error)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(count)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=120)
    assert not any(thread.is_alive() for thread in threads)
    return failures


@pytest.mark.slow  # 8 threads planning: over 0.7 s
def test_eight_threads_fetch_relations_and_plan_beside_each_other(kb):
    def work(i: int) -> None:
        for k in range(12):
            kind = (i + k) % 4
            if kind == 0:
                assert kb.sql("select count(*) from units").fetchall() == [(20,)]
            elif kind == 1:
                assert [row[2] for row in kb.goals().fetchall()] == ["sweet potato", "tea", "scrambled eggs", "salad", "lemonade"]
            elif kind == 2:
                assert sorted(kb.datalog(PROGRAM)["a"].fetchall()) == [(1,), (2,)]
            else:
                answer = kb.plan("tea")
                assert (answer.status, len(answer.steps)) == ("valid", 3)

    assert in_threads(8, work) == []


@pytest.mark.slow  # derive beside 7 threads
def test_a_derive_and_a_write_in_threads_beside_readers(kb):
    def work(i: int) -> None:
        if i == 0:
            kb.derive()
        elif i == 1:
            kb.sql("create table notes as select 'from a thread' as note")
        else:
            for _ in range(8):
                assert kb.sql("select count(*) from units").fetchall() == [(20,)]
                assert kb.plan("tea").status == "valid"

    assert in_threads(8, work) == []
    # Both were committed: the thread that made the knowledge base sees them.
    assert kb.sql("select note from notes").fetchall() == [("from a thread",)]
    assert kb.plan("tea").status == "valid"


def test_a_thread_joins_its_own_answer_with_the_knowledge_base(kb):
    found: list[object] = []

    def work(_i: int) -> None:
        kb.plan("tea").to_relation("steps")
        found.extend(kb.sql("select u.motion from steps s join units u using (unit_id) order by s.step").fetchall())

    assert in_threads(1, work) == []
    assert found == [("fill",), ("boil",), ("pour",)]


def test_after_close_a_threads_calls_and_relations_are_one_line(kb):
    relations: list[object] = []
    assert in_threads(1, lambda _i: relations.append(kb.sql("select 1 as one"))) == []
    kb.close()
    with pytest.raises(FoonkbError, match="this knowledge base is closed"):
        kb.sql("select 1")
    failures = in_threads(1, lambda _i: kb.goals())
    assert [str(f) for f in failures] == [f"{kb.name}: this knowledge base is closed (connect again)"]
    with pytest.raises(Exception, match="closed"):
        relations[0].fetchall()  # its cursor was closed with the knowledge base
