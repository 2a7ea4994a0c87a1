"""The souffle engine's own paths: derive through the binary, and Soufflé's writes checked.

Soufflé does not check its writes (a full disk gives short files and exit 0), so foonkb has it
write each output into a named pipe and copies the bytes itself (foonkb.datalog.souffle_binary).
The copier is tested here without the binary, by writing into its pipes as Soufflé would; the
tests that run Soufflé skip, saying so, where it is not installed.
"""

from __future__ import annotations

import os
import shutil
import threading
from pathlib import Path

import duckdb
import pytest
from conftest import ENGINES, NO_SOUFFLE, mounted_tmpfs

from foonkb.datalog import souffle_path
from foonkb.datalog.souffle_binary import _checked_outputs
from foonkb.derive.derive import derive
from foonkb.plan.planner import DERIVED_TABLES


def write_as_souffle_would(folder: Path, name: str, data: bytes) -> threading.Thread:
    def write() -> None:
        with open(folder / name, "wb") as pipe:
            pipe.write(data)

    thread = threading.Thread(target=write)
    thread.start()
    return thread


def test_what_is_written_into_the_pipes_arrives_whole(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    data = b"".join(b"%d\tsymbol %d\n" % (i, i) for i in range(200_000))  # several pipe buffers
    with _checked_outputs(out, ["big.csv", "empty.csv", "never.csv"]) as (pipes, copies):
        assert pipes != out and (pipes / "big.csv").is_fifo()
        writers = [write_as_souffle_would(pipes, "big.csv", data), write_as_souffle_would(pipes, "empty.csv", b"")]
        for writer in writers:
            writer.join()
        copies.finish()  # never.csv: its pipe was never opened, as for a relation Soufflé did not write
    assert (out / "big.csv").read_bytes() == data
    assert (out / "empty.csv").read_bytes() == b""
    assert not (out / "never.csv").exists()
    assert not pipes.exists()


def test_a_relation_written_while_the_copy_was_held_up_still_arrives(tmp_path, monkeypatch):
    """The copy's thread looks at its pipe, finds nothing, and is held up (a loaded machine) while
    Soufflé opens the pipe, writes the relation, closes it and exits; then it runs again. The
    relation must still arrive: a copy that read "Soufflé has ended" only after its empty look gave
    up on it, and the file was lost (a real Soufflé run lost reachable.csv so, exit 0)."""
    import select as real_select

    from foonkb.datalog import souffle_binary

    held = {}

    class HeldUpPoller:
        def __init__(self) -> None:
            self.poller = real_select.poll()
            self.looks = 0

        def register(self, *args):  # type: ignore[no-untyped-def]
            self.poller.register(*args)

        def poll(self, timeout):  # type: ignore[no-untyped-def]
            self.looks += 1
            if self.looks == 1:  # an empty look, then held up until Soufflé has ended
                while "copies" not in held:
                    threading.Event().wait(0.01)
                held["copies"].stop.wait()
                return []
            return self.poller.poll(timeout)

    class Select:
        POLLIN, POLLHUP = real_select.POLLIN, real_select.POLLHUP
        poll = HeldUpPoller

    monkeypatch.setattr(souffle_binary, "select", Select)
    out = tmp_path / "out"
    out.mkdir()
    data = b"".join(b"%d\t%d\n" % (i, i + 1) for i in range(500))  # within one pipe buffer
    with _checked_outputs(out, ["reachable.csv"]) as (pipes, copies):
        held["copies"] = copies
        write_as_souffle_would(pipes, "reachable.csv", data).join()  # opened, written, closed
        copies.finish()  # Soufflé has exited
    assert (out / "reachable.csv").read_bytes() == data


@pytest.fixture
def small_disk(tmp_path):
    """A 64 KiB tmpfs: a real full disk."""
    with mounted_tmpfs(tmp_path / "disk", "size=64k") as mount:
        yield mount


def test_a_write_that_fails_is_an_error_naming_the_file(small_disk):
    data = b"x" * (256 * 1024)  # four times the disk
    with pytest.raises(OSError) as caught:
        with _checked_outputs(small_disk, ["rel.csv"]) as (pipes, copies):
            write_as_souffle_would(pipes, "rel.csv", data).join()  # the writer is never blocked
            copies.finish()
    assert caught.value.strerror == "No space left on device"
    assert caught.value.filename == str(small_disk / "rel.csv")


@pytest.mark.slow
@pytest.mark.skipif(souffle_path() is None, reason=NO_SOUFFLE)
def test_derive_stores_the_same_tables_with_either_engine(universal_db, tmp_path):
    tables = {}
    for engine in ("duckdb", "souffle"):
        db = tmp_path / f"{engine}.duckdb"
        shutil.copy(universal_db, db)
        assert derive(db, engine=engine).engine == engine
        con = duckdb.connect(str(db), read_only=True)
        tables[engine] = {t: sorted(con.execute(f'select * from "{t}"').fetchall()) for t in DERIVED_TABLES}
        con.close()
    assert tables["souffle"] == tables["duckdb"]
    assert all(tables["duckdb"][t] for t in ("reachable", "depth", "unit_depth"))


@pytest.mark.parametrize("engine", ENGINES)
def test_derive_with_a_full_temporary_folder_is_one_line_or_done(run, sample_db, tmp_path, small_disk, engine, monkeypatch):
    """The souffle engine passes facts and outputs through the temporary folder: full, derive fails
    in one line and the knowledge base is as it was. The embedded engine needs no temporary file
    for the sample, and derives."""
    from foonkb.datalog import compile_file
    from foonkb.derive.derive import rules_path

    # The Datalog parser (lark) keeps its tables in the temporary folder on first use: build it
    # first, so that what the folder holds afterwards is derive's doing alone.
    compile_file(rules_path())
    db = tmp_path / "kb.duckdb"
    shutil.copy(sample_db, db)
    before = db.read_bytes()
    (small_disk / "filler").write_bytes(b"\0" * max(0, shutil.disk_usage(small_disk).free - 4096))
    monkeypatch.setenv("TMPDIR", str(small_disk))
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", None)  # read TMPDIR again
    result = run("derive", "--db", db, "--engine", engine)
    if engine == "souffle":
        assert result.exit_code == 1, result.output
        assert result.output.count("\n") == 2 and "No space left on device" in result.output  # "deriving ...", the error
        assert db.read_bytes() == before
    else:
        assert result.exit_code == 0, result.output
        con = duckdb.connect(str(db), read_only=True)
        assert con.execute("select count(*) from depth").fetchall()[0][0] > 0
        con.close()
    assert sorted(os.listdir(small_disk)) == ["filler"]  # nothing left behind
