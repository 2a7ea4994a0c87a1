"""A load replaces foonkb's own tables only: a user's table named like one of them is refused, and a
knowledge base loaded again is replaced.

From the hostile round of issue 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import pytest

# ---- 3. a user's tables ----------------------------------------------------------------------------

@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("table,columns", [("sources", "url varchar, note varchar"), ("goals", "quarter integer, target varchar")])
def test_load_refuses_to_drop_a_users_table_that_shares_a_name_with_one_of_foonkbs(run, tmp_path, table, columns):
    import duckdb
    from conftest import DATA

    db = tmp_path / "mine.duckdb"
    con = duckdb.connect(str(db))
    con.execute(f"create table {table} ({columns})")
    con.execute(f"insert into {table} values (1, 'mine')" if table == "goals" else f"insert into {table} values ('u', 'mine')")
    con.close()
    before = db.read_bytes()
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
    assert f"a table named {table!r} that is not foonkb's" in result.output
    assert db.read_bytes() == before
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute(f"select count(*) from {table}").fetchall() == [(1,)]
    con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_knowledge_base_loaded_again_is_still_replaced(run, tmp_path):
    from conftest import DATA

    db = tmp_path / "kb.duckdb"
    assert run("load", DATA, "--db", db).exit_code == 0
    assert run("load", DATA / "recipes" / "tea.txt", "--db", db).exit_code == 0  # foonkb's own tables: replaced
