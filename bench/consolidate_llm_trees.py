"""Consolidate benchmark: the 18 recipes of ../shared/foon/llm-trees on the universal FOON.

For each recipe: its candidates (readable), how many pass ``check`` as written, whether the
consolidated tree passes ``check`` and replays (by :func:`foonkb.plan.replay.replay`, from the
kitchen and what the cook brings), the listed ingredients it loses, its steps and the share of
them from the candidates, and its repairs; then the counts and the wall time of consolidating all
18 in one process (the knowledge base loaded and derived beforehand, not timed). Per recipe, too:
the best single candidate (fewest ``check`` defects) and the lab's own merge rule as a baseline
(``lab_baseline.py``), each judged by ``check`` and by the independent replay below. Targets (issue 43): at least
17 of 18 passing, no listed ingredient lost, at least half of every tree's steps from the
candidates, all 18 in under 10 s.

    python bench/consolidate_llm_trees.py [--motion-cost ../shared/foon/llm-trees/motion_cost.json]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from collections import Counter
from pathlib import Path

import duckdb
from lab_baseline import as_replayable, baseline, consecutive_pairs, merge, read_files

import foonkb
from foonkb.llm.check import Candidate, check_candidates, read_candidate
from foonkb.llm.consolidate import Consolidation, Consolidator, folder_jobs
from foonkb.render.tables import markdown_table
from foonkb.runtime.errors import FoonkbError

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


def per_recipe(con: duckdb.DuckDBPyConnection, motion_cost: str | None = None) -> tuple[list[Consolidation], list[dict], list[str], float]:  # type: ignore[type-arg]
    """Consolidate the 18 recipes on ``con`` (the universal FOON, derived) and judge, per recipe,
    the candidates as written, the best of them (fewest ``check`` defects, the first on a tie), the
    consolidated tree and the lab's merge rule (``lab_baseline.py``), each by ``check`` and by the
    independent replay above. Gives the consolidations, one row per recipe, what was left out and
    the seconds consolidating took."""
    started = time.perf_counter()
    jobs, missing = folder_jobs(SHARED / "llm-trees" / "trees", SHARED / "recipe1m")
    results = Consolidator(con, motion_cost).consolidate_many(jobs, skip_unreadable=True)
    seconds = time.perf_counter() - started
    kitchen = {_key(o) for o in json.loads((SHARED / "universal" / "kitchen.json").read_text(encoding="utf-8"))}
    utensils = set((SHARED / "universal" / "utensils.txt").read_text(encoding="utf-8").split("\n")) - {""}
    sequences = json.loads((SHARED / "llm-trees" / "physical_state_transitions.json").read_text(encoding="utf-8"))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        judged: list[Candidate] = []
        plain: dict[str, list] = {}  # type: ignore[type-arg]
        units: dict[str, tuple[int, int]] = {}  # the candidates' units, and those the lab's merge keeps (once each)
        for (recipe, paths), result in zip(jobs, results):
            trees = read_files(paths)
            tree = baseline(trees, sequences, utensils)
            units[result.recipe.id] = (sum(len(t) for t in trees if isinstance(t, list)),
                                       len(merge(trees, consecutive_pairs(sequences), utensils)))
            path = Path(tmp) / f"{result.recipe.id}.lab.json"
            path.write_text(json.dumps(tree), encoding="utf-8")
            plain[str(path)] = tree
            for p in paths:
                try:
                    judged.append(read_candidate(p, recipe))
                except FoonkbError:
                    continue  # not FOON JSON: refused by consolidate too
                plain[str(p)] = json.loads(Path(p).read_text(encoding="utf-8"))
            if tree:
                judged.append(read_candidate(path, recipe))
        checks = {c.tree: c for c in check_candidates(con, judged, hints=False, same_kb=True)}
        for (recipe, paths), result in zip(jobs, results):
            listed = [i.object for i in result.recipe.ingredients]
            replays = {p: not independent_replay(as_replayable(plain[p], listed), kitchen, utensils)
                       for p in map(str, paths) if p in checks}
            mine = [checks[p] for p in map(str, paths) if p in checks]
            best = min(mine, key=lambda c: len(c.defects)) if mine else None
            lab = str(Path(tmp) / f"{result.recipe.id}.lab.json")
            lab_replays = bool(plain[lab]) and not independent_replay(as_replayable(plain[lab], listed), kitchen, utensils)
            own = independent_replay(result.to_json(), kitchen, utensils) if result.steps else ["no tree"]
            rows.append({
                "recipe": result.recipe.id, "candidates": len(paths), "readable": len(mine),
                "candidates passing check": sum(c.ok for c in mine), "candidates replaying": sum(replays.values()),
                "best candidate": best.tree.split("/")[-2] if best else None,
                "best candidate defects": len(best.defects) if best else None,
                "best passes check": bool(best and best.ok), "best replays": bool(best and replays[best.tree]),
                "consolidated passes check": bool(result.check is not None and result.check.ok),
                "consolidated replays": result.replays, "consolidated bench replay": not own,
                "share from candidates": result.share_from_candidates, "steps": len(result.steps),
                "candidate units": units[result.recipe.id][0], "lab units kept": units[result.recipe.id][1],
                "lab steps": len(plain[lab]), "lab defects": len(checks[lab].defects) if lab in checks else None,
                "lab passes check": bool(lab in checks and checks[lab].ok), "lab replays": lab_replays,
                "lab rules": Counter(d.rule for d in checks[lab].defects) if lab in checks else Counter(),
                "consolidated problems": own,
            })
    return results, rows, missing, seconds


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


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
        results, table, missing, seconds = per_recipe(con, args.motion_cost)
        con.close()
    print(markdown_table(
        ("recipe", "readable / candidates", "candidates passing check / replaying", "best candidate: trees/K (defects)",
         "best passes check / replays", "consolidated passes check / replays / bench replay", "share from candidates",
         "lab baseline steps (defects)", "lab passes check / replays"),
        [[r["recipe"], f"{r['readable']} / {r['candidates']}", f"{r['candidates passing check']} / {r['candidates replaying']}",
          f"{r['best candidate']} ({r['best candidate defects']})" if r["best candidate"] else "none",
          f"{_yes(r['best passes check'])} / {_yes(r['best replays'])}",
          f"{_yes(r['consolidated passes check'])} / {_yes(r['consolidated replays'])} / {_yes(r['consolidated bench replay'])}",
          f"{r['share from candidates']:.2f}", f"{r['lab steps']} ({r['lab defects'] if r['lab defects'] is not None else '-'})",
          f"{_yes(r['lab passes check'])} / {_yes(r['lab replays'])}"] for r in table]), end="")
    for key, name in (("best", "best single candidate"), ("consolidated", "consolidated tree"), ("lab", "lab baseline")):
        by_check = sum(r[f"{key} passes check"] for r in table)
        by_replay = sum(r["consolidated bench replay" if key == "consolidated" else f"{key} replays"] for r in table)
        print(f"{name}: passes check in {by_check} of {len(table)}, the bench's replay in {by_replay} of {len(table)}")
    print(f"lab baseline's merge: keeps {sum(r['lab units kept'] for r in table)} distinct units of the candidates' "
          f"{sum(r['candidate units'] for r in table)} (its transition model, physical_state_transitions.json)")
    print(f"lab baseline: {sum(bool(r['lab steps']) for r in table)} of {len(table)} recipes give a tree, "
          f"{sum(r['lab steps'] for r in table)} steps, {sum(r['lab defects'] or 0 for r in table)} check defects ("
          + ", ".join(f"{rule} {n}" for rule, n in sorted(sum((r["lab rules"] for r in table), Counter()).items())) + ")")
    print(f"candidates: {sum(r['readable'] for r in table)} readable of {sum(r['candidates'] for r in table)}, "
          f"{sum(r['candidates passing check'] for r in table)} pass check, "
          f"{sum(r['candidates replaying'] for r in table)} the bench's replay")
    for line in missing:
        print(f"left out: {line}")
    passing = [r for r in results if r.passes]
    agree = sum(r["consolidated bench replay"] == c.passes for r, c in zip(table, results))
    print(f"the bench's own replay (JSON, the kitchen and utensils files only): {sum(r['consolidated bench replay'] for r in table)} "
          f"of {len(results)} consolidated trees replay and bring every listed ingredient to the dish; it agrees with foonkb on {agree} of {len(results)}")
    for r in table:
        for problem in r["consolidated problems"][:3] if r["consolidated problems"] != ["no tree"] else ():
            print(f"  {r['recipe']}: {problem}")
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
          f"for nothing it takes in at hand: {sum('nothing it takes in' in w for w in drops)}, "
          f"repeating an earlier step: {sum('it repeats step' in w for w in drops)}, "
          f"changing nothing: {sum('it changes nothing' in w for w in drops)}")
    proven = [r for r in results if r.optimal]
    left = [x for r in passing for x in r.repairs if x.what.startswith("leaves out step")]
    chose = [x for r in passing for x in r.repairs if x.what.startswith("chooses ")]
    print(f"proven optimal (rules/consolidate_optimal.lp): {len(proven)} of {len(results)}; the solver's tree differs "
          f"from the greedy one in {sum(any(x.what.startswith(('leaves out', 'chooses ')) for x in r.repairs) for r in passing)}: "
          f"{len(chose)} step(s) chosen from other trees, {len(left)} greedy step(s) left out")
    served = [x for r in passing for x in r.repairs if x.what.startswith("serves ")]
    print(f"dishes served into the vessel a candidate's dish is in and the instructions name: {len(served)}"
          + "".join(f"; {x.what.split(': ')[0]}" for x in served))
    splits = [m for r in results for m in r.merges if m.reason == "split"]
    print(f"glued labels split into known words: {len(splits)}: " + ", ".join(f"{m.label} -> {m.name}" for m in splits))
    refused = [m for r in results for m in r.merges if m.reason == "no split"]
    print(f"glued labels whose split is refused: {len(refused)}: " + ", ".join(
        f"{m.label} ({m.words}{'; ' + m.other + ' is listed too' if m.other else ''})" for m in refused))
    kept, crossed = (sum(r.order[k] for r in passing) for k in (0, 1))
    print(f"pairs of steps a candidate also has both of: {kept} in the candidate's order, {crossed} the other way round")
    print(f"pairs of steps against the recipe's instructions (each step matched to a line): "
          f"{sum(r.out_of_order_before for r in passing)} as built, {sum(r.out_of_order for r in passing)} in the tree; "
          f"steps matched to a line: {sum(s.instruction is not None for r in passing for s in r.steps)}")
    print(f"candidates passing check as written: {sum(r.candidates_passing for r in results)} of "
          f"{sum(len(r.candidates) for r in results)}")
    print(f"all {len(results)} in {seconds:.1f} s (target: under 10 s)")


if __name__ == "__main__":
    main()
