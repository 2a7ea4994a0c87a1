"""`foonkb.connect(path, read_only=True)` as docs/api.md documents it: reads work, writes are
refused with FoonkbError, a missing file is not created, and other processes may read the file
at the same time while a writer is refused."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest
from conftest import REPO

import foonkb
from foonkb import FoonkbError

KNIFE = REPO / "rules" / "questions" / "needs_knife.dl"


@pytest.mark.slow  # two processes started: over 0.7 s
def test_a_read_only_knowledge_base_reads_and_refuses_writes(sample_derived_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    with foonkb.connect(db, read_only=True) as kb:
        assert kb.plan("tea").status == "valid"
        assert len(kb.plan_many([row[1] for row in kb.goals().fetchall()], "idfs")) == 5
        kb.plan("tea").to_relation("steps")
        assert kb.sql("select count(*) from steps").fetchall() == [(3,)]
        assert kb.datalog(KNIFE)["needs_knife"].order("dish").fetchall() == [("salad",), ("sweet potato",)]
        for write in (
            lambda: kb.load(REPO / "data"),
            lambda: kb.derive(engine="duckdb"),
            lambda: kb.sql("create table mine (a integer)"),
            lambda: kb.datalog(KNIFE, store=True),
        ):
            with pytest.raises(FoonkbError, match="read-only mode"):
                write()
        # Another process reads the file at the same time; one that would write is refused.
        reader = "import foonkb, sys; print(foonkb.connect(sys.argv[1], read_only=True).plan('tea').status)"
        assert subprocess.run([sys.executable, "-c", reader, str(db)], capture_output=True, text=True, check=False).stdout == "valid\n"
        writer = "import foonkb, sys; foonkb.connect(sys.argv[1])"
        refused = subprocess.run([sys.executable, "-c", writer, str(db)], capture_output=True, text=True, check=False)
        assert refused.returncode != 0 and "lock" in refused.stderr


def test_a_missing_file_is_not_created(tmp_path):
    with pytest.raises(FoonkbError) as raised:
        foonkb.connect(tmp_path / "absent.duckdb", read_only=True)
    assert str(raised.value) == f"{tmp_path / 'absent.duckdb'}: no such database"
    assert not (tmp_path / "absent.duckdb").exists()
