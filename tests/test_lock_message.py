"""A knowledge base in use by another process (issue 45): the message says what the holder does.
A reader that blocked a writer was said to hold the file "for writing"; the test failed before."""

from __future__ import annotations

import shutil
import subprocess
import sys

import pytest


def _held(db, read_only: bool) -> subprocess.Popen[str]:
    holder = subprocess.Popen(
        [sys.executable, "-c", (f"import duckdb, time; c = duckdb.connect({str(db)!r}, read_only={read_only}); "
                                "print('held', flush=True); time.sleep(60)")],
        stdout=subprocess.PIPE, text=True,
    )
    assert holder.stdout is not None and holder.stdout.readline() == "held\n"
    return holder


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_reader_that_blocks_a_writer_is_said_to_read(run, sample_db, tmp_path):
    db = tmp_path / "held.duckdb"
    shutil.copy(sample_db, db)
    holder = _held(db, read_only=True)
    try:
        result = run("sql", "create table note(x int)", "--write", "--db", db)
        assert result.exit_code == 1 and result.output.count("\n") == 1
        assert result.output == (
            f"foonkb: {db}: in use by another process ({result.output.split('(', 1)[1].split(',')[0]}, PID {holder.pid}), "
            "which has it open for reading; this command writes, which needs it alone: close the database there "
            "(a notebook's kb.close()), then run this again\n"
        )
        assert run("stats", "--db", db).exit_code == 0  # readers share the file
    finally:
        holder.kill()
        holder.wait()


def test_a_writer_is_said_to_write_whatever_the_command_asks(run, sample_db, tmp_path):
    db = tmp_path / "held.duckdb"
    shutil.copy(sample_db, db)
    holder = _held(db, read_only=False)
    try:
        for command in (["stats"], ["sql", "create table note(x int)", "--write"]):
            result = run(*command, "--db", db)
            assert result.exit_code == 1 and result.output.count("\n") == 1
            assert f"PID {holder.pid}), which holds it for writing: close the database there" in result.output
    finally:
        holder.kill()
        holder.wait()
