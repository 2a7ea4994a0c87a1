"""`report --recipes` refuses what it cannot adapt before any section runs (issue 45): on a
knowledge base without dish categories it ran every section, drew the trees of every goal, and
only then refused. The test failed before the fix (the sections' progress lines came first)."""

from __future__ import annotations

import pytest

pytest.importorskip("matplotlib")


def test_without_dish_categories_report_recipes_refuses_before_any_section(run, sample_derived_db, tmp_path):
    from conftest import DATA

    result = run("report", "--db", sample_derived_db, "-o", tmp_path / "report", "--recipes", DATA / "recipes")
    assert result.exit_code == 1
    assert result.output == (
        "foonkb: report --recipes: the knowledge base has no dish categories (dish_types is empty): load the "
        "FOON with its recipe_category.json (in the folder, or --dishes FILE)\n"
    )
    assert list(tmp_path.iterdir()) == []


def test_a_missing_recipe_file_and_a_missing_derive_are_refused_first_too(run, sample_db, sample_derived_db, tmp_path):
    result = run("report", "--db", sample_derived_db, "-o", tmp_path / "report", "--recipes", tmp_path / "none.json")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    result = run("report", "--db", sample_db, "-o", tmp_path / "report", "--recipes", tmp_path)
    assert result.exit_code == 1 and result.output == f"foonkb: report --recipes: run 'foonkb derive --db {sample_db}' first\n"
    assert list(tmp_path.iterdir()) == []
