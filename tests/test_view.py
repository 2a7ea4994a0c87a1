"""The HTML view of task trees (foonkb.render.view), in a real Chromium driven by Playwright.

The browser tests need Debian's chromium (``.ci/run`` installs it) and the playwright package (the
test extra); where either is missing they skip, saying so. The data tests run everywhere.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import sys
import time
from pathlib import Path

import duckdb
import pytest
from test_adapt import kb_path, kitchen_folder, write_recipe  # noqa: F401 (the omelette knowledge base's fixtures)

from foonkb.foon.model import FoonObject
from foonkb.plan.replay import Kitchen
from foonkb.render.view import tree_page
from foonkb.render.view_data import ViewStep, tree_data
from foonkb.render.view_dot import dot_text

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "data"
sys.path.insert(0, str(REPO / "bench"))
from view_load import synthetic_tree  # the benchmark's hand-made trees


def chromium() -> str | None:
    return os.environ.get("FOONKB_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def browser():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright is not installed (pip install -e '.[test]')")
    path = chromium()
    if path is None:
        pytest.skip("Debian's chromium is not installed (apt-get install chromium; .ci/run installs it)")
    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=path, args=["--no-sandbox"])
        yield launched
        launched.close()


class Opened:
    """A page loaded in the browser, with what it printed and every request it made."""

    def __init__(self, browser, path: Path, fragment: str = "") -> None:
        self.page = browser.new_page(viewport={"width": 1400, "height": 900})
        self.console: list[tuple[str, str]] = []
        self.requests: list[str] = []
        self.page.on("console", lambda m: self.console.append((m.type, m.text)))
        self.page.on("pageerror", lambda e: self.console.append(("pageerror", str(e))))
        self.page.on("request", lambda r: self.requests.append(r.url))
        started = time.perf_counter()
        self.url = path.resolve().as_uri()
        self.page.goto(self.url + fragment)
        self.page.wait_for_function("window.foonkbView && window.foonkbView.ready", timeout=30_000)
        self.seconds = time.perf_counter() - started

    def js(self, expression: str, arg=None):  # type: ignore[no-untyped-def]
        return self.page.evaluate(expression, arg)

    def count(self, selector: str) -> int:
        return self.js("(s) => window.foonkbView.cy.nodes(s).length", selector)

    def visible(self) -> int:
        return self.js("window.foonkbView.cy.nodes(':visible').length")

    def click_node(self, node_id: str) -> None:
        """A real mouse click on the node, centred in the view first."""
        self.js("(id) => { const cy = window.foonkbView.cy; cy.zoom(1.2); cy.center(cy.getElementById(id)); }", node_id)
        box = self.page.locator("#graph").bounding_box()
        where = self.js("(id) => window.foonkbView.cy.getElementById(id).renderedPosition()", node_id)
        self.page.mouse.click(box["x"] + where["x"], box["y"] + where["y"])

    def close(self) -> None:
        self.page.close()

    def __enter__(self) -> Opened:  # noqa: PYI034 (a test helper)
        return self

    def __exit__(self, *_: object) -> None:
        self.close()


def page_data(html_text: str) -> dict:
    """The JSON a page embeds (its views and kinds)."""
    found = re.search(r'<script type="application/json" id="foonkb-data">(.*?)</script>', html_text, re.DOTALL)
    assert found is not None
    return json.loads(found.group(1))


# ---- hand-made trees: kinds, depths, escaping ---------------------------------------------------

KNIFE = FoonObject("knife", (), (), None)
TOMATO = FoonObject("tomato", ("whole",), (), None)
SLICED = FoonObject("tomato", ("sliced",), (), None)
BASIL = FoonObject("basil", (), (), None)
SALAD = FoonObject("salad", ("mixed",), ("tomato", "basil"), "bowl")
BOWL = FoonObject("bowl", (), (), None)


def test_objects_are_told_apart_by_kind_and_steps_layered_by_depth():
    steps = [
        ViewStep(1, "slice", (TOMATO, KNIFE), (SLICED,), 0.8),
        ViewStep(2, "mix", (SLICED, BASIL, BOWL), (SALAD,), 0.9),
    ]
    kitchen = Kitchen([TOMATO, KNIFE, BOWL], ["knife", "bowl"])
    data = tree_data(steps, SALAD, kitchen, brought=[BASIL])
    kinds = {o["text"]: o["kind"] for o in data["objects"]}
    assert kinds == {
        "tomato (whole)": "kitchen",
        "knife": "utensil",
        "tomato (sliced)": "intermediate",
        "basil": "brought",
        "bowl": "utensil",
        "salad (mixed) containing {tomato, basil} in [bowl]": "goal",
    }
    assert [s["depth"] for s in data["steps"]] == [1, 2]
    assert [s["number"] for s in data["steps"]] == [1, 2]
    # What the replay control starts from and what each step needs and makes.
    ids = {o["text"]: o["id"] for o in data["objects"]}
    assert sorted(data["start"]) == sorted(ids[t] for t in ("tomato (whole)", "knife", "basil", "bowl"))
    assert data["steps"][1]["needs"] == [ids["tomato (sliced)"], ids["basil"], ids["bowl"]]
    assert data["steps"][0]["makes"] == [ids["tomato (sliced)"]]
    # Without the cook's basil the kitchen lacks it: drawn as needed but not available.
    assert {o["text"]: o["kind"] for o in tree_data(steps, SALAD, kitchen)["objects"]}["basil"] == "lacking"


def test_the_static_drawing_numbers_steps_ranks_them_and_draws_utensils_at_each_use():
    steps = [
        ViewStep(1, "slice", (TOMATO, KNIFE), (SLICED,), 0.8),
        ViewStep(2, "chop", (BASIL, KNIFE), (FoonObject("basil", ("chopped",), (), None),), 0.7),
        ViewStep(3, "mix", (SLICED, FoonObject("basil", ("chopped",), (), None), BOWL), (SALAD,), 0.9),
    ]
    dot = dot_text(tree_data(steps, SALAD, Kitchen([TOMATO, KNIFE, BOWL, BASIL], ["knife", "bowl"])), "salad")
    step_labels = re.findall(r'^    s\d+ \[label="([^"]*)"', dot, re.MULTILINE)
    assert step_labels == ["1. slice\\n0.80", "2. chop\\n0.70", "3. mix\\n0.90"]
    assert "{ rank=same; s1; s2; }" in dot  # both depth 1
    assert len(re.findall(r'^    o\d+_s\d+ \[label="knife"', dot, re.MULTILINE)) == 2  # one knife per use
    assert len(re.findall(r"peripheries=2", dot.split("subgraph cluster_legend")[0])) == 1  # the goal alone
    assert "shape=circle" not in dot


def test_a_label_cannot_break_out_of_the_page(tmp_path):
    evil = FoonObject("</script><script>alert(1)</script>", ("<b>raw</b>",), (), None)
    page = tree_page("t", ["x"], [ViewStep(1, "mix", (evil,), (SALAD,), 0.5)], SALAD, None)
    assert page.count("</script>") == 4  # the data and the three scripts close, nothing else
    assert page_data(page)["views"][0]["objects"][0]["label"] == evil.label


# ---- in the browser -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def greek_salad(universal_derived_db, tmp_path_factory):
    """The universal FOON's greek salad tree (idfs, 30 units) as a page."""
    import foonkb

    with foonkb.connect(universal_derived_db, read_only=True) as kb:
        answer = kb.plan("greek salad")
        path = tmp_path_factory.mktemp("view") / "greek_salad.html"
        path.write_text(answer.html_text(), encoding="utf-8")
        yield answer, path


