"""Trees that read at any size: the universal FOON's largest trees in Chromium, in the browser page
and in a notebook's 640 px frame. Every step's label is at least 10 px high at the default zoom
(Cytoscape's zoom times the label's font size) or one click away; objects that would read the same
are named with their containers; the kitchen's raw items and utensils are folded into their steps;
the page's header is compact.
"""

from __future__ import annotations

from collections import Counter

import pytest
from test_view import Opened, browser  # noqa: F401 (the browser fixture)

from foonkb.view import embedded

READABLE = 10  # px: the least height of a step's label
# The universal FOON's five largest plans (the default strategy), and their sizes.
LARGEST = {"beef stroganoff": 49, "shrimp mango salad": 43, "raman": 37, "french toast": 34, "greek salad": 30}

# Every step of the view: its label's height on the screen, whether the label is drawn, and
# whether the step lies inside the graph's window.
STEPS = """() => {
  const cy = window.foonkbView.cy, w = cy.width(), h = cy.height();
  return cy.nodes('[node = "step"]').map(n => {
    const b = n.renderedBoundingBox({ includeLabels: false });
    return { id: n.id(), px: cy.zoom() * parseFloat(n.style("font-size")), drawn: n.style("label") !== "",
      inside: b.x1 >= 0 && b.y1 >= 0 && b.x2 <= w && b.y2 <= h };
  });
}"""
ONE = "(id) => { const cy = window.foonkbView.cy, w = cy.width(), h = cy.height(), n = cy.getElementById(id);" \
    " const b = n.renderedBoundingBox({ includeLabels: false });" \
    " return { px: cy.zoom() * parseFloat(n.style('font-size')), inside: b.x1 >= 0 && b.y1 >= 0 && b.x2 <= w && b.y2 <= h }; }"


@pytest.fixture(scope="module")
def largest(universal_derived_db, tmp_path_factory):
    """The five largest trees, each as a page and as a notebook's frame (900 px wide, 640 high)."""
    import foonkb

    folder = tmp_path_factory.mktemp("readable")
    pages = {}
    with foonkb.connect(universal_derived_db, read_only=True) as kb:
        for goal, units in LARGEST.items():
            answer = kb.plan(goal)
            assert len(answer.steps) == units
            name = goal.replace(" ", "_")
            (folder / f"{name}.html").write_text(answer.html_text(), encoding="utf-8")
            (folder / f"{name}_notebook.html").write_text(
                f'<!DOCTYPE html><html><body style="width: 900px">{embedded(answer.html_text())}</body></html>', encoding="utf-8"
            )
            pages[goal] = (answer, folder / f"{name}.html", folder / f"{name}_notebook.html")
    return pages


