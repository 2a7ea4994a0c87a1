"""HTML view benchmark: how long a task-tree page takes to draw in Debian's Chromium.

For the universal FOON's greek salad (idfs, 30 units) and hand-made trees of 100 and 300 units
(``synthetic_tree``: 3 nodes a unit, as real trees have about 3.8), prints the page's size and the
median over --repeat fresh loads of: navigation to the first frame drawn on the canvas (what the
page measures itself, ``window.foonkbView.sinceNavigation``), and the drawing's parts (building the
graph, the dagre layout, placing utensils and leftovers, the first frame). Target: a 100-unit tree
drawn in under 2 s (measured here only: tests/test_view.py checks the page draws it whole).

    python bench/view_load.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

from foonkb.foon.model import FoonObject
from foonkb.plan.replay import Kitchen
from foonkb.render.view import ViewStep, tree_page

SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "foon"


def synthetic_tree(units: int) -> tuple[list[ViewStep], FoonObject, Kitchen]:
    """A tree of ``units``: mixing steps, each with a raw ingredient of its own, a shared knife and
    (two steps in three) the last two mixtures, then one step serving what is left."""
    knife = FoonObject("knife", (), (), None)
    made: list[FoonObject] = []
    steps, kitchen = [], [knife]
    for i in range(units - 1):
        raw = FoonObject(f"ingredient {i}", ("raw",), (), None)
        kitchen.append(raw)
        inputs = [raw, knife] + (made[-2:] if i % 3 else [])
        made = made[:-2] if i % 3 else made
        out = FoonObject(f"mixture {i}", ("mixed",), tuple(f"ingredient {j}" for j in range(max(0, i - 3), i + 1)), "bowl")
        made.append(out)
        steps.append(ViewStep(i, "mix", tuple(inputs), (out,), 0.9))
    goal = FoonObject("dish", ("served",), tuple(m.label for m in made), "plate")
    steps.append(ViewStep(units - 1, "serve", tuple(made), (goal,), 0.9))
    return steps, goal, Kitchen(kitchen, ["knife"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    browser_path = shutil.which("chromium")
    if browser_path is None:
        sys.exit("bench/view_load.py: Debian's chromium is not installed (apt-get install chromium)")
    folder = Path(tempfile.mkdtemp())
    pages: dict[str, Path] = {}
    if (SHARED / "universal").is_dir():
        import foonkb

        with foonkb.connect(folder / "universal.duckdb") as kb:
            kb.load(SHARED / "universal")
            kb.derive()
            pages["greek salad (30 units)"] = folder / "greek.html"
            pages["greek salad (30 units)"].write_text(kb.plan("greek salad").html_text(), encoding="utf-8")
    for units in (100, 300):
        steps, goal, kitchen = synthetic_tree(units)
        pages[f"hand-made ({units} units)"] = folder / f"tree{units}.html"
        pages[f"hand-made ({units} units)"].write_text(tree_page("tree", [""], steps, goal, kitchen), encoding="utf-8")
    print(f"| page | size | drawn after (median of {args.repeat}) | build | layout | place | first frame |")
    print("|---|---|---|---|---|---|---|")
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=browser_path, args=["--no-sandbox"])
        for name, path in pages.items():
            runs = []
            for _ in range(args.repeat):
                page = browser.new_page(viewport={"width": 1400, "height": 900})
                page.goto(path.as_uri())
                page.wait_for_function("window.foonkbView && window.foonkbView.ready", timeout=60_000)
                runs.append(page.evaluate("[window.foonkbView.sinceNavigation, window.foonkbView.timings]"))
                page.close()
            part = {k: statistics.median(r[1][k] for r in runs) for k in ("create", "layout", "place", "render")}
            print(
                f"| {name} | {path.stat().st_size / 1e6:.2f} MB | {statistics.median(r[0] for r in runs) / 1000:.2f} s "
                f"| {part['create']:.0f} ms | {part['layout']:.0f} ms | {part['place']:.0f} ms | {part['render']:.0f} ms |"
            )
        browser.close()
    shutil.rmtree(folder)


if __name__ == "__main__":
    main()
