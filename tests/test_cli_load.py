"""The load, facts and stats commands on the bundled sample corpus and on the universal FOON."""

from __future__ import annotations

import duckdb
import pytest
from conftest import DATA, FOON, VECTORS, need_shared
from foonkb.loader import FACT_RELATIONS


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_sample_corpus_loads_all_forms(run, tmp_path):
    db = tmp_path / "sample.duckdb"
    result = run("load", DATA, "--db", db)
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(db), read_only=True)
    forms = dict(con.execute("select form, count(*) from sources group by all").fetchall())
    assert forms == {"text": 4, "json": 1}
    assert con.execute("select count(*) from units").fetchall()[0][0] >= 15
    # the seed's Fig. 1 unit is there, exactly as printed
    fig1 = con.execute(
        """
        select count(*) from units u
        where motion = 'cut'
          and (select list(o.label order by o.label) from unit_inputs i join objects o using (object_id)
               where i.unit_id = u.unit_id) = ['cutting board', 'knife', 'sweet potato']
        """
    ).fetchall()[0][0]
    assert fig1 == 1
    assert con.execute("select count(*) from goals where in_foon").fetchall()[0][0] == 5


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_every_file_path_is_stored_absolute_whichever_folder_the_load_ran_in(run, tmp_path, monkeypatch):
    """Issue 25: sources.path (and the side files' paths) mean the file from anywhere, not only
    from where the load ran; an append from another folder keeps them so."""
    import os
    import shutil

    shutil.copytree(DATA, tmp_path / "corpus")
    (tmp_path / "elsewhere").mkdir()
    shutil.move(tmp_path / "corpus" / "recipes" / "tea.txt", tmp_path / "elsewhere" / "tea.txt")
    monkeypatch.chdir(tmp_path)
    assert run("load", "corpus", "--db", "kb.duckdb").exit_code == 0
    monkeypatch.chdir(tmp_path / "elsewhere")
    assert run("load", "tea.txt", "--db", "../kb.duckdb", "--append").exit_code == 0
    con = duckdb.connect(str(tmp_path / "kb.duckdb"), read_only=True)
    try:
        recipes = [p for (p,) in con.execute("select path from sources order by source_id").fetchall()]
        expected = sorted(str(p) for p in (tmp_path / "corpus" / "recipes").iterdir())
        assert recipes == expected + [str(tmp_path / "elsewhere" / "tea.txt")]
        side = dict(con.execute("select role, path from sidecars").fetchall())
        assert side == {
            "goals": str(tmp_path / "corpus" / "goal_nodes.json"),
            "kitchen": str(tmp_path / "corpus" / "kitchen.json"),
            "motions": str(tmp_path / "corpus" / "motion.txt"),
            "utensils": str(tmp_path / "corpus" / "utensils.txt"),
        }
        listed = con.execute("select distinct source from kitchen_items union select distinct source from goals").fetchall()
        assert sorted(listed) == [(side["goals"],), (side["kitchen"],)]
        assert all(os.path.isfile(p) for p in recipes + list(side.values()))
    finally:
        con.close()


def test_stats_reports_counts(run, sample_db):
    result = run("stats", "--db", sample_db)
    assert result.exit_code == 0
    lines = dict(line.rsplit(None, 1) for line in result.output.splitlines())
    assert lines["units"] == "20" and lines["recipes"] == "5" and lines["goals in foon"] == "5"


def test_facts_export_matches_the_vector_inputs(run, universal_db, tmp_path):
    out = tmp_path / "facts"
    result = run("facts", "--db", universal_db, "--out", out)
    assert result.exit_code == 0
    assert sorted(p.stem for p in out.glob("*.facts")) == sorted(FACT_RELATIONS)
    kitchen = {int(x) for x in (out / "kitchen.facts").read_text().split()}
    have = {int(x) for x in (VECTORS / "chain_universal_foon" / "have.facts").read_text().split()}
    assert kitchen == have  # the one kitchen item no unit or goal mentions is left out
    rows = [line.split("\t") for line in (out / "object.facts").read_text().splitlines()]
    assert all(len(r) == 3 for r in rows) and len(rows) == 4306
    # -o is --out, as -o names where the output goes in every command
    short = tmp_path / "short"
    assert run("facts", "--db", universal_db, "-o", short).exit_code == 0
    assert {p.name: p.read_bytes() for p in short.iterdir()} == {p.name: p.read_bytes() for p in out.iterdir()}


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_reload_replaces_content(run, tmp_path):
    need_shared()
    db = tmp_path / "kb.duckdb"
    assert run("load", DATA, "--db", db).exit_code == 0
    assert run("load", FOON / "universal" / "FOON.txt", "--db", db).exit_code == 0
    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select count(*) from units").fetchall() == [(2376,)]


