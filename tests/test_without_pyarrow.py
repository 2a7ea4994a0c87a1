"""pyarrow is optional (issue 25): load, derive, plan, sql, adapt (with what the cook brings, and
its CSV summary), your own Datalog with rows given from Python, and an answer as a relation all
run in an interpreter where ``import pyarrow`` fails; only ``Answer.to_arrow`` asks for it, saying
how to get it."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from test_adapt import kb_path, kitchen_folder  # noqa: F401 (the omelette knowledge base's fixtures)

REPO = Path(__file__).resolve().parents[1]

# Run before anything else in the child: any import of pyarrow, foonkb's or DuckDB's, fails.
BLOCK = "import sys; sys.modules['pyarrow'] = None\n"

SCRIPT = BLOCK + r'''
import json, shutil
from pathlib import Path
import foonkb
from foonkb.runtime.errors import FoonkbError
from foonkb.cli import main

work = Path(sys.argv[1])
answers = {}
def cli(*args):
    try:
        main([str(a) for a in args], standalone_mode=False)
        return 0
    except SystemExit as exit:
        return exit.code
answers["load"] = cli("load", REPO / "data", "--db", work / "foon.duckdb")
answers["derive"] = cli("derive", "--db", work / "foon.duckdb")
with foonkb.connect(work / "foon.duckdb") as kb:
    answer = kb.plan("scrambled eggs")
    answers["steps"] = len(answer.steps)
    answers["relation"] = kb.sql("select count(*) from (select * from steps)").fetchall()[0][0] if answer.to_relation() is not None else None
    answers["by"] = answer.to_relation("steps2").aggregate("count(*)").fetchall()[0][0]
    program = (".decl goal(o: number)\n.input goal\n.decl unit_outputs(unit_id: number, object_id: number)\n"
               ".input unit_outputs\n.decl made(o: number, u: number)\n.output made\nmade(o, u) :- goal(o), unit_outputs(u, o).\n")
    ids = [row[0] for row in kb.sql("select object_id from unit_outputs order by object_id limit 3").fetchall()]
    made = kb.datalog(program, goal=[(i,) for i in ids])["made"].fetchall()
    answers["datalog"] = len(made) > 0 and all(o in ids for o, _ in made)
    try:
        answer.to_arrow()
        answers["to_arrow"] = "worked"
    except FoonkbError as error:
        answers["to_arrow"] = str(error)
shutil.copy(sys.argv[2], work / "omelette.duckdb")
recipes = work / "recipes"
recipes.mkdir()
(recipes / "r1.json").write_text(json.dumps({"id": "r1", "type": "omelette", "ingredients": [
    {"object": "egg", "state": "cracked"}, {"object": "eggplant", "state": "chopped"}]}))
answers["adapt"] = cli("adapt", recipes, "--db", work / "omelette.duckdb", "-o", work / "adapted")
answers["csv"] = (work / "adapted" / "summary.csv").read_text().splitlines()[0]
answers["files"] = sorted(p.name for p in (work / "adapted").iterdir())
answers["r1"] = (work / "adapted" / "r1.txt").read_text()
print(json.dumps(answers))
'''


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_main_work_needs_no_pyarrow(kb_path, tmp_path):  # noqa: F811
    script = SCRIPT.replace("REPO / ", f"Path({str(REPO)!r}) / ")
    done = subprocess.run(
        [sys.executable, "-c", script, str(tmp_path), str(kb_path)], capture_output=True, text=True, cwd=tmp_path, timeout=600
    )
    assert done.returncode == 0, done.stderr[-3000:]
    answers = json.loads(done.stdout.strip().splitlines()[-1])
    assert answers["load"] in (0, None) and answers["derive"] in (0, None)
    assert answers["steps"] > 0 and answers["relation"] == answers["steps"] == answers["by"]
    assert answers["datalog"] is True
    assert answers["to_arrow"] == "to_arrow needs pyarrow: pip install -e '.[notebook]' (to_relation needs nothing more)"
    assert answers["adapt"] in (0, None)
    assert answers["csv"].startswith("type,")
    assert answers["files"] == ["r1.txt", "recipes.csv", "summary.csv"]
    # eggplant, unknown to the FOON, is brought and chopped as its nearest kind is (rules/analogy.dl,
    # whose facts came in as rows bound from Python)
    assert "# the cook brings (listed, and not to be had from the kitchen): eggplant (whole)" in answers["r1"]
    assert "cloned from unit 5: eggplant in the place of tomato (by analogy)" in answers["r1"]


def test_the_block_is_real():
    """The child's block does stop pyarrow (so the test above proves something)."""
    done = subprocess.run([sys.executable, "-c", BLOCK + "import pyarrow"], capture_output=True, text=True)
    assert done.returncode != 0 and "ModuleNotFoundError" in done.stderr
