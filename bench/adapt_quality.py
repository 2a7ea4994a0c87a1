"""Adapt quality benchmark: are the adapted trees ones a cook would accept, not only replayable?

On the 960 Recipe1M recipes of ../shared/foon/recipe1m/ and the universal FOON 2022, first a
cook's measures (foonkb.adapt.measures: rules/cook.dl over the trees, with the classes of
rules/cook_term.facts): raw food served, cut ingredients arriving whole, uncracked eggs, unlisted
food, listed ingredients not reaching the dish, food on a non-vessel, substitutes by pair, replay
and the wall time; then, measured by
foonkb.adapt.quality from the trees themselves (see that module): the share of trees with no foreign
food, with no added ingredient needing 5 or more added steps, the substitute pairs (listed ->
standing in, and how many are utensils), coverage and replay, what the cook brings (and the
trees with a step cloned by analogy), and the wall time of all 960.

    python bench/adapt_quality.py [--pairs 20] [--strategy fewest-units] [--design skeleton|edit] [--recipe1m-only]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from foonkb.loader.recipes import read_recipe, recipe_paths

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.measures import as_adaptation, measure_trees, report_lines
from foonkb.adapt.quality import (
    DETOUR_STEPS,
    covered_share,
    held_out,
    ingredient_recall,
    measure_all,
    motion_ceiling,
    motion_jaccard,
)
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database, read_tree
from foonkb.plan.strategies import ADAPT_DESIGNS, DEFAULT_ADAPT_DESIGN
from foonkb.runtime.errors import FoonkbError

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "foon"
TYPES = ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")


def share(part: int, whole: int) -> str:
    return f"{part} of {whole} ({100 * part / whole:.1f}%)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=20, help="how many substitute pairs to print")
    parser.add_argument("--strategy", default="fewest-units")
    parser.add_argument(
        "--design", default=DEFAULT_ADAPT_DESIGN, choices=ADAPT_DESIGNS, help="how adapt makes a tree (adapt --design)"
    )
    parser.add_argument("--leave-one-out-only", action="store_true", help="only the lab recipes held out, one by one")
    parser.add_argument("--recipe1m-only", action="store_true", help="only the 960 Recipe1M recipes")
    parser.add_argument("--limit", type=int, help="hold out only the first N lab recipes")
    args = parser.parse_args()
    if not args.leave_one_out_only:
        recipe1m(args)
    if not args.recipe1m_only:
        leave_one_out(args.strategy, args.limit, args.design)


def recipe1m(args: argparse.Namespace) -> None:
    recipes = [read_recipe(p) for p in recipe_paths(SHARED / "recipe1m" / t for t in TYPES)]
    with tempfile.TemporaryDirectory() as tmp, foonkb.connect(Path(tmp) / "u22.duckdb") as kb:
        kb.load(SHARED / "universal-2022")
        kb.derive()
        con = kb.con
        kitchen = kitchen_from_database(con)
        started = time.perf_counter()
        adapter = Adapter(con, Planner(con), kitchen, args.strategy, design=args.design)
        results = adapter.adapt_many(recipes)
        seconds = time.perf_counter() - started
        started = time.perf_counter()
        cook = measure_trees(results, adapter.not_food, senses=adapter.senses, kinship=adapter.kinship)
        measuring = time.perf_counter() - started
        qualities = measure_all(adapter, results)
    n = len(qualities)
    print(f"{n} recipes, strategy {args.strategy}, design {args.design}, adapted in {seconds:.2f} s (target: under 60 s); "
          f"the cook's measures (rules/cook.dl) in {measuring:.2f} s")
    for line in report_lines(cook, args.pairs):
        print(line)
    print("issue 21's measures (foonkb/adapt/quality.py):")
    print(f"no foreign food: {share(sum(not q.foreign for q in qualities), n)} (target 95%)")
    print(f"3 or more foreign foods: {share(sum(len(q.foreign) >= 3 for q in qualities), n)}")
    print(f"no addition of {DETOUR_STEPS} or more added steps: {share(sum(not q.has_detour for q in qualities), n)} (target 95%)")
    handed = [q.empty_handed for q in qualities if q.empty_handed]
    print(f"steps a dropped ingredient left doing nothing to food: {sum(handed)}, in {share(len(handed), n)} trees")
    print(f"an ingredient added at the tree's last step: {share(sum(q.added_last for q in qualities), n)}")
    at_heat = Counter(pair for q in qualities for pair in q.added_at_heat)
    print(f"ingredients added at a step that heats without mixing, as no FOON unit of that motion takes them: "
          f"{sum(at_heat.values())}, in {share(sum(bool(q.added_at_heat) for q in qualities), n)} trees; by motion: "
          + ", ".join(f"{motion} {count}" for motion, count in Counter(m for q in qualities for _, m in q.added_at_heat).most_common()))
    pairs = Counter((listed, stand) for q in qualities for listed, stand, _ in q.substitutes)
    utensils = Counter((listed, stand) for q in qualities for listed, stand, tool in q.substitutes if tool)
    print(f"substitute pairs: {len(pairs)} ({sum(pairs.values())} uses); utensils standing in: {sum(utensils.values())} (target 0)")
    for (listed, stand), count in pairs.most_common(args.pairs):
        print(f"  {listed} -> {stand}: {count}")
    if utensils:
        print("utensils standing in: " + ", ".join(f"{a} -> {b} {c}" for (a, b), c in utensils.most_common()))
    good = sum(q.replays and q.covers for q in qualities)
    print(f"replaying: {share(sum(q.replays for q in qualities), n)}; replaying and covering: {share(good, n)} (target 90%)")
    foreign = Counter(f for q in qualities for f in q.foreign)
    brought = sum(q.brought > 0 for q in qualities)
    ingredients = sum(1 for a in results for m in a.mappings if m.match == "brought")
    alone = sum(q.replays and q.covers and not q.brought for q in qualities)
    cloned = sum(any(s.changes and s.changes[0].startswith("cloned from unit") for s in a.steps) for a in results)
    print(f"trees where the cook brings a listed ingredient the kitchen cannot have: {share(brought, n)} ({ingredients} ingredients)")
    print(f"replaying and covering with the cook bringing nothing: {share(alone, n)}")
    print(f"trees with a step cloned by analogy (rules/analogy.dl): {cloned}")
    levels = Counter(a.detail for a in results)
    print("trees by the most detailed level of FOON they cover at: "
          + ", ".join(f"{level} {levels[level]}" for level in (3, 2, 1)) + f", none {levels[0]}")
    print("most frequent foreign foods (trees): " + ", ".join(f"{f} {c}" for f, c in foreign.most_common(12)))


def leave_one_out(strategy: str, limit: int | None, design: str = DEFAULT_ADAPT_DESIGN) -> dict[str, object]:
    """Each lab recipe of subgraphs/json held out: the others loaded (with universal-2022's
    kitchen, utensils, categories and default ingredients), the recipe adapted back from its raw
    ingredients and dish type, and compared with its true tree; the reference dish's own tree,
    unadapted, is the baseline. Prints the figures and returns them (held out, trees, the means
    rounded as printed, the median steps, the trees taking must-cook food after their last heat):
    tests/test_adapt_quality_tables.py checks docs/adapt.md's table against them."""
    folder, sidecars = SHARED / "subgraphs" / "json", SHARED / "universal-2022"
    files = sorted(folder.glob("*.json"))
    utensils = frozenset(line.strip() for line in (sidecars / "utensils.txt").read_text().splitlines() if line.strip())
    categories = [
        (key.split(","), [d["label"] for d in dishes])
        for key, dishes in json.loads((sidecars / "recipe_category.json").read_text()).items()
    ]
    held = [(path, held_out(path, utensils, categories)) for path in files]
    motions = {path: [s.motion for s in read_tree(path)[0]] for path in files}
    typed = [(path, h) for path, h in held if h is not None][:limit]
    rows = []
    adapted_trees, true_trees, not_food = [], [], set()  # for the cook's order of heat and additions
    started = time.perf_counter()
    for path, h in typed:
        with tempfile.TemporaryDirectory() as tmp, foonkb.connect(Path(tmp) / "kb.duckdb") as kb:
            kb.load(
                *(f for f in files if f != path),
                kitchen=sidecars / "kitchen.json", utensils=sidecars / "utensils.txt",
                dishes=sidecars / "recipe_category.json", default_ingredients=sidecars / "default_ingredients.txt",
                ingredient_mapping=sidecars / "default_ingredient_mapping.json",
            )
            kb.derive()
            adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), strategy, design=design)
            try:
                adapted = adapter.adapt(h.recipe)
            except FoonkbError:  # no dish of its type left once it is held out
                rows.append(None)
                continue
            adapted_trees.append(adapted)
            true_trees.append(as_adaptation(h.recipe, h.steps, h.dish))
            not_food |= adapter.not_food
            reference = (adapter.trees([adapted.dish.object_id])[adapted.dish.object_id] or ()) if adapted.dish else ()
            labels = [i.object for i in h.recipe.ingredients]
            true_motions = [s.motion for s in h.steps]
            rows.append({
                "trees": bool(adapted.steps),
                "recall": ingredient_recall(labels, (o for s in adapted.steps for o in s.inputs + s.outputs), adapter.not_food),
                "covered": covered_share(adapted),
                "jaccard": motion_jaccard([s.motion for s in adapted.steps], true_motions),
                "steps": len(adapted.steps), "true_steps": len(h.steps),
                "base_recall": ingredient_recall(labels, (o for s in reference for o in s.inputs + s.outputs), adapter.not_food),
                "base_jaccard": motion_jaccard([s.motion for s in reference], true_motions),
                "base_steps": len(reference),
                "ceiling": motion_ceiling(true_motions, (m for p, m in motions.items() if p != path)),
            })
    seconds = time.perf_counter() - started
    done = [r for r in rows if r is not None and r["trees"]]
    untyped = sum(h is None for _, h in held)
    print(f"leave-one-out on {len(files)} lab recipes of subgraphs/json: {untyped} name a dish no category lists; "
          f"{len(typed)} held out one by one ({seconds:.0f} s)")
    print(f"  trees: {len(done)} of {len(typed)} (target 100 of 110)")
    figures: dict[str, object] = {"held out": len(typed), "trees": len(done)}
    if not done:
        return figures
    for name, key, base in (
        ("ingredient recall (own label)", "recall", "base_recall"),
        ("motion-multiset Jaccard", "jaccard", "base_jaccard"),
    ):
        print(f"  {name}: adapted {statistics.mean(r[key] for r in done):.3f}, reference dish unadapted "
              f"{statistics.mean(r[base] for r in done):.3f} (mean over the {len(done)} trees)")
    print(f"  motion-multiset Jaccard of the best single other lab tree, chosen knowing the true tree: "
          f"{statistics.mean(r['ceiling'] for r in done):.3f} (what adapting one recipe could reach at most)")
    print(f"  ingredient recall (own label, justified substitute or brought): adapted "
          f"{statistics.mean(r['covered'] for r in done):.3f}")
    print(f"  steps: adapted median {statistics.median(r['steps'] for r in done)}, reference median "
          f"{statistics.median(r['base_steps'] for r in done)}, true median {statistics.median(r['true_steps'] for r in done)}; "
          f"mean |adapted - true| {statistics.mean(abs(r['steps'] - r['true_steps']) for r in done):.1f}")
    # The order of heating against additions, as rules/cook.dl reads it (foonkb.adapt.measures).
    cooked = [(a, m) for a, m in zip(adapted_trees, measure_trees(adapted_trees, not_food)) if a.steps]
    truth = measure_trees(true_trees, not_food)
    print(f"  must-cook food entering after the last heating step (or with no heating step): adapted "
          f"{sum(bool(m.raw_entries) for _, m in cooked)} of {len(cooked)} trees, the true trees "
          f"{sum(bool(m.raw_entries) for m in truth)} of {len(truth)} (target 0)")
    print("  targets: motion Jaccard >= 0.35, ingredient recall >= 0.90, no must-cook food after the last heat")
    figures.update({
        "recall": round(statistics.mean(r["recall"] for r in done), 3),
        "base recall": round(statistics.mean(r["base_recall"] for r in done), 3),
        "covered": round(statistics.mean(r["covered"] for r in done), 3),
        "jaccard": round(statistics.mean(r["jaccard"] for r in done), 3),
        "base jaccard": round(statistics.mean(r["base_jaccard"] for r in done), 3),
        "ceiling": round(statistics.mean(r["ceiling"] for r in done), 3),
        "steps": statistics.median(r["steps"] for r in done),
        "base steps": statistics.median(r["base_steps"] for r in done),
        "true steps": statistics.median(r["true_steps"] for r in done),
        "raw after heat": sum(bool(m.raw_entries) for _, m in cooked),
        "true raw after heat": sum(bool(m.raw_entries) for m in truth),
    })
    return figures


if __name__ == "__main__":
    main()
