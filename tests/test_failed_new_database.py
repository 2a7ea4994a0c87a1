"""A load into a new file that fails leaves no file (issue 45, item 10).

On a full disk DuckDB fails to write a new file's header and left the file behind, empty or of
4096 bytes; every later load refused it as "not a valid DuckDB database file" until it was deleted
by hand, though docs/loader.md says a new file is not created. A real, small tmpfs is the full disk.
(A file that was there, the knowledge base a load replaces, stays as it was:
tests/test_faults_and_signals.py, test_loading_onto_a_full_disk_is_one_line_and_keeps_the_old_knowledge_base.)
"""

from __future__ import annotations

import shutil
from pathlib import Path

import duckdb
import pytest
from conftest import DATA, mounted_tmpfs


@pytest.fixture
def small_disk(tmp_path):
    """A 256 KiB tmpfs: a real full disk."""
    with mounted_tmpfs(tmp_path / "disk", "size=256k") as mount:
        yield mount


def fill(disk: Path, leave: int) -> None:
    """Fill ``disk`` until only about ``leave`` bytes are free."""
    free = shutil.disk_usage(disk).free
    (disk / "filler").write_bytes(b"\0" * max(0, free - leave))


# 0: the file cannot be written at all (it was left with 0 bytes); 4096: its header is cut short
# (4096 bytes were left); 16384: the commit fails (removed before too).
@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("leave", [0, 4096, 16384])
def test_a_load_that_fails_on_a_full_disk_leaves_no_new_file(run, small_disk, leave):
    fill(small_disk, leave)
    db = small_disk / "new.duckdb"
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 1
    assert result.output.count("\n") == 1 and "No space left on device" in result.output, result.output
    assert sorted(p.name for p in small_disk.iterdir()) == ["filler"]
    (small_disk / "filler").unlink()  # space again: the next load makes the file
    assert run("load", DATA, "--db", db).exit_code == 0
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select count(*) from units").fetchall() == [(20,)]
    con.close()


@pytest.mark.parametrize("leave", [0, 4096])
def test_connecting_to_a_new_file_on_a_full_disk_leaves_no_file(small_disk, leave):
    import foonkb

    fill(small_disk, leave)
    with pytest.raises(foonkb.FoonkbError, match=r"new\.duckdb: cannot create the database \(.*No space left on device"):
        foonkb.connect(small_disk / "new.duckdb")
    assert sorted(p.name for p in small_disk.iterdir()) == ["filler"]
