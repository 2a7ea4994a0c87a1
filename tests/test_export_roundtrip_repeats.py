"""`foonkb export` keeps an input (or output) a unit lists twice (issue 45): the universal FOON's
unit_written held 11,625 rows and 11,621 after a round trip through export and load. Both tests
failed before the fix (the export wrote each object once)."""

from __future__ import annotations

import duckdb
import pytest


def written(db) -> list[tuple]:
    """unit_written with each object as its readable text (ids may differ between files)."""
    con = duckdb.connect(str(db), read_only=True)
    try:
        return con.execute(
            "select w.unit_id, w.side, w.position, t.text from unit_written w join object_text t using (object_id) "
            "order by all"
        ).fetchall()
    finally:
        con.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(("output_format", "suffix"), [("foon", ".txt"), ("json", ".json")])
def test_an_input_written_twice_is_exported_twice(run, tmp_path, output_format, suffix):
    source = tmp_path / "twice.txt"
    source.write_text("//\nO\tegg\nS\twhole\nO\tegg\nS\twhole\nO\tbowl\nM\tcrack\nO\tegg\nS\tcracked\nO\tegg\nS\tcracked\n//\n")
    db, again = tmp_path / "kb.duckdb", tmp_path / "again.duckdb"
    assert run("load", source, "--db", db).exit_code == 0
    out = tmp_path / f"out{suffix}"
    assert run("export", "--db", db, "-f", output_format, "-o", out).exit_code == 0
    assert run("load", out, "--db", again).exit_code == 0
    assert len(written(db)) == 5
    assert written(again) == written(db)


@pytest.mark.slow
@pytest.mark.parametrize(("output_format", "suffix"), [("foon", ".txt"), ("json", ".json")])
def test_the_universal_foon_keeps_its_repeated_inputs_through_a_round_trip(run, universal_db, tmp_path, output_format, suffix):
    out, again = tmp_path / f"universal{suffix}", tmp_path / "again.duckdb"
    assert run("export", "--db", universal_db, "-f", output_format, "-o", out).exit_code == 0
    assert run("load", out, "--db", again).exit_code == 0
    before, after = written(universal_db), written(again)
    assert len(before) == len(after) == 11625
    assert after == before
