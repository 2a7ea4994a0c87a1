"""`foonkb plan` and `paper-table` on the bundled data/ and on hand-made corpora with odd names."""

from __future__ import annotations

import json
import re

import duckdb
import pytest
from foonkb.loader import load

import foonkb
from foonkb.derive.derive import derive


def motions_of(foon_text: str) -> list[str]:
    return [line.split("\t")[1] for line in foon_text.splitlines() if line.startswith("M\t")]


def test_plan_prints_a_tree_that_replays(run, sample_derived_db, tmp_path):
    result = run("plan", "scrambled eggs", "--db", sample_derived_db)
    assert result.exit_code == 0, result.output
    assert "replays from the kitchen (checked)" in result.stderr
    path = tmp_path / "eggs.txt"
    path.write_text(result.stdout)
    checked = run("validate", path, "--db", sample_derived_db, "--goal", "scrambled eggs")
    assert checked.exit_code == 0, checked.output


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_h1_and_h2_choose_differently_on_the_sample(run, sample_derived_db):
    h1 = motions_of(run("plan", "scrambled eggs", "--db", sample_derived_db, "-s", "h1").stdout)
    h2 = motions_of(run("plan", "scrambled eggs", "--db", sample_derived_db, "-s", "h2").stdout)
    # data/motion.txt: beat 0.85 beats whisk 0.6; stir with milk 0.9 beats scramble 0.4.
    assert "beat" in h1 and "whisk" not in h1
    assert "whisk" not in h2 or "beat" not in h2
    assert h1 != h2


def test_a_dish_the_kitchen_cannot_make_is_explained(run, sample_derived_db, tmp_path):
    out = tmp_path / "lemonade.txt"
    result = run("plan", "lemonade", "--db", sample_derived_db, "-o", out)
    assert result.exit_code == 1
    assert "cannot be made from this kitchen" in result.stdout
    assert (
        "Fewest kitchen additions that make it reachable (1 object); add any one of these 2:\n"
        "  juicer\n  lemon juice (liquid) in [juicer]\n"
    ) in result.stdout
    assert not out.exists()
    document = json.loads(run("plan", "lemonade", "--db", sample_derived_db, "-f", "json").stdout)
    assert document["status"] == "cannot be made" and document["steps"] == []
    assert document["fewest_additions"][0] == [{"object_id": 1, "label": "juicer", "states": [], "ingredients": [], "container": None}]
    assert len(document["fewest_additions"]) == 2


