"""Trees that read at any size: the universal FOON's largest trees in Chromium, in the browser page
and in a notebook's 640 px frame. Every step's label is at least 10 px high at the default zoom
(Cytoscape's zoom times the label's font size) or one click away; objects that would read the same
are named with their containers; the kitchen's raw items and utensils are folded into their steps;
the page's header is compact.
"""

from __future__ import annotations

import contextlib
from collections import Counter

import pytest
from test_view import Opened, browser  # noqa: F401 (the browser fixture)

from foonkb.render.answer import page_title
from foonkb.render.view import embedded, frame_page, viewer_element

READABLE = 10  # px: the least height of a step's label
# The universal FOON's five largest plans (the default strategy), and their sizes.
LARGEST = {"beef stroganoff": 49, "shrimp mango salad": 43, "raman": 37, "french toast": 34, "greek salad": 30}

# A step on the screen: its label's height (Cytoscape's zoom times the label's font size, and
# the label's box as drawn, per line), whether the label is drawn, and whether the step lies
# inside the graph's window.
MEASURE = """const cy = window.foonkbView.cy, w = cy.width(), h = cy.height();
  function measure(n) {
    const b = n.renderedBoundingBox({ includeLabels: false });
    const label = n.renderedBoundingBox({ includeNodes: false, includeEdges: false, includeLabels: true, includeOverlays: false });
    return { id: n.id(), px: cy.zoom() * parseFloat(n.style("font-size")), line: label.h / n.data("label").split("\\n").length,
      drawn: n.style("label") !== "" && n.visible(), inside: b.x1 >= 0 && b.y1 >= 0 && b.x2 <= w && b.y2 <= h };
  }"""
STEPS = "() => { " + MEASURE + " return cy.nodes('[node = \"step\"]').map(measure); }"
ONE = "(id) => { " + MEASURE + " return measure(cy.getElementById(id)); }"


def reads(measured: dict) -> bool:
    return measured["drawn"] and measured["px"] >= READABLE and measured["line"] >= READABLE


@pytest.fixture(scope="module")
def planned(universal_derived_db):
    """Every listed goal of the universal FOON planned (the default strategy): goal -> (answer,
    its view's data), for the goals with a tree to look at."""
    import foonkb

    with foonkb.connect(universal_derived_db, read_only=True) as kb:
        goals = [g for (g,) in kb.sql("select distinct label from goals order by 1").fetchall()]
        answers = {goal: kb.plan(goal) for goal in goals}
        return {goal: (a, a.view()) for goal, a in answers.items() if a.has_view and a.steps}


@pytest.fixture(scope="module")
def largest(planned, tmp_path_factory):
    """The five largest trees, each as a page and as a notebook shows it in a kernel: the viewer
    once on the notebook's page, the answer's frame (640 px high) in a 900 px wide cell."""
    sizes = sorted(((len(a.steps), goal) for goal, (a, _) in planned.items()), reverse=True)
    assert {goal: units for units, goal in sizes[:5]} == LARGEST
    folder = tmp_path_factory.mktemp("readable")
    pages = {}
    for goal in LARGEST:
        answer, view = planned[goal]
        name = goal.replace(" ", "_")
        (folder / f"{name}.html").write_text(answer.html_text(), encoding="utf-8")
        frame = embedded(frame_page(page_title([answer]), [view]))
        (folder / f"{name}_notebook.html").write_text(
            f'<!DOCTYPE html><html><body style="width: 900px">{viewer_element()}{frame}</body></html>', encoding="utf-8"
        )
        pages[goal] = (answer, folder / f"{name}.html", folder / f"{name}_notebook.html")
    return pages


def check_every_step_reads(frame, page, steps: int) -> list[str]:
    """Every step's label at least 10 px high at the default zoom; each step outside the window
    one click on its entry in the panel's list away (from the default view each time); fitted to
    the window, the first and last steps one click on them away. Returns the steps in the window
    at first."""
    frame.wait_for_function("window.foonkbView && window.foonkbView.ready", timeout=60_000)
    first = frame.evaluate(STEPS)
    assert len(first) == steps
    small = [(s["id"], round(s["px"], 1), round(s["line"], 1)) for s in first if not reads(s)]
    assert small == []
    viewport = frame.evaluate("(() => { const cy = window.foonkbView.cy; return { zoom: cy.zoom(), pan: cy.pan() }; })()")
    outside = [s["id"] for s in first if not s["inside"]]
    for step in outside:
        # In braces: cy.viewport returns the graph, and Playwright would copy all of it back here
        # (40 s and 3 GB of the renderer's heap for a 30-unit tree: what crashed Chromium).
        frame.evaluate("(v) => { window.foonkbView.cy.viewport(v); }", viewport)
        if frame.locator("#step-list").count() == 0:
            frame.click("#details-body a.back")
        frame.click(f'#step-list a[data-step="{step}"]')  # the one click
        reached = frame.evaluate(ONE, step)
        assert reached["inside"] and reads(reached), (step, reached)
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
            assert reached["inside"] and reads(reached), (step, reached)
    return [s["id"] for s in first if s["inside"]]


