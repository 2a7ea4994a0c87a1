"""Adapt benchmark: the 960 Recipe1M recipes of ../shared/foon/recipe1m/ on the universal FOON 2022.

Prints the summary table (per dish type: recipes, trees, replaying, covering, median steps), how
many recipes name an ingredient no label of the knowledge base matches (the ceiling of coverage
without a word-vector model), and the median wall time of adapting all 960 in one process, trees
planned afresh each run (target: under 60 s; at least 90% of recipes replaying and covering).

    python bench/adapt.py [--repeat 3] [--strategy fewest-units] [--design skeleton|edit]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from foonkb.loader.recipes import read_recipe, recipe_paths
from timing import median_seconds

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.batch import SUMMARY_COLUMNS, summarise, summary_rows
from foonkb.adapt.model import MISSING
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.plan.strategies import ADAPT_DESIGNS, DEFAULT_ADAPT_DESIGN
from foonkb.render.tables import markdown_table

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "foon"
TYPES = ("bread", "cake", "drinks", "noodle", "omelette", "rice", "salad", "soup")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--strategy", default="fewest-units")
    parser.add_argument(
        "--design", default=DEFAULT_ADAPT_DESIGN, choices=ADAPT_DESIGNS, help="how adapt makes a tree (adapt --design)"
    )
    args = parser.parse_args()
    recipes = [read_recipe(p) for p in recipe_paths(SHARED / "recipe1m" / t for t in TYPES)]
    with tempfile.TemporaryDirectory() as tmp:
        db = Path(tmp) / "u22.duckdb"
        with foonkb.connect(db) as kb:
            kb.load(SHARED / "universal-2022")
            kb.derive()
            con = kb.con
            results = []

            def run() -> None:
                adapter = Adapter(con, Planner(con), kitchen_from_database(con), args.strategy, design=args.design)
                results[:] = adapter.adapt_many(recipes)

            seconds = median_seconds(run, args.repeat)
            labels = con.execute("select count(distinct label) from objects").fetchall()[0][0]
    print(f"{len(recipes)} recipes, strategy {args.strategy}, design {args.design}")
    print(markdown_table(SUMMARY_COLUMNS, summary_rows(summarise(results))), end="")
    unmatched = sum(
        1 for a in results if any(m.how == MISSING and m.note.startswith("no object") for m in a.mappings)
    )
    from collections import Counter

    unknown = Counter(
        m.ingredient.object for a in results for m in a.mappings if m.how == MISSING and m.note.startswith("no object")
    )
    print(f"labels in the knowledge base: {labels}; most frequent ingredients no label matches (recipes):")
    print("  " + ", ".join(f"{label} {count}" for label, count in unknown.most_common(8)))
    good = sum(1 for a in results if a.replays and a.covers)
    print(f"recipes naming an ingredient no label of the knowledge base matches: {unmatched} of {len(results)}")
    print(f"replaying and covering: {good} of {len(results)} ({100 * good / len(results):.1f}%; target 90%)")
    print(f"adapting all {len(results)}: {seconds:.2f} s (median of {args.repeat}; target 60 s)")


if __name__ == "__main__":
    main()
