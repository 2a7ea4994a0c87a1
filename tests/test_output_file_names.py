"""File names made from labels and recipe ids (issue 45): none starts with '.' (hidden) or '-'
(read as an option by the next command: `rm -rf.idfs.txt`). Each test failed before the fix
(plan --all wrote .hidden.idfs.txt and -rf.idfs.txt, adapt .x.txt)."""

from __future__ import annotations

import json

import pytest

from foonkb.render.outputs import safe_stem


@pytest.mark.parametrize(("name", "stem"), [
    (".hidden", "hidden"), ("-rf", "rf"), ("..", "goal"), ("-", "goal"), ("._-x", "x"), (". tea", "tea"),
    ("ice.cream", "ice.cream"), ("a-b", "a-b"), ("x.", "x."),
])
def test_a_stem_starts_with_no_dot_or_dash(name, stem):
    assert safe_stem(name, "goal") == stem


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_plan_all_writes_no_hidden_or_dash_led_file(run, tmp_path):
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    labels = [".hidden", "-rf", "..", "hidden"]
    folder = tmp_path / "kb"
    folder.mkdir()
    units = "".join(f"//\nO\twater\nS\tcold\nM\tfreeze\nO\t{label}\nS\tstate{n}\n" for n, label in enumerate(labels)) + "//\n"
    (folder / "FOON.txt").write_text(units)
    (folder / "kitchen.json").write_text(json.dumps([water]))
    goals = [{"label": label, "states": [f"state{n}"], "ingredients": [], "container": None} for n, label in enumerate(labels)]
    (folder / "goal_nodes.json").write_text(json.dumps(goals))
    db = tmp_path / "kb.duckdb"
    assert run("load", folder, "--db", db).exit_code == 0 and run("derive", "--db", db).exit_code == 0
    result = run("plan", "--all", "--db", db, "-s", "idfs", "-o", tmp_path / "plans", "-q")
    assert result.exit_code == 0, result.output
    # .hidden and hidden meet as "hidden": both get their object id; ".." has nothing left: "goal".
    files = sorted(p.name for p in (tmp_path / "plans").iterdir())
    assert len(files) == 4 and not any(f.startswith((".", "-")) for f in files), files
    assert "rf.idfs.txt" in files and "goal.idfs.txt" in files


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_adapt_writes_no_hidden_or_dash_led_file(run, tmp_path):
    from test_adapt import FOON_TEXT, KITCHEN, OMELETTE, SOUFFLE

    folder = tmp_path / "kb"
    folder.mkdir()
    (folder / "omelette.txt").write_text(FOON_TEXT)
    (folder / "kitchen.json").write_text(json.dumps(KITCHEN))
    (folder / "utensils.txt").write_text("bowl\nfork\nshaker\npan\nstove\nknife\ngrater\nblender\n")
    (folder / "recipe_category.json").write_text(json.dumps({"omelette,omelet,egg": [OMELETTE], "souffle": [SOUFFLE]}))
    db = tmp_path / "kb.duckdb"
    assert run("load", folder, "--db", db).exit_code == 0 and run("derive", "--db", db).exit_code == 0
    recipes = tmp_path / "recipes"
    recipes.mkdir()
    for n, recipe_id in enumerate([".x", "-rf"]):
        (recipes / f"r{n}.json").write_text(json.dumps(
            {"id": recipe_id, "type": "omelette", "ingredients": [{"object": "egg", "state": "whole"}]}
        ))
    result = run("adapt", recipes, "--db", db, "-o", tmp_path / "adapted")
    assert result.exit_code in (0, 1), result.output
    files = sorted(p.name for p in (tmp_path / "adapted").iterdir())
    assert files == ["recipes.csv", "rf.txt", "summary.csv", "x.txt"], files