def test_a_page_loads_offline_with_one_node_per_unit_and_per_object(browser, greek_salad):
    answer, path = greek_salad
    with Opened(browser, path) as opened:
        assert [c for c in opened.console if c[0] in ("error", "pageerror", "warning")] == []
        assert opened.requests == [opened.url]  # the page itself, nothing else
        distinct = {o.key for step in answer.steps for o in step.inputs + step.outputs}
        assert len(answer.steps) == 30
        assert opened.count('[node = "step"]') == 30
        assert opened.count('[node = "object"]') == len(distinct)
        assert opened.count('[kind = "goal"]') == 1
        legend = opened.page.locator("#legend-list li").all_inner_texts()
        assert legend == ["goal", "kitchen item", "utensil", "made by a step", "step (the robot's)"]


def test_clicking_a_step_shows_its_inputs_and_outputs(browser, greek_salad):
    answer, path = greek_salad
    with Opened(browser, path) as opened:
        for number in (1, 17, 30):
            opened.click_node(f"s{number}")
            step = answer.steps[number - 1]
            details = opened.page.locator("#details-body")
            assert details.locator("p.title").inner_text() == f"Step {number}: {step.motion}"
            assert details.locator("ul.inputs li").all_inner_texts() == [o.describe() for o in step.inputs]
            assert details.locator("ul.outputs li").all_inner_texts() == [o.describe() for o in step.outputs]