def check_every_step_reads(frame, page, steps: int, every: bool = True, clicks: bool = True) -> tuple[int, int]:
    """Every step readable at the default zoom; those outside the window (``every``: each, else the
    first, middle and last of them) one click on their entry in the panel's list away, from the
    default view each time (without ``clicks``, the first view alone). Returns (steps in the window
    at first, steps outside)."""
    frame.wait_for_function("window.foonkbView && window.foonkbView.ready", timeout=30_000)
    first = frame.evaluate(STEPS)
    assert len(first) == steps
    small = [(s["id"], round(s["px"], 1)) for s in first if s["px"] < READABLE or not s["drawn"]]
    assert small == []
    if not clicks:
        return len(first), 0
    viewport = frame.evaluate("(() => { const cy = window.foonkbView.cy; return { zoom: cy.zoom(), pan: cy.pan() }; })()")
    outside = [s["id"] for s in first if not s["inside"]]
    for step in outside if every else outside[:1] + outside[len(outside) // 2 : len(outside) // 2 + 1] + outside[-1:]:
        # In braces: cy.viewport returns the graph, and Playwright would copy all of it back here
        # (40 s and 3 GB of the renderer's heap for a 30-unit tree: what crashed Chromium).
        frame.evaluate("(v) => { window.foonkbView.cy.viewport(v); }", viewport)
        if frame.locator("#step-list").count() == 0:
            frame.click("#details-body a.back")
        frame.click(f'#step-list a[data-step="{step}"]')  # the one click
        reached = frame.evaluate(ONE, step)
        assert reached["inside"] and reached["px"] >= READABLE, (step, reached)
        assert frame.locator("#details-body p.title").inner_text().startswith(f"Step {step[1:]}:")
    # Fitted to the window (the button), a click on a step too small to read zooms in on it.
    frame.click("#fit")
    if frame.evaluate("window.foonkbView.cy.zoom() * 11") < READABLE:
        box = frame.locator("#graph").bounding_box()
        for step in ("s1", f"s{steps}"):
            frame.click("#fit")
            where = frame.evaluate(f"window.foonkbView.cy.getElementById('{step}').renderedPosition()")
            page.mouse.click(box["x"] + where["x"], box["y"] + where["y"])
            reached = frame.evaluate(ONE, step)
            assert reached["inside"] and reached["px"] >= READABLE, (step, reached)
    return len(first) - len(outside), len(outside)


def test_every_step_of_the_largest_trees_reads_in_the_page_and_in_a_notebook_frame(browser, largest):  # noqa: F811
    for goal, (_, path, notebook) in largest.items():
        with Opened(browser, path) as opened:
            assert [c for c in opened.console if c[0] in ("error", "pageerror", "warning")] == []
            check_every_step_reads(opened.page, opened.page, LARGEST[goal])
        page = browser.new_page(viewport={"width": 1000, "height": 800})
        try:
            page.goto(notebook.as_uri())
            frame = page.frame_locator("iframe.foonkb-view")
            frame.locator("#graph canvas").first.wait_for(timeout=30_000)
            assert page.locator("iframe.foonkb-view").bounding_box()["height"] == 642  # 640 px and its border
            # Three of those outside, in a frame.
            check_every_step_reads(page.frames[1], page, LARGEST[goal], every=False)
        finally:
            page.close()


def test_the_kitchens_items_are_folded_into_their_steps_and_shown_on_a_click(browser, largest):  # noqa: F811
    _, path, _ = largest["greek salad"]
    with Opened(browser, path) as opened:
        folded = opened.js("window.foonkbView.folded")
        data = opened.js("window.foonkbView.data")
        objects = {o["id"]: o for o in data["objects"]}
        raw = [o["id"] for o in data["objects"] if not o["made_by"] and o["kind"] in ("kitchen", "utensil", "brought")]
        assert sorted(folded) == sorted(raw) and len(raw) > 0
        assert opened.js("window.foonkbView.cy.nodes('.folded:visible').length") == 0
        # Step 1 (cut a lemon with a knife) lists what it takes from the kitchen.
        first = opened.js("window.foonkbView.cy.getElementById('s1').data('label')")
        taken = [objects[o]["short"] for o in data["steps"][0]["inputs"] if o in folded]
        assert first.splitlines()[-1] == "with " + ", ".join(taken) == "with lemon (whole), knife"
        shown = opened.visible()
        opened.page.click("#raw")
        assert opened.visible() == shown + len(raw)
        assert opened.page.locator("#raw").inner_text() == "Fold the kitchen's items into their steps"
        opened.page.click("#raw")
        assert opened.visible() == shown


def test_no_two_objects_of_a_universal_tree_read_the_same(universal_derived_db):
    import foonkb

    with foonkb.connect(universal_derived_db, read_only=True) as kb:
        goals = [g for (g,) in kb.sql("select distinct label from goals order by 1").fetchall()]
        shorts = {}
        for goal in goals:
            answer = kb.plan(goal)
            if answer.has_view and answer.steps:
                shorts[goal] = [o["short"] for o in answer.view().data["objects"]]
    assert len(shorts) == 23
    assert {goal: [s for s, n in Counter(names).items() if n > 1] for goal, names in shorts.items()} == {g: [] for g in shorts}
    # The two butters of french toast's pan and bowl, raman's waters, by their containers.
    assert {"butter (cubed) in bowl", "butter (cubed) in pan"} <= set(shorts["french toast"])
    assert {"water in pitcher", "water in measuring cup", "water in pot", "water in bowl"} <= set(shorts["raman"])
    assert "greek salad (mixed) {tomato, onion, +9}" in shorts["greek salad"]  # alone: no container


def test_the_header_is_compact(browser, run, universal_derived_db, tmp_path):  # noqa: F811
    path = tmp_path / "around.html"
    assert run("view", "greek salad", "--db", universal_derived_db, "-o", path).exit_code == 0
    with Opened(browser, path) as opened:
        height = opened.js(
            "(() => { const h = document.querySelector('#panel h1').getBoundingClientRect();"
            " const s = document.getElementById('summary').getBoundingClientRect(); return s.bottom - h.top; })()"
        )
        assert height < 80, height  # one line of title (with its margins), two of summary
        assert opened.js("window.foonkbView.cy.zoom() * 11") >= READABLE
