"""bench/paper_workload.py measures derive on the embedded engine, with a souffle on PATH or not,
and says so (issue 45). On ``auto`` it picked Soufflé where installed: with Soufflé 2.5 on PATH
the replay of the noted statements failed, reading a temporary facts folder long gone
(``Cannot open file ".../foonkb-souffle-.../facts/unit.facts"``).

The souffle here is ``true`` (it writes nothing: no Soufflé output is faked); the benchmark must
not run it at all."""

from __future__ import annotations

import shutil
import sys

import pytest
from conftest import DATA, REPO

sys.path.insert(0, str(REPO / "bench"))
import paper_workload
from test_bench_paper_tool import (
    test_the_replay_of_the_noted_statements_does_the_workloads_work as replay_holds,
)

TRUE = shutil.which("true")
pytestmark = [
    pytest.mark.skipif(TRUE is None, reason="no `true` program on PATH"),
    pytest.mark.slow,  # the sample's whole workload, recorded (1.4-2.5 s here)
]


def test_the_engine_is_the_embedded_one_and_said(tmp_path, monkeypatch):
    import duckdb

    monkeypatch.setenv("FOONKB_SOUFFLE", TRUE)  # a souffle on PATH: auto would run it
    finished, _ = paper_workload.record_workload(DATA, tmp_path)
    con = duckdb.connect(str(finished), read_only=True)
    # the rules' relations (the choice tables are made by SQL, whatever the engine)
    assert con.execute("select distinct engine from derivation where relation = 'reachable'").fetchall() == [("duckdb",)]
    con.close()
    assert paper_workload.ENGINE == "duckdb"
    assert paper_workload.ENGINE_LINE == "derive's engine: duckdb (the embedded one, pinned: Soufflé on PATH or not)"
    assert "kb.derive(engine=sys.argv[2])" in paper_workload.ONE_PROCESS  # the one-process runs are given ENGINE


def test_the_replay_holds_with_a_souffle_on_path(tmp_path, monkeypatch):
    monkeypatch.setenv("FOONKB_SOUFFLE", TRUE)
    replay_holds(tmp_path)  # the test of test_bench_paper_tool.py, run here with a souffle on PATH
