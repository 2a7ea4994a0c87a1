"""Where outputs may go (issue 45): a failed write names the path given, a missing folder is not
created, a folder output is never standard output's `-`, and an object id past any object's is
no object, not DuckDB's cast error. Each test failed before its fix."""

from __future__ import annotations

from pathlib import Path

import pytest


def test_a_write_to_a_full_device_names_it(run, sample_derived_db):
    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full here")
    for command in (["plan", "tea"], ["export"]):
        result = run(*command, "--db", sample_derived_db, "-o", "/dev/full")
        assert result.exit_code == 1
        assert result.stderr.splitlines()[-1] == "foonkb: /dev/full: No space left on device"


def test_a_file_in_a_folder_that_does_not_exist_is_refused_and_no_folder_made(run, sample_derived_db, tmp_path):
    destination = tmp_path / "nowhere" / "deeper" / "tea.txt"
    result = run("plan", "tea", "--db", sample_derived_db, "-o", destination)
    assert result.exit_code == 1
    assert result.stderr == f"foonkb: -o {destination}: {destination.parent} does not exist (create it first); nothing was written\n"
    assert not (tmp_path / "nowhere").exists()
    # A file where the folder should be.
    (tmp_path / "a-file").write_text("kept\n")
    result = run("export", "--db", sample_derived_db, "-o", tmp_path / "a-file" / "x.txt")
    assert result.exit_code == 1
    assert result.stderr == f"foonkb: -o {tmp_path / 'a-file' / 'x.txt'}: {tmp_path / 'a-file'} is a file, not a folder; nothing was written\n"
    assert (tmp_path / "a-file").read_text() == "kept\n"


def test_a_folder_output_is_made_but_not_its_missing_parents(run, sample_derived_db, tmp_path):
    destination = tmp_path / "nowhere" / "plans"
    result = run("plan", "--all", "-q", "--db", sample_derived_db, "-s", "idfs", "-o", destination)
    assert result.exit_code == 1
    assert result.stderr == f"foonkb: -o {destination}: {tmp_path / 'nowhere'} does not exist (create it first); nothing was written\n"
    assert not (tmp_path / "nowhere").exists()
    result = run("plan", "--all", "-q", "--db", sample_derived_db, "-s", "idfs", "-o", tmp_path / "plans")
    assert result.exit_code == 0 and len(list((tmp_path / "plans").iterdir())) == 4  # lemonade cannot be made


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_folder_output_given_as_dash_is_refused_and_no_folder_named_dash_is_made(run, sample_derived_db, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("pddl", "tea", "--db", sample_derived_db, "-o", "-")
    assert result.exit_code == 2  # a usage error, as plan --all -o - is
    assert "pddl writes domain.pddl and problem.pddl to a folder: give -o FOLDER, not standard output" in result.stderr
    for command, option in ((["facts"], "--out"), (["report"], "-o")):
        result = run(*command, "--db", sample_derived_db, option, "-")
        assert result.exit_code == 1
        assert result.stderr == f"foonkb: {option} -: this command writes a folder of files, not standard output (give a folder name)\n"
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("goal", ["99999999999999999999999", '{"object_id": 99999999999999999999999}', "2147483648"])
def test_an_object_id_past_every_object_is_no_object_not_a_cast_error(run, sample_derived_db, goal):
    result = run("plan", goal, "--db", sample_derived_db)
    number = goal.strip('{}"object_id: ')
    assert result.exit_code == 1 and result.stderr == f"foonkb: goal: no object has the id {number}\n"


def test_the_api_says_the_same_of_an_object_id_too_large(sample_derived_db):
    import foonkb
    from foonkb.runtime.errors import FoonkbError

    with foonkb.connect(sample_derived_db, read_only=True) as kb, pytest.raises(FoonkbError) as raised:
        kb.plan(10**30)
    assert str(raised.value) == f"goal: no object has the id {10**30}"