def test_every_command_has_help(run):
    from foonkb.cli import main

    assert set(main.commands) >= {"load", "facts", "stats", "datalog", "derive", "plan", "validate", "paper-table", "sql", "report"}
    for command in main.commands:
        result = run(command, "--help")
        assert result.exit_code == 0 and "Usage:" in result.output, command
        assert len(result.output.splitlines()) > 4, command  # a description, not only the usage line


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_derive_on_the_sample(run, sample_db, tmp_path):
    import shutil

    db = tmp_path / "s.duckdb"
    shutil.copy(sample_db, db)
    result = run("derive", "--db", db, "--engine", "duckdb")
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(db), read_only=True)
    unreachable = con.execute(
        "select label from goals where object_id not in (select object_id from reachable) order by label"
    ).fetchall()
    assert unreachable == [("lemonade",)]
    missing = con.execute(
        "select o.label from missing m join objects o using (object_id)"
    ).fetchall()
    assert missing == [("juicer",)]


@pytest.mark.parametrize("command", ["datalog", "derive"])
def test_datalog_commands_have_help(run, command):
    result = run(command, "--help")
    assert result.exit_code == 0 and "--engine" in result.output


def test_os_error_without_a_file_name_reads_cleanly(run, tmp_path, monkeypatch):
    import foonkb.loader

    def fail(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(foonkb.loader, "load", fail)
    result = run("load", DATA, "--db", tmp_path / "x.duckdb")
    assert result.exit_code == 1
    assert result.stderr.strip() == "foonkb: No space left on device"


@pytest.mark.parametrize("progress", [True, False])
def test_a_step_of_the_load_that_reports_nothing_is_shown_once_it_runs_long(progress, capsys, monkeypatch):
    """Normalising and writing are one SQL script each, with nothing to count: their line (name
    and elapsed time) must still appear once the step passes the delay, and only with progress."""
    import time

    from foonkb.runtime import progress as stages

    monkeypatch.setattr(stages, "STEP_DELAY", 0.05)
    with stages.step("normalising", progress):
        time.sleep(0.5)
    shown = capsys.readouterr().err
    assert ("normalising: 00:00" in shown) is progress, shown


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("progress", [True, False])
def test_the_parsing_bar_appears_before_the_first_batch_is_parsed(progress, capsys, monkeypatch, tmp_path):
    """Issue 25: a 200x load showed its first bar at 7 s, when the SQL parser's first 64 MB batch
    was done; the bar now shows once the delay passes, at 0 bytes, and its clock runs."""
    import time

    import duckdb as db
    from foonkb.loader import text_sql
    from foonkb.loader.stage import create_staging, stage_foon_paths

    from foonkb.runtime import progress as stages

    parse = text_sql.stage_text_files

    def slow_first_batch(con, files, progress):  # type: ignore[no-untyped-def]
        time.sleep(0.5)  # the first batch, parsing: no update yet
        return parse(con, files, progress)

    monkeypatch.setattr(stages, "STEP_DELAY", 0.05)
    monkeypatch.setattr(text_sql, "stage_text_files", slow_first_batch)
    con = db.connect()
    create_staging(con)
    stage_foon_paths(con, [DATA / "recipes" / "tea.txt"], progress=progress)
    shown = capsys.readouterr().err
    assert ("parsing:   0%" in shown) is progress, shown
    assert con.execute("select count(*) from staged_units").fetchone()[0] > 0
