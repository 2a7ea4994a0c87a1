"""The CLI as a layer over the API (issue 42, item 2): plan's --success and --human-rate are click
parameter types with the API's one-line errors; one side-file record, one validate; each command
module reaches the stages through :class:`foonkb.api.KnowledgeBase` and the API's helpers only."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import pytest
from test_api_folders import plans_db  # noqa: F401  (the fixture: data/ loaded and derived)

from foonkb.cli import main
from foonkb.cli.common import Probability

REPO = Path(__file__).resolve().parent.parent


def option(command: str, name: str):  # type: ignore[no-untyped-def]
    (found,) = [p for p in main.commands[command].params if name in getattr(p, "opts", ())]
    return found


def test_success_and_human_rate_are_probability_types():
    assert isinstance(option("plan", "--success").type, Probability)
    assert isinstance(option("plan", "--human-rate").type, Probability)
    success = option("plan", "--success").type
    assert success.convert("0.9", None, None) == Fraction(9, 10)
    assert success.convert("1/3", None, None) == Fraction(1, 3)
    assert option("plan", "--human-rate").type.convert("0", None, None) == 0


@pytest.mark.parametrize(("args", "message"), [
    (["--success", "abc"], "the success threshold (--success): 'abc' is not a number"),
    (["--success", "0"], "the success threshold (--success): give a probability above 0 and at most 1, not 0"),
    (["--success", "1.5"], "the success threshold (--success): give a probability above 0 and at most 1, not 1.5"),
    (["--human-rate", "2"], "the human's rate (--human-rate): give a probability from 0 to 1, not 2"),
    (["--human-rate", "x"], "the human's rate (--human-rate): 'x' is not a number"),
])
def test_a_bad_probability_is_refused_as_the_options_are_read(run, tmp_path, args, message):
    # Read with the options, before the command opens anything: the knowledge base is not there.
    done = run("plan", "tea", "--db", tmp_path / "absent.duckdb", "-s", "with-human", *args)
    assert (done.exit_code, done.stdout, done.stderr) == (1, "", f"foonkb: {message}\n")
    assert list(tmp_path.iterdir()) == []


def test_the_side_files_of_a_load_are_one_record_built_once():
    from foonkb.loader import Sidecars

    given = Sidecars.named(kitchen="k.json", goals=None, utensils="", motions=None, dishes=None,
                           default_ingredients=None, ingredient_mapping="m.json")
    assert given == Sidecars(kitchen=Path("k.json"), ingredient_mapping=Path("m.json"))
    sources = {p.name: p.read_text(encoding="utf-8") for p in (REPO / "foonkb").rglob("*.py")}
    assert [name for name, text in sources.items() if "Sidecars(" in text] == []  # only Sidecars.named


def test_validate_is_one_function_for_the_cli_and_the_api():
    # foonkb.validation.replay_tree takes each step once; the API's method and the command call it.
    one = (REPO / "foonkb" / "validation.py").read_text(encoding="utf-8")
    faces = [(REPO / "foonkb" / "api.py").read_text(encoding="utf-8"), (REPO / "foonkb" / "cli" / "plan.py").read_text(encoding="utf-8")]
    for step in ("check_replayable", "kitchen_from_database", "kitchen_from_file", "goal_from_text", "brought_kitchen"):
        assert one.count(f"{step}(") == 1, step
        assert all(step not in face for face in faces), step
    assert all("replay_tree(" in face for face in faces)


@pytest.mark.slow  # loads and derives data/
def test_validate_through_the_api_is_what_the_command_prints(run, plans_db, tmp_path):  # noqa: F811
    import foonkb

    tree = tmp_path / "tea.txt"
    assert run("plan", "tea", "--db", plans_db, "-o", tree).exit_code == 0
    done = run("validate", tree, "--db", plans_db, "--goal", "scrambled eggs")
    with foonkb.connect(plans_db, read_only=True) as kb:
        result = kb.validate(tree, "scrambled eggs")
    from foonkb.plan.replay import report

    assert done.exit_code == 1 and not result.ok
    assert done.stdout == "".join(f"{line}\n" for line in report(result, str(tree)))


# What only the API does now: the commands call KnowledgeBase (kb.goal, kb.plan, kb.write_plans,
# kb.derive, kb.adapter, kb.validate) instead of building planners, goals and adapters themselves.
BUILT_BY_THE_API = (
    "Planner(", "parse_goal", "answer_many", "write_plan_folder", "derive_into", "options.adapter(",
    "kitchen_from_database", "check_replayable", "goal_from_text", "Sidecars(", "open_planner", "goal_of(",
)


@pytest.mark.parametrize("module", sorted(p.name for p in (REPO / "foonkb" / "cli").glob("*.py")))
def test_no_command_builds_what_the_api_builds(module):
    text = (REPO / "foonkb" / "cli" / module).read_text(encoding="utf-8")
    assert [name for name in BUILT_BY_THE_API if name in text] == []


@pytest.mark.slow  # loads and derives data/
def test_the_commands_knowledge_base_reads_the_stale_mark_not_the_fingerprint(tmp_path, monkeypatch):
    import foonkb
    from foonkb.runtime import freshness

    db = tmp_path / "d.duckdb"
    stages: list[str] = []
    with foonkb.connect(db) as kb:
        kb.load(REPO / "data")
        kb.derive(engine="duckdb", progress=stages.append)  # derive's stage lines, as the command's
        goal = kb.goal("tea")
        assert (goal.obj.label, goal.object_id) == ("tea", kb.goal(str(goal.object_id)).object_id)
    assert stages[:2] == ["evaluating reachability.dl (duckdb)", "storing the derived tables"]
    scans = []
    real = freshness.base_fingerprint
    monkeypatch.setattr(freshness, "base_fingerprint", lambda con: scans.append(1) or real(con))
    from foonkb.api import KnowledgeBase
    from foonkb.runtime.database import open_database

    con = open_database(db)
    command = KnowledgeBase(con, str(db), owns_connection=False, command=True)
    assert command.plan("tea").status == "valid" and command.planner is command.planner
    assert scans == []  # no full scan for the command
    notebook = KnowledgeBase(con, str(db), owns_connection=False)
    assert notebook.plan("tea").steps == command.plan("tea").steps
    assert scans  # the notebook's knowledge base checks the fingerprint
    con.close()


@pytest.mark.slow  # loads and derives data/
def test_stats_prints_what_kb_stats_gives(run, plans_db):  # noqa: F811
    import json

    import foonkb

    with foonkb.connect(plans_db, read_only=True) as kb:
        stats = kb.stats()
        markdown = kb._repr_markdown_()
    done = run("stats", "--db", plans_db, "-f", "json")
    assert done.exit_code == 0 and json.loads(done.stdout) == [stats]
    assert list(stats)[:1] == ["units"] and markdown.splitlines()[4].split("|")[1].strip() == "units"