def test_dot_draws_numbered_steps_and_the_goal_and_kitchen_items_marked(run, sample_derived_db):
    dot = run("plan", "tea", "--db", sample_derived_db, "-f", "dot").stdout
    assert dot.startswith("digraph ")
    steps = [line.split('"')[1] for line in dot.splitlines() if re.match(r"    s\d+ \[", line)]
    assert steps == ["1. fill\\n0.70", "2. boil\\n0.60", "3. pour\\n0.90"]  # data/motion.txt's rates
    goal = [line for line in dot.splitlines() if "peripheries=2" in line and "legend" not in line]
    assert len(goal) == 1 and 'label="tea (brewed) in [mug]"' in goal[0]
    kitchen = [line for line in dot.splitlines() if '#c6e5b1' in line and "legend" not in line]
    assert len(kitchen) == 4  # water in the faucet, the stove, the mug with its tea bag and the tea bag
    assert "shape=circle" not in dot and " -> s1;" in dot and "s1 -> " in dot


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_all_writes_one_file_per_goal_and_strategy(run, sample_derived_db, tmp_path):
    result = run("plan", "--all", "--db", sample_derived_db, "-o", tmp_path / "plans")
    assert result.exit_code == 0, result.output
    files = {p.name for p in (tmp_path / "plans").iterdir()}
    # lemonade has no tree under idfs, h1, h2 and the three optimal strategies; paper ones write one
    assert len(files) == 4 * 6 + 5 * 3
    assert "lemonade.paper-h1.txt" in files and "lemonade.h1.txt" not in files
    # Every smallest set of additions is listed, not only the last one.
    assert result.output.count("      lemon juice (liquid) in [juicer]\n") == 6  # idfs, h1, h2 and the optimal three
    assert result.output.count("      juicer\n") == 6
    assert not any(name.endswith(".partial") for name in files)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_goal_errors_are_one_line(run, sample_derived_db):
    unknown = run("plan", "pancakes", "--db", sample_derived_db)
    assert unknown.exit_code == 1
    assert unknown.output.startswith("foonkb: goal: nothing is labelled 'pancakes' (goals: lemonade, salad,")
    egg = run("plan", "egg", "--db", sample_derived_db)  # several FOON objects are eggs
    assert egg.exit_code == 1 and "give the goal by its object id, or as a JSON object" in egg.output
    ids = re.findall(r"object (\d+): egg", egg.output)
    assert len(ids) >= 2  # each candidate with its id, which plan then takes
    by_id = run("plan", ids[0], "--db", sample_derived_db, "-f", "json")
    assert by_id.exit_code == 0 and json.loads(by_id.stdout)["goal"]["label"] == "egg"
    # {"object_id": N} is the same goal, on the command line and in the API
    as_json = run("plan", json.dumps({"object_id": int(ids[0])}), "--db", sample_derived_db, "-f", "json")
    assert as_json.exit_code == 0 and json.loads(as_json.stdout) == json.loads(by_id.stdout)
    with foonkb.connect(sample_derived_db, read_only=True) as kb:
        assert kb.plan({"object_id": int(ids[0])}).tree.goal.object_id == kb.plan(int(ids[0])).tree.goal.object_id == int(ids[0])
    not_a_number = run("plan", '{"object_id": "egg"}', "--db", sample_derived_db)
    assert not_a_number.exit_code == 1
    assert not_a_number.output == "foonkb: goal: object_id is a whole number (an object of the knowledge base), not 'egg'\n"
    assert run("plan", "tea", "--all", "--db", sample_derived_db).exit_code == 2
    assert run("plan", "--db", sample_derived_db).exit_code == 2
    bad_json = run("plan", '{"label": ', "--db", sample_derived_db)
    assert bad_json.exit_code == 1 and "invalid JSON" in bad_json.output


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_paper_table_on_the_sample(run, sample_derived_db):
    result = run("paper-table", "--db", sample_derived_db)
    assert result.exit_code == 0
    assert "Table 1" in result.output and "Table 2" in result.output
    lemonade = [line for line in result.output.splitlines() if line.startswith("| lemonade")]
    assert lemonade[-3].count("cannot be made") == 3  # foonkb's strategies: idfs, h1, h2
    assert lemonade[-2].endswith("| cannot be made |")  # greedy against optimal: no optimum
    assert lemonade[-1].count("cannot be made") == 2  # with a human helper, at P = 0.5 and 0.9
    tea = [line for line in result.output.splitlines() if line.startswith("| tea")][-1]
    assert [cell.strip() for cell in tea.split("|")[2:-1]] == ["1", "1", "0.63", "2", "2", "0.9"]


ODD_LABELS = ['chef\'s "special" sauce', "crème brûlée, torched", "pão de queijo", "x'); drop table units; --"]


@pytest.fixture(scope="module")
def odd_db(tmp_path_factory):
    """A corpus whose labels have quotes, commas, unicode, spaces and SQL in them."""
    folder = tmp_path_factory.mktemp("odd")
    blocks = []
    kitchen = [{"label": "spoon"}]
    goals = []
    for number, label in enumerate(ODD_LABELS):
        raw = {"label": f"raw {label}", "states": ["raw"], "container": "pot"}
        kitchen.append(raw)
        goals.append({"label": label, "states": ["done"], "container": "pot"})
        blocks.append(f"O\traw {label}\nS\traw\nS\tin\t[pot]\nO\tspoon\nM\tstir {number}\nO\t{label}\nS\tdone\nS\tin\t[pot]\n//\n")
    (folder / "odd.txt").write_text("//\n" + "".join(blocks), encoding="utf-8")
    (folder / "kitchen.json").write_text(json.dumps(kitchen, ensure_ascii=False), encoding="utf-8")
    (folder / "goal_nodes.json").write_text(json.dumps(goals, ensure_ascii=False), encoding="utf-8")
    db = folder / "odd.duckdb"
    load([folder], db)
    derive(db, engine="duckdb")
    return db


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("label", ODD_LABELS)
def test_odd_goal_labels_plan_by_label_and_by_json(run, odd_db, label):
    result = run("plan", label, "--db", odd_db)
    assert result.exit_code == 0, result.output
    assert f"O\t{label.lower()}\n" in result.stdout
    as_json = json.dumps({"label": label, "states": ["done"], "container": "pot"}, ensure_ascii=False)
    by_json = run("plan", as_json, "--db", odd_db, "-f", "json")
    assert by_json.exit_code == 0, by_json.output
    assert json.loads(by_json.stdout)["goal"]["label"] == label.lower()
    assert run("plan", label + "'", "--db", odd_db).exit_code == 1  # no such goal, and no SQL error


