"""Outputs: no command writes over its knowledge base or over another output, a full disk leaves no
partial file, what is counted is what is on disk, modes and read-only destinations.

From the hostile rounds of issues 11 and 22 and issue 25: each test failed on the code before its fix.
"""

from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path

import pytest
from conftest import ENGINES, mounted_tmpfs


def fill(disk: Path, leave: int) -> None:
    """Fill ``disk`` until only about ``leave`` bytes are free."""
    free = shutil.disk_usage(disk).free
    (disk / "filler").write_bytes(b"\0" * max(0, free - leave))


# ---- 4. outputs that destroy inputs or lie about what they wrote --------------------------------------

def test_plan_refuses_to_write_over_its_knowledge_base(run, kb_folder):
    db = kb_folder / "kb.duckdb"
    before = db.read_bytes()
    result = run("plan", "tea", "--db", db, "-o", db)
    assert result.exit_code == 1 and result.output.count("\n") == 2  # the summary, then the refusal
    assert "an input of this command; writing there would destroy it" in result.output
    assert db.read_bytes() == before


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_plan_all_names_files_uniquely_and_counts_what_is_on_disk(run, tmp_path):
    """Two goals labelled soup (hot and cold), both makeable: two files, not one written twice."""
    folder = tmp_path / "kb"
    folder.mkdir()
    (folder / "FOON.txt").write_text(
        "//\nO\twater\nS\tcold\nM\tboil\nO\tsoup\nS\thot\n//\n"
        "O\twater\nS\tcold\nM\tstir\nO\tsoup\nS\tcold\n//\n"
    )
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    soups = [{"label": "soup", "states": [state], "ingredients": [], "container": None} for state in ("hot", "cold")]
    (folder / "kitchen.json").write_text(json.dumps([water]))
    (folder / "goal_nodes.json").write_text(json.dumps(soups))
    db = tmp_path / "kb.duckdb"
    assert run("load", folder, "--db", db).exit_code == 0
    assert run("derive", "--db", db).exit_code == 0
    result = run("plan", "--all", "--db", db, "-s", "idfs", "-o", tmp_path / "plans")
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in (tmp_path / "plans").iterdir())
    assert len(files) == 2 and files[0] != files[1] and all(f.startswith("soup-") for f in files)
    assert result.output.endswith(f"wrote 2 file(s) to {tmp_path / 'plans'}/\n")
    motions = sorted((tmp_path / "plans" / f).read_text().split("M\t")[1].split("\n")[0] for f in files)
    assert motions == ["boil", "stir"]


@pytest.mark.parametrize(
    "command",
    [
        ["facts", "--db", "{db}", "--out", "{disk}/out"],
        ["report", "--db", "{db}", "-o", "{disk}/out"],
        ["plan", "--all", "--db", "{db}", "-o", "{disk}/out"],
        ["datalog", "{rules}", "-F", "{facts}", "-D", "{disk}/out", "--engine", "duckdb"],
        pytest.param(
            ["datalog", "{rules}", "-F", "{facts}", "-D", "{disk}/out", "--engine", "souffle"],
            marks=ENGINES[1].marks,
        ),
    ],
)
def test_a_full_disk_leaves_no_partial_output(run, universal_derived_db, small_disk, tmp_path, command):
    from foonkb.derive.derive import rules_path

    facts = tmp_path / "facts"
    assert run("facts", "--db", universal_derived_db, "--out", facts).exit_code == 0
    (small_disk / "out").mkdir()
    (small_disk / "out" / "notes.txt").write_text("mine\n")  # a file of the user's in the folder
    fill(small_disk, leave=16 * 1024)
    values = {"db": universal_derived_db, "disk": small_disk, "rules": rules_path(), "facts": facts}
    result = run(*[part.format(**values) for part in command])
    assert result.exit_code == 1, result.output
    assert result.output.splitlines()[-1].startswith("foonkb: ") and "No space left on device" in result.output
    if command[0] != "datalog" or command[-1] == "duckdb":
        # The folder the user gave, not a hidden staging name, nor no name at all (issue 22).
        assert result.output.splitlines()[-1] == f"foonkb: {small_disk / 'out'}: No space left on device", result.output
    assert sorted(p.name for p in small_disk.iterdir()) == ["filler", "out"]  # no staging folder left
    assert sorted(p.name for p in (small_disk / "out").iterdir()) == ["notes.txt"]


# ---- 7. outputs -----------------------------------------------------------------------------------------

