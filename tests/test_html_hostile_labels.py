"""Labels that HTML would read inside a <script> element leave the page whole (issue 45, 4).

The page embeds its data as JSON in <script type="application/json">. Escaping only "</" let a
label holding "<!--<script>" put the HTML parser in its "script data double escaped" state, in
which the data element's own </script> no longer ends it: the viewer's scripts were swallowed
and nothing was drawn, silently. Every "<", ">" and "&" (and U+2028, U+2029) is now written as
\\uXXXX, which JSON reads back as the same character."""

from __future__ import annotations

import re

from test_view import Opened, browser, page_data  # noqa: F401 (the browser fixture: skips without chromium)

from foonkb.foon.model import FoonObject
from foonkb.plan.replay import Kitchen
from foonkb.render.view import ViewStep, tree_page

HOSTILE = [
    "<!--<script>",
    "</script><script>alert(1)</script>",
    "<!-- -->",
    "]]> & &amp; <b>",
    "line\u2028separator\u2029paragraph",
    "back\\slash<",
]


def hostile_page() -> tuple[str, list[FoonObject], FoonObject]:
    made = [FoonObject(label, (label,), (label,), label) for label in HOSTILE]
    goal = FoonObject("<!--<script> goal", ("<!--",), (), "<script>")
    knife = FoonObject("knife", (), (), None)
    steps = [ViewStep(1, "<!--<script>mix", (made[0], knife), (made[1],), 0.5)]
    steps += [ViewStep(i + 1, f"step {i}", (made[i],), (made[i + 1],), 0.5) for i in range(1, len(made) - 1)]
    steps.append(ViewStep(len(made), "finish", (made[-1],), (goal,), 0.5))
    kitchen = Kitchen([made[0], knife], ["knife"])
    return tree_page("<!--<script> tree", ["<!--<script> summary"], steps, goal, kitchen), made, goal


def data_block(page: str) -> str:
    found = re.search(r'<script type="application/json" id="foonkb-data">(.*?)</script>', page, re.DOTALL)
    assert found is not None
    return found.group(1)


def test_the_data_block_holds_no_character_html_reads_in_a_script():
    page, made, goal = hostile_page()
    block = data_block(page)
    for character in "<>&\u2028\u2029":
        assert character not in block
    assert page.count("</script>") == 4  # the data and the three scripts close, nothing else
    labels = {o["label"] for o in page_data(page)["views"][0]["objects"]}
    assert labels == {o.label for o in made} | {goal.label, "knife"}  # read back exactly


def test_the_tree_of_hostile_labels_is_drawn_in_chromium(browser, tmp_path):  # noqa: F811
    page, made, goal = hostile_page()
    path = tmp_path / "hostile.html"
    path.write_text(page, encoding="utf-8")
    with Opened(browser, path) as opened:  # waits for the viewer to say it is ready
        assert opened.count('[node = "step"]') == len(made)
        assert opened.count('[node = "object"]') == len(made) + 2  # the knife and the goal
        parsed = opened.js("window.foonkbView.data.objects.map(o => o.label)")
        assert sorted(parsed) == sorted([o.label for o in made] + [goal.label, "knife"])  # as written
        # Each object is drawn with its label first (the drawing wraps lines at spaces).
        drawn = opened.js("window.foonkbView.cy.nodes('[node = \"object\"]').map(n => [n.id(), n.data('label')])")
        label_of = {o["id"]: o["label"] for o in opened.js("window.foonkbView.data.objects")}
        squeezed = lambda text: re.sub(r"\s+", "", text)
        assert all(squeezed(text).startswith(squeezed(label_of[node])) for node, text in drawn)
        assert opened.page.title() == "<!--<script> tree"
        assert [c for c in opened.console if c[0] in ("error", "pageerror")] == []
        assert opened.js("document.querySelectorAll('script').length") == 4