def test_the_units_table_survives_the_sql_in_a_label(run, odd_db):
    result = run("stats", "--db", odd_db)
    assert "units" in result.output and result.exit_code == 0


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_dash_is_standard_output(run, sample_derived_db, tmp_path, monkeypatch):
    """-o - writes to standard output, never a file named '-' (plan, view, adapt); a folder's
    outputs cannot go there."""
    monkeypatch.chdir(tmp_path)
    to_stdout = run("plan", "tea", "-o", "-", "-f", "json", "--db", sample_derived_db)
    assert to_stdout.exit_code == 0 and json.loads(to_stdout.stdout)["units"] == 3
    assert to_stdout.stdout == run("plan", "tea", "-f", "json", "--db", sample_derived_db).stdout
    page = run("view", "tea", "-o", "-", "--db", sample_derived_db)
    assert page.exit_code == 0 and page.stdout.startswith("<!DOCTYPE html>")
    refused = run("plan", "--all", "-o", "-", "--db", sample_derived_db)
    assert refused.exit_code == 2 and "give -o FOLDER, not standard output" in refused.stderr
    assert not (tmp_path / "-").exists()


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_plan_all_keeps_standard_output_for_data(sample_derived_db, tmp_path):
    """--all: a line per goal and strategy on stderr, nothing on stdout; --quiet leaves the count."""
    import subprocess
    import sys
    from pathlib import Path

    foonkb_program = Path(sys.executable).parent / "foonkb"
    base = [str(foonkb_program), "plan", "--all", "-s", "idfs", "--db", str(sample_derived_db)]
    loud = subprocess.run([*base, "-o", str(tmp_path / "a")], capture_output=True, text=True, check=False)
    quiet = subprocess.run([*base, "-o", str(tmp_path / "b"), "--quiet"], capture_output=True, text=True, check=False)
    assert loud.returncode == quiet.returncode == 0 and loud.stdout == quiet.stdout == ""
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    goals = con.execute("select count(*) from goals").fetchone()[0]
    con.close()
    assert sum("[idfs]" in line for line in loud.stderr.splitlines()) == goals
    assert quiet.stderr.splitlines()[-1].startswith("wrote ") and "[idfs]" not in quiet.stderr
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == sorted(p.name for p in (tmp_path / "b").iterdir())


def test_stats_as_json_and_csv_for_pipes(run, sample_derived_db):
    table = run("stats", "--db", sample_derived_db).stdout
    as_json = json.loads(run("stats", "--db", sample_derived_db, "--format", "json").stdout)
    csv_lines = run("stats", "--db", sample_derived_db, "-f", "csv").stdout.splitlines()
    assert len(as_json) == 1 and as_json[0]["units"] == 20 and as_json[0]["goals"] == 5
    assert csv_lines[0].split(",") == list(as_json[0]) and csv_lines[1].split(",") == [str(v) for v in as_json[0].values()]
    assert [line.split()[-1] for line in table.splitlines()] == [str(v) for v in as_json[0].values()]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_docs_planning_lists_every_key_of_plans_json(run, sample_derived_db):
    """docs/planning.md's list of plan -f json's keys is complete and holds nothing plan does not
    write: a tree, a dish that cannot be made, a plan with a human helper (and the bound of an
    optimum not proven, written where answer.py names it)."""
    from conftest import REPO

    text = (REPO / "docs" / "planning.md").read_text(encoding="utf-8")
    listed = text[text.index("`json` (`{\"goal\""):text.index("so `validate` reads it back")]
    documented = set(re.findall(r'"([a-z_]+)"', listed))
    seen: set[str] = set()
    for args in (("tea",), ("lemonade",), ("tea", "-s", "with-human", "--success", "0.01")):
        document = json.loads(run("plan", *args, "--db", sample_derived_db, "-f", "json").stdout)
        seen |= set(document) | {key for step in document["steps"] for key in step}
    assert seen <= documented and documented - seen == {"bound"}
    assert 'document["bound"]' in (REPO / "foonkb" / "render" / "answer.py").read_text()