def test_the_replay_control_steps_to_the_goal(browser, greek_salad):
    answer, path = greek_salad
    with Opened(browser, path) as opened:
        status = opened.page.locator("#replay-status")
        for k in range(1, len(answer.steps) + 1):
            opened.page.click("#replay-next")
            assert status.get_attribute("data-step") == str(k)
            # the goal is made by the last step only
            assert status.get_attribute("data-goal-available") == ("yes" if k == len(answer.steps) else "no")
        assert status.inner_text().endswith("the goal is available.")
        assert opened.count(".unavailable") == 0  # at the end everything of the tree is there
        opened.page.click("#replay-start")
        assert status.get_attribute("data-step") == "0"
        # Before the first step exactly the kitchen's objects (and utensils) are available.
        starting = opened.js("window.foonkbView.data.start.length")
        assert opened.count('.available[node = "object"]') == starting


def test_a_tree_that_does_not_replay_stops_where_validate_does(browser, run, sample_derived_db, tmp_path):
    import foonkb

    with foonkb.connect(sample_derived_db, read_only=True) as kb:
        answer = kb.plan("lemonade", strategy="paper-h2")
    assert answer.status == "does not replay"
    path = tmp_path / "lemonade.html"
    path.write_text(answer.html_text(), encoding="utf-8")
    with Opened(browser, path) as opened:
        opened.page.click("#replay-end")
        failure = answer.replay.failure
        lacking = "; ".join(o.describe() for o in failure.lacking)
        assert opened.page.locator("#replay-status").inner_text() == (
            f"Step {failure.step} ({failure.motion}) cannot run: it needs {lacking}, which no earlier step makes."
        )
        assert opened.count('[kind = "lacking"]') == len(failure.lacking)


def test_collapsing_the_last_step_leaves_it_and_its_outputs(browser, greek_salad):
    answer, path = greek_salad
    with Opened(browser, path) as opened:
        total = opened.visible()
        last = f"s{len(answer.steps)}"
        opened.js("(id) => window.foonkbView.toggleCollapse(id)", last)
        outputs = {o.key for o in answer.steps[-1].outputs}
        assert opened.visible() == 1 + len(outputs)
        opened.js("(id) => window.foonkbView.toggleCollapse(id)", last)
        assert opened.visible() == total
        # An inner step by double-click: what it hides feeds nothing still shown but itself.
        opened.click_node("s21")
        opened.page.click("#collapse")
        hidden = opened.js("window.foonkbView.cy.nodes(':hidden').map(n => n.id())")
        assert hidden and "s21" not in hidden
        steps = {s["id"]: s for s in opened.js("window.foonkbView.data.steps")}
        shown = [s for sid, s in steps.items() if sid not in hidden and sid != "s21"]
        hidden_outputs = {o for sid in hidden if sid in steps for o in steps[sid]["outputs"]}
        assert not any(set(s["inputs"]) & hidden_outputs for s in shown)
        assert opened.page.locator("#collapse").inner_text() == "Expand what feeds it"
        opened.page.click("#collapse")
        assert opened.visible() == total


def test_search_finds_objects_by_text(browser, greek_salad):
    answer, path = greek_salad
    with Opened(browser, path) as opened:
        opened.page.fill("#search-box", "feta")
        distinct = {o.key: o for step in answer.steps for o in step.inputs + step.outputs}
        expected = sum("feta" in o.describe().lower() for o in distinct.values())
        assert expected > 0
        assert opened.page.locator("#search-status").inner_text() == f"{expected} objects match"
        assert opened.count(".match") == expected


