"""``answer.to_relation(name)`` refuses the name of one of foonkb's tables (issue 45, item 14):
the view it registers hid the table on the connection (``select count(*) from units`` gave the
tree's 3 steps, and ``plan`` then said the derivation was stale)."""

from __future__ import annotations

import shutil

import pytest

import foonkb


@pytest.fixture
def kb(sample_derived_db, tmp_path):
    shutil.copy(sample_derived_db, tmp_path / "kb.duckdb")
    with foonkb.connect(tmp_path / "kb.duckdb") as knowledge_base:
        yield knowledge_base


# A base table, the same in capitals, a derived table, the derivation's record, the readable
# objects' view, datalog --db's list of outputs (refused though no datalog --db ran here).
@pytest.mark.parametrize("name", ["units", "UNITS", "reachable", "derivation", "object_text", "datalog_outputs"])
def test_a_name_of_foonkbs_tables_is_refused_and_the_table_stays_visible(kb, name):
    answer = kb.plan("tea")
    with pytest.raises(foonkb.FoonkbError) as raised:
        answer.to_relation(name)
    assert str(raised.value) == (
        f"to_relation: {name!r} names one of foonkb's tables or views, which the view would hide; name it otherwise"
    )
    assert kb.sql("select count(*) from units").fetchall() == [(20,)]
    assert kb.plan("tea").status == "valid"  # the derivation is not taken for stale


def test_a_name_of_its_own_still_joins_with_foonkbs_tables(kb):
    steps = kb.plan("tea").to_relation("tea_steps")
    assert steps.fetchall()[0][:3] == (1, 17, "fill")
    joined = kb.sql("select count(*) from tea_steps join units using (unit_id)").fetchall()
    assert joined == [(len(kb.plan("tea").steps),)]