def test_every_step_of_the_largest_trees_reads_in_the_page_and_in_a_notebook_frame(browser, largest):  # noqa: F811
    for goal, (_, path, notebook) in largest.items():
        with Opened(browser, path) as opened:
            assert [c for c in opened.console if c[0] in ("error", "pageerror", "warning")] == []
            first = check_every_step_reads(opened.page, opened.page, LARGEST[goal])
            if goal == "greek salad":  # as docs/views.md says: step 1 and the steps below it
                assert first == ["s1", "s9", "s10", "s11", "s17"]
        page = browser.new_page(viewport={"width": 1000, "height": 800})
        console: list[tuple[str, str]] = []
        page.on("console", lambda m, console=console: console.append((m.type, m.text)))
        page.on("pageerror", lambda e, console=console: console.append(("pageerror", str(e))))
        try:
            page.goto(notebook.as_uri())
            frame = page.frame_locator("iframe.foonkb-view")
            frame.locator("#graph canvas").first.wait_for(timeout=30_000)
            assert page.locator("iframe.foonkb-view").bounding_box()["height"] == 642  # 640 px and its border
            first = check_every_step_reads(page.frames[1], page, LARGEST[goal])
            if goal == "greek salad":
                assert first == ["s1", "s10", "s11", "s17"]
            assert [c for c in console if c[0] in ("error", "pageerror", "warning")] == []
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
        _wait_for_visible(opened, shown + len(raw))
        assert opened.page.locator("#raw").inner_text() == "Fold the kitchen's items into their steps"
        opened.page.click("#raw")
        _wait_for_visible(opened, shown)


def _wait_for_visible(opened, count: int) -> None:  # type: ignore[no-untyped-def]
    """Until ``count`` nodes are visible (the button's click reached the page: under load it can
    come a moment after Playwright's click returns); else the assertion shows the count seen."""
    with contextlib.suppress(Exception):  # Playwright's TimeoutError: the assertion says what was seen
        opened.page.wait_for_function("n => window.foonkbView.cy.nodes(':visible').length === n", arg=count, timeout=15_000)
    assert opened.visible() == count


# The pairs of nodes drawn over each other (their boxes, labels aside, within 1 px).
OVERLAPS = """() => {
  const shown = window.foonkbView.cy.nodes(':visible').map(n => [n.id(), n.boundingBox({ includeLabels: false })]);
  const pairs = [];
  shown.forEach(([a, p], i) => shown.slice(i + 1).forEach(([b, q]) => {
    if (p.x1 + 1 < q.x2 && q.x1 + 1 < p.x2 && p.y1 + 1 < q.y2 && q.y1 + 1 < p.y2) { pairs.push([a, b]); }
  }));
  return pairs;
}"""


def test_no_node_is_drawn_over_another_with_the_kitchens_items_folded_or_shown(browser, largest):  # noqa: F811
    for goal, (_, path, _) in largest.items():
        with Opened(browser, path) as opened:
            assert (goal, opened.js(OVERLAPS)) == (goal, [])
            opened.page.click("#raw")
            assert (goal, opened.js(OVERLAPS)) == (goal, [])


def test_no_two_objects_of_a_universal_tree_read_the_same(planned):
    shorts = {goal: [o["short"] for o in view.data["objects"]] for goal, (_, view) in planned.items()}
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


def test_a_neighbourhood_opens_on_the_object_asked_about(browser, run, universal_derived_db, tmp_path):  # noqa: F811
    """``foonkb view`` of water in a bowl (object 129): 60 units, too many to read fitted; the page
    opens with labels 12 px high and the object asked about in the middle of the window."""
    path = tmp_path / "water.html"
    done = run("view", "129", "--db", universal_derived_db, "-o", path)
    assert done.exit_code == 0 and "60 of " in done.output
    with Opened(browser, path) as opened:
        steps = opened.js(STEPS)
        assert len(steps) == 60 and [s["id"] for s in steps if not reads(s)] == []
        focus = opened.js(
            "(() => { const cy = window.foonkbView.cy, n = cy.nodes('[kind = \"focus\"]'), p = n.renderedPosition();"
            " return [n.data('label'), Math.round(p.x - cy.width() / 2), Math.round(p.y - cy.height() / 2)]; })()"
        )
        assert focus == ["water in bowl", 0, 0]
        assert opened.js(OVERLAPS) == []