def test_a_screenshot_is_not_blank(browser, greek_salad, tmp_path):
    from PIL import Image

    _, path = greek_salad
    with Opened(browser, path) as opened:
        shot = tmp_path / "graph.png"
        opened.page.locator("#graph").screenshot(path=str(shot))
        image = Image.open(shot).convert("RGB")
        background = image.getpixel((1, 1))
        pixels = list(image.get_flattened_data()) if hasattr(image, 'get_flattened_data') else list(image.getdata())
        drawn = sum(p != background for p in pixels) / len(pixels)
        assert drawn > 0.02, f"only {drawn:.1%} of the graph is drawn"
        assert len(set(pixels)) > 20  # node colours, text and edges


def test_a_100_unit_tree_is_drawn_whole_and_says_when(browser, tmp_path):
    """A tree of 101 units (303 nodes) is drawn whole, and the page measures when its first frame
    was on the canvas (window.foonkbView.sinceNavigation), which bench/view_load.py reads against
    the 2 s target. No time is asserted here: on a shared machine a CI run beside other work
    measured 2.1-2.4 s for what takes 1.67 s alone (the brief: speed targets live in benchmarks)."""
    steps, goal, kitchen = synthetic_tree(101)
    path = tmp_path / "big.html"
    path.write_text(tree_page("big", ["101 units"], steps, goal, kitchen), encoding="utf-8")
    opened = Opened(browser, path)
    assert opened.count('[node = "step"]') == 101 and opened.count('[node = "object"]') == 202
    drawn = opened.js("window.foonkbView.sinceNavigation")
    opened.close()
    assert isinstance(drawn, (int, float)) and drawn > 0


# ---- the commands -----------------------------------------------------------------------------


def test_plan_all_html_writes_a_page_per_goal_and_an_index(browser, run, sample_derived_db, tmp_path):
    out = tmp_path / "pages"
    result = run("plan", "--all", "-f", "html", "-o", out, "--db", sample_derived_db)
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    goals = con.execute("select count(*) from goals").fetchone()[0]
    con.close()
    pages = sorted(p.name for p in out.iterdir())
    assert "index.html" in pages and len(pages) == 1 + goals
    index = (out / "index.html").read_text()
    assert index.count("<tr><td>") == goals * 9  # every goal under the nine tree strategies
    with Opened(browser, out / "scrambled_eggs.html", "#h1") as opened:
        names = opened.page.locator("#view-select option").all_inner_texts()
        assert names == ["idfs", "h1", "h2", "fewest-units", "most-reliable", "fewest-inputs", "paper-idfs", "paper-h1", "paper-h2"]
        assert opened.js("window.foonkbView.data.name") == "h1"
        h1 = json.loads(run("plan", "scrambled eggs", "-s", "h1", "-f", "json", "--db", sample_derived_db).stdout)
        assert opened.count('[node = "step"]') == h1["units"]
        opened.page.select_option("#view-select", "h2")
        assert opened.js("window.foonkbView.data.name") == "h2" and opened.page.url.endswith("#h2")


def test_view_shows_the_units_around_an_object(browser, run, sample_derived_db, tmp_path):
    path = tmp_path / "around.html"
    result = run("view", "salad", "--db", sample_derived_db, "-o", path)
    assert result.exit_code == 0, result.output
    con = duckdb.connect(str(sample_derived_db), read_only=True)
    (salad,) = con.execute("select object_id from goals where label = 'salad'").fetchone()
    near = con.execute(
        "select count(distinct unit_id) from (select unit_id from unit_outputs where object_id = $o "
        "union all select unit_id from unit_inputs where object_id = $o)", {"o": salad}
    ).fetchone()[0]
    con.close()
    data = page_data(path.read_text())["views"][0]
    assert len(data["steps"]) >= near > 0
    assert [o["kind"] for o in data["objects"]].count("focus") == 1
    with Opened(browser, path) as opened:
        assert opened.page.locator("#replay").is_hidden()
        assert opened.count('[kind = "focus"]') == 1


