"""The folders the commands write, written from the API (issue 42, item 2): ``kb.write_plans`` is
``foonkb plan --all -o FOLDER`` and ``kb.write_adapted`` is ``foonkb adapt RECIPES -o FOLDER`` with
its recipes.csv and summary.csv, byte for byte; the CLI calls the same functions."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from test_adapt import FOON_TEXT, KITCHEN, OMELETTE, SOUFFLE

import foonkb
from foonkb import FoonkbError
from foonkb.plan.strategies import TREE_STRATEGIES

REPO = Path(__file__).resolve().parent.parent


def files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def plans_db(tmp_path_factory) -> Path:
    """data/'s FOON files and side files (not its recipe folders), loaded and derived."""
    root = tmp_path_factory.mktemp("plans")
    corpus = root / "data"
    corpus.mkdir()
    for name in ("goal_nodes.json", "kitchen.json", "motion.txt", "utensils.txt"):
        shutil.copy(REPO / "data" / name, corpus / name)
    shutil.copytree(REPO / "data" / "recipes", corpus / "recipes")
    path = root / "kb.duckdb"
    with foonkb.connect(path) as kb:
        kb.load(corpus)
        kb.derive()
    return path


@pytest.fixture(scope="module")
def omelette_db(tmp_path_factory) -> tuple[Path, Path]:
    """A FOON with dish categories (an omelette, a souffle no unit makes), and three recipes."""
    root = tmp_path_factory.mktemp("omelette")
    corpus = root / "corpus"
    corpus.mkdir()
    (corpus / "omelette.txt").write_text(FOON_TEXT)
    (corpus / "kitchen.json").write_text(json.dumps(KITCHEN))
    (corpus / "utensils.txt").write_text("bowl\nfork\nshaker\npan\nstove\nknife\ngrater\nblender\n")
    (corpus / "recipe_category.json").write_text(json.dumps({"omelette,omelet,egg": [OMELETTE], "souffle": [SOUFFLE]}))
    recipes = root / "recipes"
    recipes.mkdir()
    for name, kind, ingredients in (
        ("r1", "omelette", [("egg", "cracked"), ("salt", "granulated")]),
        ("r2", "omelette", [("eggs", "cracked"), ("tomatoes", "chopped")]),
        ("r3", "souffle", [("egg", None)]),
    ):
        recipe = {"id": name, "type": kind, "ingredients": [{"object": o, "state": s} for o, s in ingredients]}
        (recipes / f"{name}.json").write_text(json.dumps(recipe))
    path = root / "kb.duckdb"
    with foonkb.connect(path) as kb:
        kb.load(corpus)
        kb.derive()
    return path, recipes


@pytest.mark.slow  # over 0.7 s: plans or adapts every goal or recipe twice
@pytest.mark.parametrize("output_format", ["foon", "json", "html"])
def test_write_plans_writes_the_folder_plan_all_writes(run, plans_db, tmp_path, output_format):
    done = run("plan", "--all", "--db", plans_db, "-f", output_format, "-o", tmp_path / "cli", "-q")
    assert done.exit_code == 0, done.stderr
    with foonkb.connect(plans_db, read_only=True) as kb:
        written = kb.write_plans(tmp_path / "api", format=output_format)
    assert files(tmp_path / "api") == files(tmp_path / "cli")
    assert written.ok and written.written == len(files(tmp_path / "cli"))
    assert done.stderr == f"wrote {written.written} file(s) to {tmp_path / 'cli'}/\n"
    # Every goal under each tree strategy; html: a page per goal and index.html.
    goals = len(json.loads((REPO / "data" / "goal_nodes.json").read_text()))
    assert len(written.answers) == len(TREE_STRATEGIES) * goals == 9 * 5
    if output_format == "html":
        assert written.written == goals + 1


def test_write_plans_takes_the_strategies_and_says_each_answer(plans_db, tmp_path):
    said = []
    with foonkb.connect(plans_db, read_only=True) as kb:
        written = kb.write_plans(tmp_path / "api", strategies="idfs", on_answer=said.append)
    assert said == written.answers and {a.tree.strategy for a in said} == {"idfs"}
    # lemonade cannot be made (the kitchen has no juicer): no file, as plan --all writes none.
    assert [a.status for a in said if a.tree.goal.obj.label == "lemonade"] == ["cannot be made"]
    assert sorted(files(tmp_path / "api")) == [f"{n}.idfs.txt" for n in ("salad", "scrambled_eggs", "sweet_potato", "tea")]


