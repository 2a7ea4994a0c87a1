"""Plan benchmark: task trees after load and derive, at 1x and (optionally) 100x of the universal FOON.

Prints, as medians of --repeat runs:
* 1x: the time to plan all 25 goals under the six greedy strategies, each tree replayed from the
  kitchen (target under 1 s), with and without the kitchen-addition search for unreachable goals;
* 1x: the time to plan the 23 reachable goals under the three optimal strategies (clingo), each
  tree replayed, and how many answers are proven optimal (target under 2 s, all proven);
* 1x: the time to plan the 23 reachable goals with a human helper (with-human) at P = 0.5 and 0.9,
  each plan replayed, how many are proven and the human steps in all (target under 3 s, all proven);
* 1x: per reachable goal, the solve time of clingo (fewest-units, most-reliable) beside Fast
  Downward's on the goal's PDDL problem (pddl, pddl-costs: translator and A* with LM-cut, one run
  each; where the planning extra is installed), and whether their optima agree;
* each scale (bench/scaleup.py): the time to plan one goal (greek salad) on the scaled network,
  under idfs (target under 0.2 s at 100x, 237,600 units) and fewest-units (target under 1 s).

    python bench/plan.py [--scales 1,100] [--repeat 5]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from fractions import Fraction
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from foonkb.loader import load
from scaleup import write_scaled_foon
from timing import median_seconds

from foonkb.derive.derive import derive
from foonkb.plan.optimal import HumanHelper
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.plan.strategies import GREEDY_STRATEGIES, OPTIMAL_STRATEGIES, WITH_HUMAN
from foonkb.render.answer import answer_many
from foonkb.runtime.database import open_database


def plan_everything(db: Path, explain: bool) -> int:
    """Open the database and answer every goal under every greedy strategy; returns the trees made."""
    con = open_database(db)
    planner = Planner(con)
    kitchen = kitchen_from_database(con)
    goals = planner.goals()
    made = sum(len(answer_many(planner, goals, s, kitchen, explain)) for s in GREEDY_STRATEGIES)
    con.close()
    return made


def plan_optimal(db: Path) -> tuple[int, int]:
    """Answer the reachable goals under the optimal strategies; returns (answers, proven optimal)."""
    con = open_database(db)
    planner = Planner(con)
    kitchen = kitchen_from_database(con)
    goals = [g for g, tree in zip(planner.goals(), planner.plan_many(planner.goals(), "idfs")) if tree.reachable]
    answers = [a for s in OPTIMAL_STRATEGIES for a in answer_many(planner, goals, s, kitchen, explain=False)]
    con.close()
    proven = sum(a.status == "valid" and a.tree.optimum is not None and a.tree.optimum.proven for a in answers)
    return len(answers), proven


def plan_with_human(db: Path) -> tuple[int, int, int]:
    """Answer the reachable goals under with-human at P = 0.5 and 0.9; returns (answers, proven, human steps)."""
    con = open_database(db)
    planner = Planner(con)
    kitchen = kitchen_from_database(con)
    goals = [g for g, tree in zip(planner.goals(), planner.plan_many(planner.goals(), "idfs")) if tree.reachable]
    answers = [
        a
        for p in (Fraction(1, 2), Fraction(9, 10))
        for a in answer_many(planner, goals, WITH_HUMAN, kitchen, explain=False, helper=HumanHelper(success=p))
    ]
    con.close()
    proven = sum(a.status == "valid" and a.tree.optimum is not None and a.tree.optimum.proven for a in answers)
    return len(answers), proven, sum(a.tree.human_steps for a in answers)


def plan_one(db: Path, goal: str, strategy: str) -> int:
    con = open_database(db)
    planner = Planner(con)
    (answer,) = answer_many(planner, [planner.find_goal(goal)], strategy, kitchen_from_database(con))
    con.close()
    return len(answer.tree.steps)


def solvers_side_by_side(db: Path) -> None:
    """clingo's and Fast Downward's optima for every reachable goal, with each solver's time."""
    try:
        from foonkb.plan.pddl import downward_driver

        downward_driver()
    except Exception as error:  # noqa: BLE001 (the extra is optional: say why and go on)
        print(f"      Fast Downward: not run ({error})")
        return
    con = open_database(db)
    planner = Planner(con, str(db))
    everything = planner.goals()
    goals = [g for g, tree in zip(everything, planner.plan_many(everything, "idfs")) if tree.reachable]
    trees = {s: planner.plan_many(goals, s) for s in ("fewest-units", "pddl", "most-reliable", "pddl-costs")}
    print("      | goal | units (clingo, FD) | fewest-units s | pddl s | probability (clingo, FD) | most-reliable s | pddl-costs s |")
    print("      |---|---|---|---|---|---|---|")
    for i, goal in enumerate(goals):
        t = {s: trees[s][i] for s in trees}
        print(
            f"      | {goal.label} | {len(t['fewest-units'].steps)}, {len(t['pddl'].steps)} "
            f"| {t['fewest-units'].optimum.seconds:.3f} | {t['pddl'].optimum.seconds:.3f} "
            f"| {t['most-reliable'].success_probability:.3g}, {t['pddl-costs'].success_probability:.3g} "
            f"| {t['most-reliable'].optimum.seconds:.3f} | {t['pddl-costs'].optimum.seconds:.3f} |"
        )
    for strategy, answers in trees.items():
        total = sum(t.optimum.seconds for t in answers)
        print(f"      {strategy}: {total:.2f} s for {len(goals)} goals")
    con.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[1].parent / "shared")
    parser.add_argument("--scales", default="1")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--goal", default="greek salad")
    args = parser.parse_args()
    universal = args.shared / "foon" / "universal"
    with tempfile.TemporaryDirectory() as tmp:
        for scale in (int(s) for s in args.scales.split(",")):
            folder = universal if scale == 1 else write_scaled_foon(universal, scale, Path(tmp) / f"{scale}x")
            db = Path(tmp) / f"{scale}x.duckdb"
            load([folder], db)
            derived = derive(db)
            print(f"{scale:>4}x ({2376 * scale:>7,} units): derived with {derived.engine} in {derived.seconds:.2f} s")
            if scale == 1:
                full = median_seconds(lambda db=db: plan_everything(db, explain=True), args.repeat)
                bare = median_seconds(lambda db=db: plan_everything(db, explain=False), args.repeat)
                print(f"      25 goals x 6 greedy strategies, replayed: median {full:.3f} s (target < 1 s); "
                      f"{bare:.3f} s without the addition search")
                answers, proven = plan_optimal(db)
                best = median_seconds(lambda db=db: plan_optimal(db), args.repeat)
                print(f"      {answers // 3} reachable goals x 3 optimal strategies, replayed: median {best:.3f} s "
                      f"(target < 2 s); {proven} of {answers} proven optimal")
                answers, proven, humans = plan_with_human(db)
                helped = median_seconds(lambda db=db: plan_with_human(db), args.repeat)
                print(f"      {answers // 2} reachable goals x with-human at P = 0.5 and 0.9, replayed: median "
                      f"{helped:.3f} s (target < 3 s); {proven} of {answers} proven; {humans} human steps in all")
                solvers_side_by_side(db)
            for strategy, target in (("idfs", 0.2), ("fewest-units", 1.0)):
                one = median_seconds(lambda db=db, s=strategy: plan_one(db, args.goal, s), args.repeat)
                print(f"      one goal ({args.goal}, {strategy}), replayed: median {one:.3f} s"
                      + (f" (target < {target:g} s at 100x)" if scale >= 100 else ""))


if __name__ == "__main__":
    main()
