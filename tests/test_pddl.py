"""FOON problems as PDDL (foonkb pddl), parsed by two PDDL parsers from PyPI and Fast Downward's own
translator, and solved by Fast Downward (plan -s pddl) against clingo's optima.

The planner tests need the planning extra (unified-planning, up-fast-downward, which ships Fast
Downward), installed by the test extra; without it they skip, saying so.
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import duckdb
import pytest

import foonkb

NO_PLANNER = "Fast Downward is not installed (pip install -e '.[planning]'; the test extra has it)"


def fast_downward() -> Path:
    try:
        from foonkb.plan.pddl import downward_driver

        return downward_driver()
    except foonkb.FoonkbError:
        pytest.skip(NO_PLANNER)


def required_and_made(db: Path, unit_ids: list[int]) -> dict[int, tuple[set[int], set[int]]]:
    con = duckdb.connect(str(db), read_only=True)
    rows = {
        u: (
            {o for (o,) in con.execute("select object_id from required where unit_id = $u", {"u": u}).fetchall()},
            {o for (o,) in con.execute("select object_id from produces where unit_id = $u", {"u": u}).fetchall()},
        )
        for u in unit_ids
    }
    con.close()
    return rows


def atoms(formula) -> list:  # type: ignore[no-untyped-def,type-arg]
    """The atoms of a conjunction as the pddl parser gives it (one atom alone is not wrapped)."""
    if formula is None:
        return []
    return list(getattr(formula, "operands", [formula]))


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_domain_is_the_goals_closure_and_parses(run, sample_derived_db, tmp_path):
    pddl = pytest.importorskip("pddl", reason="the pddl parser is not installed (pip install -e '.[test]')")
    out = tmp_path / "tea"
    result = run("pddl", "tea", "--db", sample_derived_db, "-o", out)
    assert result.exit_code == 0, result.output
    domain = pddl.parse_domain(out / "domain.pddl")
    problem = pddl.parse_problem(out / "problem.pddl")
    tree = foonkb.connect(sample_derived_db, read_only=True).plan("tea", strategy="fewest-units")
    names = {a.name for a in domain.actions}
    assert {f"u{s.unit_id}" for s in tree.steps} <= names
    # Each action is its unit: preconditions what it requires, effects what it makes.
    units = required_and_made(sample_derived_db, [int(n[1:]) for n in names])
    for action in domain.actions:
        required, made = units[int(action.name[1:])]
        preconditions = {int(str(a.terms[0])[1:]) for a in atoms(action.precondition)}
        effects = {int(str(a.terms[0])[1:]) for a in atoms(action.effect)}
        assert preconditions == required and effects == made, action.name
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    kitchen = {o for (o,) in con.execute("select object_id from kitchen_items").fetchall()}
    (goal,) = con.execute("select object_id from goals where label = 'tea'").fetchone()
    con.close()
    initial = {int(str(a.terms[0])[1:]) for a in problem.init}
    assert initial and initial <= kitchen
    assert str(problem.goal) == f"(available o{goal})"
    text = (out / "domain.pddl").read_text()
    assert f"; unit {tree.steps[0].unit_id}: {tree.steps[0].motion}" in text  # comments name units and objects
    assert "(increase (total-cost)" not in text and ":action-costs" not in text


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_costs_are_stated_and_parse_with_unified_planning(run, sample_derived_db, tmp_path):
    up = pytest.importorskip("unified_planning.io", reason=NO_PLANNER)
    out = tmp_path / "all"
    result = run("pddl", "--all", "--costs", "--db", sample_derived_db, "-o", out)
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    goals = con.execute("select count(*) from goals").fetchone()[0]
    rates = dict(con.execute("select motion, success_rate from motions").fetchall())
    con.close()
    folders = sorted(p for p in out.iterdir())
    assert len(folders) == goals and all((f / "domain.pddl").is_file() and (f / "problem.pddl").is_file() for f in folders)
    text = (out / "tea" / "domain.pddl").read_text()
    assert "; Action cost: round(1000 * -ln(success rate of the unit's motion))" in text
    problem = up.PDDLReader().parse_problem(str(out / "tea" / "domain.pddl"), str(out / "tea" / "problem.pddl"))
    (metric,) = problem.quality_metrics
    motions = {a.name: line.split(": ")[1].split(" (")[0] for a in problem.actions for line in text.splitlines() if line.startswith(f"  ; unit {a.name[1:]}:")}
    for action in problem.actions:
        rate = rates[motions[action.name]]
        assert metric.get_action_cost(action).constant_value() == round(1000 * -math.log(rate)), action.name


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_fast_downwards_translator_reads_the_files(run, sample_derived_db, tmp_path):
    driver = fast_downward()
    out = tmp_path / "eggs"
    assert run("pddl", "scrambled eggs", "--costs", "--db", sample_derived_db, "-o", out).exit_code == 0
    done = subprocess.run(
        [sys.executable, str(driver), "--translate", str(out / "domain.pddl"), str(out / "problem.pddl")],
        cwd=tmp_path, capture_output=True, text=True, check=False,
    )
    assert done.returncode == 0, done.stdout[-1500:]
    assert (tmp_path / "output.sas").read_text().startswith("begin_version")


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_plan_s_pddl_replays_and_validate_agrees(run, sample_derived_db, tmp_path):
    fast_downward()
    tree = tmp_path / "eggs.json"
    result = run("plan", "scrambled eggs", "-s", "pddl", "--costs", "-f", "json", "-o", tree, "--db", sample_derived_db)
    assert result.exit_code == 0, result.output
    assert "[pddl-costs]" in result.stderr and "optimal (proven)" in result.stderr and "replays from the kitchen" in result.stderr
    assert run("validate", tree, "--db", sample_derived_db).exit_code == 0
    assert run("plan", "tea", "--costs", "--db", sample_derived_db).exit_code == 2  # --costs is for -s pddl


def test_without_the_extra_one_line_names_the_install(run, sample_derived_db, monkeypatch):
    monkeypatch.setitem(sys.modules, "up_fast_downward", None)  # import fails, as where it is not installed
    result = run("plan", "tea", "-s", "pddl", "--db", sample_derived_db)
    assert result.exit_code == 1
    assert result.stderr == (
        "foonkb: Fast Downward is not installed: from a clone of foonkb, .venv/bin/pip install -e '.[planning]' "
        "(unified-planning and up-fast-downward)\n"
    )


@pytest.mark.slow
def test_fast_downward_agrees_with_clingo_on_every_goal_of_the_universal_foon(universal_derived_db):
    """Optimal plan length = fewest-units on every reachable goal; the cost-optimal plan has
    most-reliable's probability up to the rounding of costs (each action's cost is off by at most
    0.5/1000 in -ln p); the goals the kitchen cannot reach are unsolvable for Fast Downward too."""
    fast_downward()
    from foonkb.plan.pddl import goal_problem, solve
    from foonkb.plan.planner import Planner

    con = duckdb.connect(str(universal_derived_db), read_only=True)
    planner = Planner(con)
    goals = planner.goals()
    trees = {s: planner.plan_many(goals, s) for s in ("fewest-units", "pddl", "most-reliable", "pddl-costs")}
    reachable = [i for i, t in enumerate(trees["fewest-units"]) if t.reachable]
    assert (len(goals), len(reachable)) == (25, 23)
    for i in reachable:
        assert len(trees["pddl"][i].steps) == len(trees["fewest-units"][i].steps), goals[i].label
        best, found = trees["most-reliable"][i], trees["pddl-costs"][i]
        slack = (len(best.steps) + len(found.steps)) * 0.5 / 1000
        assert best.success_probability * math.exp(-slack) <= found.success_probability <= best.success_probability * (1 + 1e-12), goals[i].label
    for i in set(range(len(goals))) - set(reachable):
        solution = solve(goal_problem(con, goals[i]), 60)
        assert solution.solvable is False and solution.unit_ids == (), goals[i].label
    con.close()