@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_single_file_output_gets_the_mode_an_ordinary_write_gives(run, sample_derived_db, tmp_path):
    import stat

    previous = os.umask(0o022)
    try:
        new = tmp_path / "new.txt"
        assert run("plan", "tea", "--db", sample_derived_db, "-o", new).exit_code == 0
        assert stat.S_IMODE(new.stat().st_mode) == 0o644
        kept = tmp_path / "kept.txt"
        kept.write_text("old\n")
        kept.chmod(0o640)
        assert run("plan", "tea", "--db", sample_derived_db, "-o", kept).exit_code == 0
        assert stat.S_IMODE(kept.stat().st_mode) == 0o640 and kept.read_text().startswith("//")
    finally:
        os.umask(previous)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_read_only_destination_is_refused_and_a_link_is_written_through(run, sample_derived_db, tmp_path):
    locked = tmp_path / "locked.txt"
    locked.write_text("mine\n")
    locked.chmod(0o444)
    result = run("plan", "tea", "--db", sample_derived_db, "-o", locked)
    assert result.exit_code == 1 and "the file is read-only; it was left as it is" in result.output
    assert locked.read_text() == "mine\n"
    target = tmp_path / "real.txt"
    target.write_text("old\n")
    link = tmp_path / "link.txt"
    link.symlink_to(target)
    assert run("plan", "tea", "--db", sample_derived_db, "-o", link).exit_code == 0
    assert link.is_symlink() and target.read_text().startswith("//")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.txt", "locked.txt", "real.txt"]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_plan_all_and_adapt_folders_never_overwrite_one_file_with_another(run, tmp_path):
    import json

    from foonkb.render.outputs import unique_stems

    assert unique_stems(["x", "x", "x-2"]) == ["x", "x-3", "x-2"]
    # Goals "ice cream" (twice: object ids added) and one labelled ice_cream-2, and a label of
    # 400 bytes: every tree gets its own file, and none is refused for its name's length.
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    labels = ["ice cream", "ice cream", "ice_cream-2", "é" * 200]
    folder = tmp_path / "kb"
    folder.mkdir()
    units = "".join(f"//\nO\twater\nS\tcold\nM\tfreeze\nO\t{label}\nS\tstate{n}\n" for n, label in enumerate(labels)) + "//\n"
    (folder / "FOON.txt").write_text(units)
    (folder / "kitchen.json").write_text(json.dumps([water]))
    goals = [{"label": label, "states": [f"state{n}"], "ingredients": [], "container": None} for n, label in enumerate(labels)]
    (folder / "goal_nodes.json").write_text(json.dumps(goals))
    db = tmp_path / "kb.duckdb"
    assert run("load", folder, "--db", db).exit_code == 0 and run("derive", "--db", db).exit_code == 0
    result = run("plan", "--all", "--db", db, "-s", "idfs", "-o", tmp_path / "plans")
    assert result.exit_code == 0, result.output
    files = sorted(p.name for p in (tmp_path / "plans").iterdir())
    assert len(files) == 4 and result.output.endswith(f"wrote 4 file(s) to {tmp_path / 'plans'}/\n")
    assert all(len(f.encode()) < 255 for f in files)


def test_a_destination_on_a_read_only_file_system_is_named_as_given(run, sample_derived_db, tmp_path):
    """Not its hidden staging sibling. A read-only tmpfs: root may write into any folder else."""

    with mounted_tmpfs(tmp_path / "locked", "ro,size=64k") as locked:
        result = run("plan", "tea", "--db", sample_derived_db, "-o", locked / "tea.txt")
        assert result.exit_code == 1
        assert result.output.splitlines()[-1] == f"foonkb: {locked / 'tea.txt'}: Read-only file system"
        result = run("plan", "--all", "--db", sample_derived_db, "-s", "idfs", "-o", locked / "plans")
        assert result.exit_code == 1 and result.output.splitlines()[-1] == f"foonkb: {locked / 'plans'}: Read-only file system"


def test_plan_to_a_folder_is_refused_before_planning(run, sample_derived_db, tmp_path):
    started = time.perf_counter()
    result = run("plan", "scrambled eggs", "--db", sample_derived_db, "-o", tmp_path)
    assert result.exit_code == 2 and f"-o {tmp_path} is a folder: give a file name" in result.output
    assert "scrambled eggs [" not in result.output  # nothing was planned first
    assert list(tmp_path.iterdir()) == []
    assert time.perf_counter() - started < 60
