"""Derived tables made from other base tables are refused, and a default tree that does not replay
exits 1.

From the hostile round of issue 11: each test failed on the code before its fix.
"""

from __future__ import annotations

import shutil

import pytest

# ---- 7. stale derived tables -------------------------------------------------------------------------

@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_plan_refuses_derived_tables_made_from_other_base_tables(run, sample_derived_db, tmp_path):
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_derived_db, db)
    assert run("plan", "tea", "--db", db).exit_code == 0
    # The kitchen loses an item behind derive's back: the stored depths no longer hold.
    changed = run("sql", "delete from kitchen_items where item_id = 0", "--db", db, "--write")
    assert changed.exit_code == 0, changed.output
    result = run("plan", "tea", "--db", db)
    assert result.exit_code == 1
    assert result.output == (
        f"foonkb: {db}: the derived tables are stale (the base tables changed after 'foonkb derive', "
        f"or it did not record what it ran on); run 'foonkb derive --db {db}' again\n"
    )
    assert run("derive", "--db", db).exit_code == 0
    assert run("plan", "tea", "--db", db).exit_code in (0, 1)  # planned again from what is there now
    assert "stale" not in run("plan", "tea", "--db", db).output


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_default_tree_that_does_not_replay_exits_1(run, sample_derived_db, tmp_path, monkeypatch):
    """Were the planner ever to write a default-family tree that fails its replay, plan says so and
    exits 1 (simulated: the replay is told the kitchen is empty)."""
    from foonkb.plan.replay import Kitchen
    from foonkb.render import answer as answer_module

    real_replay = answer_module.replay

    def from_an_empty_kitchen(steps, kitchen, goal):
        return real_replay(steps, Kitchen((), kitchen.utensils), goal)

    monkeypatch.setattr(answer_module, "replay", from_an_empty_kitchen)
    result = run("plan", "tea", "--db", sample_derived_db, "-o", tmp_path / "tea.txt")
    assert result.exit_code == 1 and "DOES NOT REPLAY" in result.output
    assert (tmp_path / "tea.txt").exists()  # written all the same, for inspection
    everything = run("plan", "--all", "--db", sample_derived_db, "-s", "idfs", "-o", tmp_path / "plans")
    assert everything.exit_code == 1
    assert "tree(s) of strategies whose trees must replay do not" in everything.output
