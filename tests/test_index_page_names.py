"""A goal or recipe named `index` keeps its page beside the folder's index.html (issue 45, 3)."""

from __future__ import annotations

import re
import shutil

import pytest
from conftest import DATA
from test_adapt import kb_path, kitchen_folder, write_recipe  # noqa: F401 (fixtures)

from foonkb.render.outputs import goal_file_names, unique_stems


def test_index_and_its_cases_are_given_a_suffix():
    assert unique_stems(["index", "Index", "index-2", "tea"], ["index"]) == ["index-3", "Index-2", "index-2", "tea"]
    assert unique_stems(["index"]) == ["index"]  # no index page there: the name is free


def index_links(page: str) -> list[str]:
    return re.findall(r'href="([^"#]+)[^"]*"', page)


@pytest.mark.slow  # load, derive and plan --all of the sample: over 0.7 s
def test_a_goal_named_index_keeps_its_page_in_plan_all_html(run, tmp_path):
    data = tmp_path / "data"
    shutil.copytree(DATA, data)
    tea = data / "recipes" / "tea.txt"
    tea.write_text(tea.read_text().replace("O42\ttea\t0", "O42\tindex\t0"))
    goals = data / "goal_nodes.json"
    goals.write_text(goals.read_text().replace('"label": "tea",', '"label": "index",'))
    db = tmp_path / "kb.duckdb"
    assert run("load", data, "--db", db).exit_code == 0
    assert run("derive", "--db", db).exit_code == 0
    out = tmp_path / "out"
    result = run("plan", "--all", "--db", db, "-f", "html", "-o", out, "-q")
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in out.iterdir())
    # a page for each of the five goals, and the index its own
    assert files == ["index-2.html", "index.html", "lemonade.html", "salad.html", "scrambled_eggs.html", "sweet_potato.html"]
    assert result.output == f"wrote 6 file(s) to {out}/\n"
    assert "index-2.html" in index_links((out / "index.html").read_text())
    assert "index.html" not in index_links((out / "index.html").read_text())
    assert "<title>index</title>" in (out / "index-2.html").read_text()  # the goal's page, not the index


@pytest.mark.slow  # over 0.7 s here
def test_a_recipe_named_index_keeps_its_page_in_adapt_folder_html(run, kb_path, tmp_path):  # noqa: F811
    recipes = tmp_path / "recipes"
    recipes.mkdir()
    for recipe_id in ("index", "INDEX", "b"):
        write_recipe(recipes, f"{recipe_id}.json", {"id": recipe_id, "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]})
    out = tmp_path / "out"
    result = run("adapt", recipes, "--db", kb_path, "-o", out, "-f", "html")
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in out.iterdir())
    assert files == ["INDEX-2.html", "b.html", "index-2.html", "index.html", "recipes.csv", "summary.csv"]
    assert result.output.endswith(f"wrote 6 file(s) to {out}/\n")
    assert sorted(index_links((out / "index.html").read_text())) == ["INDEX-2.html", "b.html", "index-2.html"]


def test_goal_file_names_reserve_what_they_are_given():
    class Goal:
        def __init__(self, object_id, label):
            self.object_id, self.label = object_id, label

    assert goal_file_names([Goal(1, "index"), Goal(2, "tea")], ["index"]) == {1: "index-2", 2: "tea"}
