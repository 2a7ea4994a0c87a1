"""What a command killed at once (kill -9) left is swept by the next one (issue 45): staged
`.NAME.PID.XXXXXXXX.partial` files and folders whose process is gone (or, named without a
process id as before, a day old), and a 0-byte database file no process holds. Only foonkb's
own staging names for the destination being written, never a live process's, never a file with
anything in it. Each test failed before the fix (nothing was ever swept)."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest


def dead_pid() -> int:
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    child.wait()
    return child.pid


@pytest.fixture
def sleeper():
    child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    yield child.pid
    child.kill()
    child.wait()


def test_a_single_file_output_sweeps_its_names_stale_staging_files_only(run, sample_derived_db, tmp_path, sleeper):
    dead = dead_pid()
    stale = tmp_path / f".tea.txt.{dead}.abcd1234.partial"
    live = tmp_path / f".tea.txt.{sleeper}.abcd1234.partial"
    old = tmp_path / ".tea.txt.k2x_9q0z.partial"  # named as before, without a process id: by age
    young = tmp_path / ".tea.txt.y2x_9q0z.partial"
    others = [tmp_path / f".salad.txt.{dead}.abcd1234.partial", tmp_path / ".tea.txt.notes", tmp_path / f"tea.txt.{dead}.abcd1234.partial"]
    for path in (stale, live, old, young, *others):
        path.write_text("half written")
    day_ago = time.time() - 24 * 3600 - 60
    os.utime(old, (day_ago, day_ago))
    result = run("plan", "tea", "--db", sample_derived_db, "-o", tmp_path / "tea.txt")
    assert result.exit_code == 0, result.output
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == sorted([p.name for p in (live, young, *others)] + ["tea.txt"])


def test_a_folder_output_sweeps_the_staging_folder_of_a_process_killed_at_once(run, sample_derived_db, tmp_path):
    plans = tmp_path / "plans"
    script = (
        "import os, signal\nfrom foonkb.render.outputs import OutputFolder\n"
        f"with OutputFolder({str(plans)!r}) as out:\n    (out.staging / 'tea.idfs.txt').write_text('half')\n"
        "    os.kill(os.getpid(), signal.SIGKILL)\n"
    )
    killed = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=False)
    assert killed.returncode == -9
    (staged,) = [p.name for p in tmp_path.iterdir()]
    assert staged.startswith(".plans.") and staged.endswith(".partial")
    result = run("plan", "--all", "-q", "--db", sample_derived_db, "-s", "idfs", "-o", plans)
    assert result.exit_code == 0, result.output
    assert [p.name for p in tmp_path.iterdir()] == ["plans"]


def test_a_staging_name_names_its_process(tmp_path):
    from foonkb.runtime.leftovers import staging_prefix

    assert staging_prefix("out") == f".out.{os.getpid()}."


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_zero_byte_database_a_killed_load_left_is_made_anew(run, tmp_path):
    from conftest import DATA

    import foonkb

    db = tmp_path / "kb.duckdb"
    db.touch()
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 0, result.output
    assert result.output.startswith("loaded 20 units, 51 objects")
    notebook = tmp_path / "nb.duckdb"
    notebook.touch()
    with foonkb.connect(notebook) as kb:
        kb.load(DATA)
        assert kb.sql("select count(*) from units").fetchall() == [(20,)]


def test_a_database_file_with_anything_in_it_or_held_by_a_process_is_left_alone(run, tmp_path):
    from conftest import DATA

    text = tmp_path / "notes.duckdb"
    text.write_text("not a database\n")
    result = run("load", DATA, "--db", text)
    assert result.exit_code == 1 and "not a valid DuckDB database file" in result.output
    assert text.read_text() == "not a database\n"
    held = tmp_path / "held.duckdb"
    held.touch()
    script = (
        f"import fcntl, os, time\nd = os.open({str(held)!r}, os.O_RDWR)\n"
        "fcntl.lockf(d, fcntl.LOCK_EX)\nprint('held', flush=True)\ntime.sleep(60)\n"
    )
    holder = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline() == "held\n"
        from foonkb.runtime.database import remove_empty_database

        assert remove_empty_database(held) is False and held.exists()
    finally:
        holder.kill()
        holder.wait()
    assert remove_empty_database(held) is True and not held.exists()
