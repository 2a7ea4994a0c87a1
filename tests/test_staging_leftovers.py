"""A Ctrl-C or SIGTERM leaves no staging file or folder behind, whenever it comes (issue 45, item 9).

``plan --all`` left an empty ``.OUT.xxxxxxxx.partial`` folder in about 1 try in 12: a signal that
came just after ``mkdtemp`` made the folder, before it was noted and before the ``with`` block that
removes it was under way, left a folder no clean-up knew of. Now each staged file or folder is
noted before it is made (:func:`foonkb.runtime.leftovers.create`), and what is still noted when the
process ends is removed. The first tests put the signal at that moment; the last sends real ones.
"""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import signal_and_wait

FOONKB = Path(sys.executable).parent / "foonkb"

# The signal's handler raising just as the staging file or folder is made (os.mkdir for a folder,
# os.open for a file: what tempfile used, and what foonkb.runtime.leftovers.create uses).
AT_THE_MOMENT = r"""
import os, sys
from foonkb.cli import main
from foonkb.runtime.termination import Terminated, note_sigterm

call, sigterm = sys.argv[1], sys.argv[2] == "SIGTERM"
real = getattr(os, call)

def made_then_stopped(path, *args, **kwargs):
    made = real(path, *args, **kwargs)
    if str(path).endswith(".partial"):
        if sigterm:
            note_sigterm()  # as SIGTERM's handler does
            raise Terminated()
        raise KeyboardInterrupt()
    return made

setattr(os, call, made_then_stopped)
main(sys.argv[3:])
"""


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(("name", "status"), [("SIGINT", 130), ("SIGTERM", 143)])
@pytest.mark.parametrize(
    ("call", "args"),
    [("mkdir", ["plan", "--all", "-o", "plans"]), ("open", ["plan", "tea", "-o", "tea.txt"])],
    ids=["plan-all-folder", "plan-file"],
)
def test_a_signal_as_the_staging_is_made_leaves_nothing(sample_derived_db, tmp_path, call, args, name, status):
    shutil.copy(sample_derived_db, tmp_path / "kb.duckdb")
    done = subprocess.run(
        [sys.executable, "-c", AT_THE_MOMENT, call, name, *args, "--db", "kb.duckdb"],
        check=False, cwd=tmp_path, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    what = "stopped (SIGTERM)" if name == "SIGTERM" else "interrupted (Ctrl-C)"
    assert (done.returncode, done.stderr.splitlines()[-1:]) == (status, [f"foonkb: {what}; nothing was committed"])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["kb.duckdb"]


def test_a_staging_name_taken_already_is_skipped_and_left_alone(tmp_path, monkeypatch):
    """The name is noted before it is made: one that proves taken (another's) is forgotten again,
    so nothing sweeps it away, and another name is chosen."""
    from foonkb.runtime import leftovers

    names = iter(["aaaaaaaa", "bbbbbbbb"])
    monkeypatch.setattr(leftovers.secrets, "token_hex", lambda _n: next(names))
    (tmp_path / ".x.aaaaaaaa.partial").mkdir()
    path, descriptor = leftovers.create(tmp_path, ".x.", ".partial", folder=True)
    try:
        assert (Path(path).name, descriptor, Path(path).is_dir()) == (".x.bbbbbbbb.partial", -1, True)
    finally:
        leftovers.remove_noted()
    assert sorted(p.name for p in tmp_path.iterdir()) == [".x.aaaaaaaa.partial"]


@pytest.mark.slow  # the universal FOON, and some twenty runs of plan --all
def test_ctrl_c_and_sigterm_at_any_moment_of_plan_all_leave_no_staging(universal_derived_db, tmp_path):
    """Real signals to a child in the foreground, at moments spread over one whole run."""
    db = tmp_path / "kb.duckdb"
    shutil.copy(universal_derived_db, db)
    command = [str(FOONKB), "plan", "--all", "--db", str(db), "-s", "most-reliable", "-s", "idfs"]
    started = time.perf_counter()
    subprocess.run([*command, "-o", str(tmp_path / "whole")], capture_output=True, check=True, timeout=120)
    length = time.perf_counter() - started
    tries = 20
    for n in range(tries):
        process = subprocess.Popen([*command, "-o", str(tmp_path / f"out{n}")], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(length * (0.1 + 0.9 * n / tries))
        number = (signal.SIGINT, signal.SIGTERM)[n % 2]
        _, err, _ = signal_and_wait(process, number, 30)
        # Ended by the signal itself (-2, -15) only as Python finalises, when it has put the
        # default handlers back: after the command's last line, its files written.
        ended_by_it = process.returncode == -number and err.rstrip().rsplit("\n", 1)[-1].startswith("wrote ")
        assert process.returncode in (0, 130, 143) or ended_by_it, (process.returncode, err[-1500:])
        assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == [], f"try {n}, signal {number}"