@pytest.mark.slow  # over 0.7 s: plans or adapts every goal or recipe twice
@pytest.mark.parametrize("output_format", ["foon", "json", "html"])
def test_write_adapted_writes_the_folder_adapt_writes(run, omelette_db, tmp_path, output_format):
    path, recipes = omelette_db
    # The same folder name in both: index.html's title says it.
    (tmp_path / "cli").mkdir()
    (tmp_path / "api").mkdir()
    done = run("adapt", recipes, "--db", path, "-f", output_format, "-o", tmp_path / "cli" / "out")
    with foonkb.connect(path) as kb:
        written = kb.write_adapted(recipes, folder=tmp_path / "api" / "out", format=output_format)
    cli, api = files(tmp_path / "cli" / "out"), files(tmp_path / "api" / "out")
    assert api == cli
    expected = ["r1", "r2", "r3"]
    suffix = {"foon": ".txt", "json": ".json", "html": ".html"}[output_format]
    assert sorted(api) == sorted([f"{r}{suffix}" for r in expected] + ["recipes.csv", "summary.csv"] + (["index.html"] if output_format == "html" else []))
    assert done.stdout == written.summary_table() + f"wrote {written.written} file(s) to {tmp_path / 'cli' / 'out'}/\n"
    assert done.exit_code == (1 if written.failing else 0) and written.left_out == []


@pytest.mark.slow  # over 0.7 s: adapts the recipes twice
def test_write_adapted_keeps_the_recipes_it_left_out(run, omelette_db, tmp_path):
    path, recipes = omelette_db
    mixed = tmp_path / "mixed"
    shutil.copytree(recipes, mixed)
    (mixed / "bad.json").write_text("{")
    done = run("adapt", mixed, "--db", path, "-o", tmp_path / "cli")
    with foonkb.connect(path) as kb:
        written = kb.write_adapted(mixed, folder=tmp_path / "api")
    assert files(tmp_path / "api") == files(tmp_path / "cli")
    assert len(written.left_out) == 1 and str(written.left_out[0]).startswith(f"{mixed / 'bad.json'}:1: ")
    assert f"foonkb: {written.left_out[0]} (left out)" in done.stderr and done.exit_code == 1


def test_the_folders_misuse_is_one_error(omelette_db, plans_db, tmp_path):
    path, recipes = omelette_db
    with foonkb.connect(path) as kb:
        with pytest.raises(FoonkbError, match=r"^write_adapted: unknown option\(s\) colour$"):
            kb.write_adapted(recipes, folder=tmp_path / "a", colour="red")
        with pytest.raises(FoonkbError, match=r"^format: give one of foon, json, html, not 'pdf'$"):
            kb.write_adapted(recipes, folder=tmp_path / "a", format="pdf")
        with pytest.raises(FoonkbError, match="whose \\*.json files are read as recipes"):
            kb.write_adapted(recipes, folder=recipes / "out", format="json")
    with foonkb.connect(plans_db, read_only=True) as kb:
        with pytest.raises(FoonkbError, match=r"^success: a threshold is for the with-human strategy$"):
            kb.write_plans(tmp_path / "p", strategies=["idfs"], success=0.5)
        with pytest.raises(FoonkbError, match=r"^format: give one of foon, json, dot, svg, png, html, not 'txt'$"):
            kb.write_plans(tmp_path / "p", format="txt")
    assert not (tmp_path / "a").exists() and not (tmp_path / "p").exists() and not (recipes / "out").exists()


@pytest.mark.slow  # loads and derives the universal FOON and the 2022 one
def test_the_folders_block_of_the_api_page_runs(tmp_path):
    import re
    import subprocess
    import sys

    text = (REPO / "docs" / "api.md").read_text(encoding="utf-8")
    code = re.findall(r"^```python\n(.*?)^```", text, flags=re.DOTALL | re.MULTILINE)[1]
    (tmp_path / "work").mkdir()
    (tmp_path / "shared").symlink_to(REPO.parent / "shared")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path / "work", capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = done.stdout.splitlines()
    assert lines[:2] == ["23 25 True", "3 0 []"]
    assert lines[2].startswith("| type ") and lines[-1].startswith("| all ") and len(lines) == 6
    assert sorted(p.name for p in (tmp_path / "work" / "adapted-test").iterdir()) == ["00a7b36a48.txt", "recipes.csv", "summary.csv"]