def test_an_adapted_tree_marks_its_adapted_and_added_steps(browser, run, kb_path, tmp_path):  # noqa: F811
    """test_adapt's hand-made omelette knowledge base; the recipe adds tomato, which the dish lacks."""
    recipe = write_recipe(
        tmp_path,
        "tomato-omelette.json",
        {"id": "t1", "type": "omelet", "ingredients": [{"object": "egg", "state": "cracked"}, {"object": "tomato", "state": "chopped"}]},
    )
    db = kb_path
    path = tmp_path / "adapted.html"
    result = run("adapt", recipe, "--db", db, "-f", "html", "-o", path)
    assert result.exit_code == 0, result.output
    as_json = json.loads(run("adapt", recipe, "--db", db, "-f", "json").stdout)
    changes = [s["change"] for s in as_json["steps"]]
    assert "added" in changes or "adapted" in changes
    with Opened(browser, path) as opened:
        assert opened.count('[change = "added"]') == changes.count("added")
        assert opened.count('[change = "adapted"]') == changes.count("adapted")
        opened.page.click("#replay-end")
        assert opened.page.locator("#replay-status").get_attribute("data-goal-available") == "yes"


def test_steps_planned_with_a_human_helper_say_who_does_them(browser, universal_derived_db, tmp_path):
    import foonkb

    with foonkb.connect(universal_derived_db, read_only=True) as kb:
        answer = kb.plan("greek salad", strategy="with-human", success=0.5)
    humans = [n for n, s in enumerate(answer.steps, start=1) if s.by == "human"]
    assert answer.status == "valid" and 0 < len(humans) < len(answer.steps)
    path = tmp_path / "helped.html"
    path.write_text(answer.html_text(), encoding="utf-8")
    with Opened(browser, path) as opened:
        assert opened.js("window.foonkbView.cy.nodes('[actor = \"human\"]').map(n => n.id())") == [f"s{n}" for n in humans]
        assert "step (the human helper's)" in opened.page.locator("#legend-list li").all_inner_texts()
        opened.click_node(f"s{humans[0]}")
        assert "done by the human" in opened.page.locator("#details-body").inner_text()


def test_clicking_an_object_shows_it_whole_with_the_steps_around_it(browser, greek_salad):
    answer, path = greek_salad
    with Opened(browser, path) as opened:
        goal = opened.js("window.foonkbView.data.goal")
        opened.click_node(goal)
        text = opened.page.locator("#details-body").inner_text()
        assert text.splitlines()[0] == answer.tree.goal.obj.describe()
        assert "kind: goal" in text and f"made by step {len(answer.steps)}" in text and "used by step none" in text


def test_the_greek_salad_drawing_has_the_size_docs_views_states(greek_salad, tmp_path):
    """docs/views.md: the 30-unit tree draws 4595x2421 px (with Debian's Graphviz, as .ci/run installs it)."""
    if shutil.which("dot") is None:
        pytest.skip("Graphviz's dot is not installed (apt-get install graphviz; .ci/run installs it)")
    from PIL import Image

    from foonkb.render.graphviz import render_dot

    answer, _ = greek_salad
    shot = tmp_path / "greek.png"
    shot.write_bytes(render_dot(answer.dot_text(), "png"))
    assert Image.open(shot).size == (4595, 2421)


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_page_is_not_written_to_a_terminal(sample_derived_db):
    """plan -f html and view with no -o, standard output a terminal: refused, nothing printed."""
    import pty
    import select
    import subprocess

    foonkb_program = Path(sys.executable).parent / "foonkb"
    for command in (["plan", "tea", "-f", "html"], ["view", "tea"]):
        leader, follower = pty.openpty()
        done = subprocess.run(
            [str(foonkb_program), *command, "--db", str(sample_derived_db)], stdout=follower, stderr=subprocess.PIPE, text=True,
            check=False,
        )
        os.close(follower)
        ready, _, _ = select.select([leader], [], [], 0)
        try:
            printed = os.read(leader, 65536) if ready else b""
        except OSError:  # the terminal was closed with nothing written to it
            printed = b""
        os.close(leader)
        assert done.returncode == 2, done.stderr
        assert "is not for the terminal: give -o FILE.html" in done.stderr and printed == b""
