"""bench/paper_workload.py's pairing with the paper's tool: its files are read from a checkout or a
git directory, it runs in a folder of its own on shared/foon/universal's files, and a run that does
not write the 25 x 4 task trees is refused rather than timed. A stand-in tool plays the paper's
(the real one is not kept here: `fetch github:ryanstapf/FOONSearch` brings it)."""

from __future__ import annotations

import subprocess
import sys

import pytest
from conftest import FOON, REPO, need_shared

sys.path.insert(0, str(REPO / "bench"))
from paper_workload import (
    FLOOR,
    PAPER_TOOL_DATA,
    REPLAY,
    costliest_statements,
    paper_tool_sources,
    record_workload,
    run_paper_tool,
)

STAND_IN = {
    "FOON_class.py": "",
    "preprocess.py": (
        "def create_graph(foon_file='FOON.txt'):\n"
        "    open('FOON.pkl', 'w').write(str(len(open(foon_file).read().split('//'))))\n"
    ),
    "search_Main.py": (
        "import json\n"
        "for name in {data!r}:\n"
        "    open(name)\n"  # every data file is there
        "goals = json.load(open('goal_nodes.json'))\n"
        "for search in range({searches}):\n"
        "    for goal in goals:\n"
        "        open(f'output_{{search}}_{{goal[\"label\"]}}.txt', 'w').write(open('FOON.pkl').read())\n"
    ),
}


def stand_in(folder, searches=4):
    folder.mkdir()
    for name, text in STAND_IN.items():
        (folder / name).write_text(text.format(data=PAPER_TOOL_DATA, searches=searches))
    return folder


def test_the_tool_is_read_from_a_checkout_or_a_git_directory(tmp_path):
    checkout = stand_in(tmp_path / "checkout")
    from_checkout = paper_tool_sources(checkout)
    assert set(from_checkout) == set(STAND_IN)
    subprocess.run(["git", "init", "-q", str(checkout)], check=True)
    subprocess.run(["git", "-C", str(checkout), "add", "."], check=True)
    subprocess.run(
        ["git", "-C", str(checkout), "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "tool"], check=True
    )
    assert paper_tool_sources(checkout / ".git") == from_checkout
    assert paper_tool_sources(tmp_path / "absent") is None
    (tmp_path / "other").mkdir()
    with pytest.raises(SystemExit, match="neither a checkout nor a git directory"):
        paper_tool_sources(tmp_path / "other")


def test_a_run_is_timed_only_when_it_writes_the_hundred_trees(tmp_path):
    need_shared()
    seconds = run_paper_tool(paper_tool_sources(stand_in(tmp_path / "tool")), FOON / "universal")
    assert set(seconds) == {"preprocess", "searches", "whole"}
    assert seconds["whole"] == seconds["preprocess"] + seconds["searches"] > 0
    with pytest.raises(SystemExit, match="wrote 75 task-tree files, not 25 goals x 4 searches = 100"):
        run_paper_tool(paper_tool_sources(stand_in(tmp_path / "short", searches=3)), FOON / "universal")


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_floor_writes_every_table_of_the_finished_knowledge_base(tmp_path):
    """FLOOR, DuckDB's own share of the workload, copies every table of a finished knowledge base
    (here data/'s, loaded and derived) into a new file and times it in stages."""
    import json

    import duckdb
    from conftest import DATA

    import foonkb

    finished = tmp_path / "finished.duckdb"
    with foonkb.connect(finished) as kb:
        kb.load(DATA)
        kb.derive()
    con = duckdb.connect(str(finished), read_only=True)
    tables = con.execute("select count(*) from duckdb_tables()").fetchall()[0][0]
    con.close()
    from foonkb.runtime.database import STORAGE_VERSION

    printed = subprocess.run([sys.executable, "-c", FLOOR, str(finished), STORAGE_VERSION], capture_output=True, text=True, check=True)
    stages = json.loads(printed.stdout)
    assert list(stages) == ["import and create", f"write its {tables} tables", "checkpoint and close", "whole process"]
    assert tables == 36 and stages["whole process"] >= sum(stages[s] for s in list(stages)[:3])


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_replay_of_the_noted_statements_does_the_workloads_work(tmp_path):
    """REPLAY, foonkb's statements alone, runs every statement the workload ran on data/ (noted by
    record_workload, parameters as bound) in a fresh process that imports DuckDB only, and ends with
    a file holding exactly what foonkb's own run left: the same tables, row for row. A statement
    the recording missed, or one replayed with other parameters, would leave a table different."""
    import datetime
    import json
    import pickle

    import duckdb
    from conftest import DATA

    from foonkb.runtime.database import STORAGE_VERSION

    finished, statements = record_workload(DATA, tmp_path)
    replayed = tmp_path / "replayed.duckdb"
    printed = subprocess.run(
        [sys.executable, "-c", REPLAY, str(statements), str(replayed), STORAGE_VERSION], capture_output=True, text=True, check=True
    )
    stages, each = map(json.loads, printed.stdout.splitlines())

    def contents(path):
        con = duckdb.connect(str(path), read_only=True)
        names = [n for (n,) in con.execute("select table_name from duckdb_tables() order by all").fetchall()]
        # every value but when derive ran (the derivation table's timestamp: the replay runs later)
        tables = {
            name: sorted((tuple(v for v in row if not isinstance(v, datetime.datetime)) for row in
                          con.execute(f'select * from "{name}"').fetchall()), key=repr)
            for name in names
        }
        con.close()
        return tables

    made, again = contents(finished), contents(replayed)
    assert len(made) == 36 and made["units"] and made["depth"] and made["choice"]  # loaded, derived, chosen
    assert again == made
    noted = pickle.loads(statements.read_bytes())
    counted = {kind for kind, *_ in noted}
    assert counted <= {"stage", "cursor", "close", "execute", "executemany", "view"} and "cursor" in counted
    keys = list(stages)
    assert keys[0] == "import and create" and keys[-2:] == ["close", "whole process"]
    assert [key.split(":")[0] for key in keys[1:6]] == ["load", "derive", "plans paper-idfs", "plans paper-h1", "plans paper-h2"]
    assert sum(int(key.split(": ")[1].split()[0]) for key in keys[1:6]) == sum(
        kind in ("execute", "executemany", "view") for kind, *_ in noted
    )
    assert stages["whole process"] >= sum(stages[key] for key in keys[:-1])
    assert len(each) == len(noted) and sum(each) <= stages["whole process"]
    costliest = costliest_statements(noted, [each, each])
    assert len(costliest) == 10 and [row[0] for row in costliest] == sorted((row[0] for row in costliest), reverse=True)
    assert {row[1] for row in costliest} <= {"load", "derive", "plans paper-idfs", "plans paper-h1", "plans paper-h2", "close"}
