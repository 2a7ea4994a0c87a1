"""scripts/lay-out-corpora lays out ../shared/foon from clones of the public repositories.

The clones are built here from the shared files themselves, placed where each repository keeps
them (docs/corpora.md), with files the layout must leave behind beside them; the script's layout
must then be ../shared/foon file for file, byte for byte, but for llm-trees/README.md, the
project's own note on that corpus."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import FOON, REPO, need_shared

SCRIPT = REPO / "scripts" / "lay-out-corpora"
# Where each repository keeps each corpus: (corpus folder or file, clone, path in the clone).
PLACES = (
    ("universal", "FOONSearch", ""),
    ("universal-numbered/universal_FOON.txt", "task-tree-generation", "universal_FOON.txt"),
    ("universal-2022/FOON.txt", "task-tree-generation", "FOON.txt"),
    ("foon-111", "foon_api", "FOON-111"),
    ("subgraphs/txt", "task-tree-generation", "subgraphs/TXT"),
    ("subgraphs/json", "task-tree-generation", "subgraphs/JSON"),
    ("recipe1m", "task-tree-generation", "input"),
    ("llm-trees/trees", "consolidating-task-trees", "LLM/task_tree_generation/generated_trees"),
    ("llm-trees/LICENSE", "consolidating-task-trees", "LICENSE"),
    ("llm-trees/motion_cost.json", "consolidating-task-trees", "graph_search/motion_cost.json"),
)
OWN_NOTE = "llm-trees/README.md"


def _copy(source: Path, target: Path) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    if source.is_dir():
        shutil.copytree(source, target, dirs_exist_ok=True)
    else:
        shutil.copyfile(source, target)


@pytest.fixture(scope="module")
def clones(tmp_path_factory) -> Path:
    need_shared()
    root = tmp_path_factory.mktemp("clones")
    for corpus, clone, inside in PLACES:
        _copy(FOON / corpus, root / clone / inside)
    ttg, ctt = root / "task-tree-generation", root / "consolidating-task-trees"
    for name in (FOON / "universal-2022").iterdir():
        if name.name != "FOON.txt":
            _copy(name, ttg / "info" / name.name)
    for model in ("physical_state_transitions", "motion_transitions", "location_transitions"):
        _copy(FOON / "llm-trees" / f"{model}.json", ctt / "graph_merger" / "transition_model" / f"{model}.json")
    # The instructions are values of one JSON file of the repository, without the final newline.
    responses = {p.stem: p.read_text().removesuffix("\n") for p in (FOON / "llm-trees" / "instructions").iterdir()}
    responses["00cd17969f"] = "1. Not one of the kept recipes."
    (ctt / "LLM" / "recipe_generation").mkdir(parents=True)
    (ctt / "LLM" / "recipe_generation" / "responses.json").write_text(json.dumps(responses, indent=4))
    # What the repositories hold besides, which the layout leaves out.
    (ttg / "subgraphs" / ".DS_Store").write_bytes(b"\0")
    (ttg / "README.md").write_text("# task-tree-generation")
    (ctt / "LLM" / "task_tree_generation" / "generated_trees" / "1" / "00cd17969f.json").write_text("[]")
    (root / "FOONSearch" / "search_Main.py").write_text("")
    (root / "foon_api" / "LICENSE").write_text("GNU GENERAL PUBLIC LICENSE")
    return root


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(SCRIPT), *args], capture_output=True, text=True, timeout=120, check=False)


def _tree(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.mark.slow
def test_the_script_lays_out_the_shared_corpora_from_the_clones(clones, tmp_path):
    out = tmp_path / "shared" / "foon"
    done = _run("--clones", str(clones), "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert done.stdout == f"laid out 1400 files in {out}\n" and done.stderr == ""
    laid, shared = _tree(out), _tree(FOON)
    assert set(shared) - set(laid) == {OWN_NOTE} and set(laid) <= set(shared)
    assert [name for name in laid if laid[name] != shared[name]] == []
    assert len(laid) == 1400 and sorted(p.name for p in out.iterdir()) == sorted(p.name for p in FOON.iterdir())
    assert [p.name for p in tmp_path.joinpath("shared").iterdir()] == ["foon"]  # no staging folder left


def test_a_missing_clone_is_one_line_and_writes_nothing(clones, tmp_path):
    partial = tmp_path / "clones"
    partial.mkdir()
    for name in ("foon_api", "task-tree-generation", "consolidating-task-trees"):
        (partial / name).symlink_to(clones / name)
    out = tmp_path / "foon"
    done = _run("--clones", str(partial), "--out", str(out))
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr == (
        f"lay-out-corpora: {partial / 'FOONSearch'}: no such folder "
        f"(git clone https://github.com/ryanstapf/FOONSearch {partial / 'FOONSearch'})\n"
    )
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["clones"]


def test_an_existing_out_folder_is_refused(clones, tmp_path):
    out = tmp_path / "foon"
    out.mkdir()
    done = _run("--clones", str(clones), "--out", str(out))
    assert done.returncode == 1
    assert done.stderr == f"lay-out-corpora: {out}: exists already (the layout is written into a new folder)\n"
    assert list(out.iterdir()) == []


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_clone_of_another_commit_is_named(clones, tmp_path):
    other = tmp_path / "clones"
    shutil.copytree(clones, other, symlinks=True)
    (other / "foon_api" / "FOON-111" / "0001-whipped_cream.txt").unlink()
    done = _run("--clones", str(other), "--out", str(tmp_path / "foon"))
    assert done.returncode == 1
    assert done.stderr == f"lay-out-corpora: {other / 'foon_api' / 'FOON-111'}: 110 .txt files, expected 111 (another commit?)\n"
    assert not (tmp_path / "foon").exists()


def test_the_corpora_page_states_the_shared_folders_as_they_are():
    """docs/corpora.md's table: each folder's file count, and the counts its text gives."""
    need_shared()
    page = (REPO / "docs" / "corpora.md").read_text()
    rows = dict(re.findall(r"^\| `([^`]+)/`(?:, `[^`]+`)? \| ([\d +]+) \|", page, re.MULTILINE))
    assert set(rows) == {"universal", "universal-numbered", "universal-2022", "foon-111", "subgraphs/txt", "recipe1m", "llm-trees"}
    for folder, count in rows.items():
        folders = [FOON / folder] if folder != "subgraphs/txt" else [FOON / "subgraphs" / "txt", FOON / "subgraphs" / "json"]
        assert [sum(1 for p in f.rglob("*") if p.is_file()) for f in folders] == [int(n) for n in count.split("+")], folder
    assert len(json.loads((FOON / "universal" / "kitchen.json").read_text())) == 1174
    assert len(json.loads((FOON / "universal" / "goal_nodes.json").read_text())) == 25
    kinds = {p.name: sum(1 for _ in p.glob("*.json")) for p in (FOON / "recipe1m").iterdir()}
    assert kinds == {k: 120 for k in ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")} | {"test": 1}
    assert (FOON / "recipe1m" / "test" / "00a7b36a48.json").read_bytes() == (FOON / "recipe1m" / "salad" / "00a7b36a48.json").read_bytes()
    trees = list((FOON / "llm-trees" / "trees").glob("*/*.json"))
    assert (len(trees), len({p.stem for p in trees}), len(list((FOON / "llm-trees" / "instructions").iterdir()))) == (68, 18, 18)
    assert "Copyright (c) 2023 Sadman Sakib" in (FOON / "llm-trees" / "LICENSE").read_text()
    assert "laid out 1400 files" in page and "1,382 files" in page
