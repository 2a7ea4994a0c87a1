"""Adapt quality benchmark: are the adapted trees ones a cook would accept, not only replayable?

On the 960 Recipe1M recipes of ../shared/foon/recipe1m/ and the universal FOON 2022, measured by
foonkb.quality from the trees themselves (see that module): the share of trees with no foreign
food, with no added ingredient needing 5 or more added steps, the substitute pairs (listed ->
standing in, and how many are utensils), coverage and replay, what the cook brings (and the
trees with a step cloned by analogy), and the wall time of all 960.

    python bench/adapt_quality.py [--pairs 20] [--strategy fewest-units]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import foonkb
from foonkb.adapt import Adapter
from foonkb.loader.recipes import read_recipe, recipe_paths
from foonkb.plan import Planner
from foonkb.quality import DETOUR_STEPS, measure_all
from foonkb.validate import kitchen_from_database

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "foon"
TYPES = ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")


def share(part: int, whole: int) -> str:
    return f"{part} of {whole} ({100 * part / whole:.1f}%)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=20, help="how many substitute pairs to print")
    parser.add_argument("--strategy", default="fewest-units")
    args = parser.parse_args()
    recipes = [read_recipe(p) for p in recipe_paths(SHARED / "recipe1m" / t for t in TYPES)]
    with tempfile.TemporaryDirectory() as tmp, foonkb.connect(Path(tmp) / "u22.duckdb") as kb:
        kb.load(SHARED / "universal-2022")
        kb.derive()
        con = kb.con
        kitchen = kitchen_from_database(con)
        started = time.perf_counter()
        adapter = Adapter(con, Planner(con), kitchen, args.strategy)
        results = adapter.adapt_many(recipes)
        seconds = time.perf_counter() - started
        qualities = measure_all(adapter, results)
    n = len(qualities)
    print(f"{n} recipes, strategy {args.strategy}, adapted in {seconds:.2f} s (target: under 60 s)")
    print(f"no foreign food: {share(sum(not q.foreign for q in qualities), n)} (target 95%)")
    print(f"3 or more foreign foods: {share(sum(len(q.foreign) >= 3 for q in qualities), n)}")
    print(f"no addition of {DETOUR_STEPS} or more added steps: {share(sum(not q.has_detour for q in qualities), n)} (target 95%)")
    print(f"an ingredient added at the tree's last step: {share(sum(q.added_last for q in qualities), n)}")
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
    print("most frequent foreign foods (trees): " + ", ".join(f"{f} {c}" for f, c in foreign.most_common(12)))


if __name__ == "__main__":
    main()
