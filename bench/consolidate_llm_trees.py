"""Consolidate benchmark: the 18 recipes of ../shared/foon/llm-trees on the universal FOON.

For each recipe: its candidates (readable), how many pass ``check`` as written, whether the
consolidated tree passes ``check`` and replays (by :func:`foonkb.validate.replay`, from the
kitchen and what the cook brings), the listed ingredients it loses, its steps and the share of
them from the candidates, and its repairs; then the counts and the wall time of consolidating all
18 in one process (the knowledge base loaded and derived beforehand, not timed). Targets (issue 43): at least
17 of 18 passing, no listed ingredient lost, at least half of every tree's steps from the
candidates, all 18 in under 10 s.

    python bench/consolidate_llm_trees.py [--motion-cost ../shared/foon/llm-trees/motion_cost.json]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import duckdb

import foonkb
from foonkb.consolidate import Consolidator, folder_jobs
from foonkb.tables import markdown_table

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "foon"


def _key(obj: dict) -> tuple:  # type: ignore[type-arg]
    """An object's identity from its JSON (../shared/docs/reference-semantics.md), read here alone."""
    return (obj["label"], frozenset(obj.get("states") or ()), tuple(sorted(obj.get("ingredients") or ())), obj.get("container"))


def independent_replay(tree: dict, kitchen: set, utensils: set[str]) -> list[str]:  # type: ignore[type-arg]
    """What is wrong with a consolidated tree's JSON, by a replay written here over the JSON alone
    (none of foonkb's readers): a step needing what neither the kitchen, what the cook brings
    (``brought``) nor an earlier step gives; a last step not making ``goal``; a listed ingredient
    not in the goal, however deep in the mixtures the tree makes."""
    problems = []
    have = set(kitchen) | {_key(o) for o in tree["brought"]}
    for step in tree["steps"]:
        inputs = [_key(o) for o in step["input_nodes"]]
        for key in inputs:
            label, _, ingredients, _ = key
            stood_for = label in utensils and len(ingredients) == 1 and any(o[0] == ingredients[0] and o[3] == label for o in inputs)
            if key not in have and not stood_for:
                problems.append(f"step {step['step']}: {label} not at hand")
        have |= {k for k in (_key(o) for o in step["output_nodes"]) if k[1] or k[2] or k[3]}
    if tree["goal"] is None or _key(tree["goal"]) not in {_key(o) for o in tree["steps"][-1]["output_nodes"]}:
        return [*problems, "the last step does not make the goal"]
    reached = {tree["goal"]["label"], *tree["goal"]["ingredients"]}
    made = [_key(o) for step in tree["steps"] for o in step["output_nodes"]]
    while True:
        more = {x for k in made if k[0] in reached for x in k[2]} - reached
        if not more:
            break
        reached |= more
    problems.extend(f"{i['object']} does not reach the dish" for i in tree["ingredients"] if i["object"] not in reached)
    return problems


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--motion-cost", help="the lab's motion_cost.json (default: the KB's success rates)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        db = Path(tmp) / "universal.duckdb"
        kb = foonkb.connect(db)
        kb.load(SHARED / "universal")
        kb.derive()  # for bridging a gap with the FOON's own units (the planner)
        kb.close()
        con = duckdb.connect(str(db), read_only=True)
        started = time.perf_counter()
        jobs, missing = folder_jobs(SHARED / "llm-trees" / "trees", SHARED / "recipe1m")
        results = Consolidator(con, args.motion_cost).consolidate_many(jobs, skip_unreadable=True)
        seconds = time.perf_counter() - started
        con.close()
    rows = [
        [r.recipe.id, len(r.candidates), len(r.candidates) - len(r.refused), r.candidates_passing,
         "yes" if r.check is not None and r.check.ok else "no", "yes" if r.replays else "no", len(r.lost),
         len(r.steps), sum(s.change == "repaired" for s in r.steps), r.dropped, f"{r.share_from_candidates:.2f}", len(r.repairs)]
        for r in results
    ]
    print(markdown_table(("recipe", "candidates", "readable", "passing check as written", "consolidated passes check",
                          "replays", "listed lost", "steps", "repaired", "candidate steps dropped", "share from candidates",
                          "repairs"), rows), end="")
    for line in missing:
        print(f"left out: {line}")
    passing = [r for r in results if r.passes]
    kitchen = {_key(o) for o in json.loads((SHARED / "universal" / "kitchen.json").read_text(encoding="utf-8"))}
    utensils = set((SHARED / "universal" / "utensils.txt").read_text(encoding="utf-8").split("\n")) - {""}
    replayed = {r.recipe.id: independent_replay(r.to_json(), kitchen, utensils) for r in results if r.steps}
    agree = sum((not replayed.get(r.recipe.id, ["no tree"])) == r.passes for r in results)
    print(f"the bench's own replay (JSON, the kitchen and utensils files only): {sum(not p for p in replayed.values())} "
          f"of {len(results)} replay and bring every listed ingredient to the dish; it agrees with foonkb on {agree} of {len(results)}")
    for recipe_id, problems in replayed.items():
        for problem in problems[:3]:
            print(f"  {recipe_id}: {problem}")
    print(f"consolidated trees passing check and replaying: {len(passing)} of {len(results)} (target: at least 17)")
    print(f"listed ingredients lost: {sum(len(r.lost) for r in passing)} in the passing trees, "
          f"{sum(len(r.lost) for r in results)} in all (target: 0)")
    shares = [r.share_from_candidates for r in passing]
    print(f"share of steps from the candidates: lowest {min(shares):.2f} (target: at least 0.5); "
          f"steps {sum(len(r.steps) for r in passing)} ({sum(s.change == 'repaired' for r in passing for s in r.steps)} "
          f"repaired, {sum(r.from_foon for r in passing)} bridged from the FOON), candidate steps dropped {sum(r.dropped for r in passing)}, repairs {sum(len(r.repairs) for r in passing)}")
    unlisted = {r.recipe.id: r.unlisted_foods for r in passing if r.unlisted_foods}
    print(f"foods the recipe does not list and no step mixes: {sum(map(len, unlisted.values()))} in "
          f"{len(unlisted)} tree(s): " + "; ".join(f"{k}: {', '.join(v)}" for k, v in unlisted.items()))
    brought = [o for r in passing for o in r.brought]
    print(f"objects the cook brings: {len(brought)}, {sum(o.container is not None for o in brought)} of them already in a "
          f"container, {sum(bool(o.states) for o in brought)} in a state")
    drops = [x.why for r in passing for x in r.repairs if x.step is None]
    print(f"candidate steps dropped for a motion the KB does not know: {sum('knows no motion' in w for w in drops)}, "
          f"for a state change it never saw: {sum('never seen' in w for w in drops)}, "
          f"for nothing it takes in at hand: {sum('nothing it takes in' in w for w in drops)}")
    kept, crossed = (sum(r.order[k] for r in passing) for k in (0, 1))
    print(f"pairs of steps a candidate also has both of: {kept} in the candidate's order, {crossed} the other way round")
    print(f"candidates passing check as written: {sum(r.candidates_passing for r in results)} of "
          f"{sum(len(r.candidates) for r in results)}")
    print(f"all {len(results)} in {seconds:.1f} s (target: under 10 s)")


if __name__ == "__main__":
    main()
