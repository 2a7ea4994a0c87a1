"""The viewer once per notebook: ten displayed answers carry their trees' data and one viewer.

A notebook of the universal FOON's ten largest plans is run headless (nbclient), saved, read back,
and its outputs opened in Chromium as a front end shows them: every answer's tree draws.
"""

from __future__ import annotations

import pytest
from test_view import browser  # noqa: F401 (the browser fixture)

from foonkb.render import view

# The universal FOON's goals with the largest plans (the default strategy), and their sizes.
LARGEST = {
    "beef stroganoff": 49,
    "shrimp mango salad": 43,
    "raman": 37,
    "french toast": 34,
    "greek salad": 30,
    "cheese pizza": 30,
    "grilled cheese sandwich": 26,
    "chocolate chip muffin": 23,
    "salmon": 22,
    "carrot salad": 22,
}


def test_the_viewer_comes_with_the_first_answer_and_again_when_its_cell_is_rerun(monkeypatch):
    monkeypatch.setattr(view, "_viewer_shown", {"shown": False, "cell": None})
    data = view.tree_data([], None, None)
    shown = []
    for cell in ("c1", "c2", "c1", None):
        monkeypatch.setattr(view, "_kernel_cell", lambda cell=cell: (True, cell))
        shown.append(view.notebook_html("t", [view.View("tree", ("x",), data)]).count('type="application/x-foonkb-viewer"'))
    assert shown == [1, 0, 1, 0]
    assert round(len(view.viewer_element()) / 1e6, 1) == 0.2  # MB, as docs/views.md says
    # Outside a kernel: the self-contained page, scripts inline.
    monkeypatch.setattr(view, "_kernel_cell", lambda: (False, None))
    alone = view.notebook_html("t", [view.View("tree", ("x",), data)])
    assert "application/x-foonkb-viewer" not in alone and alone.count("&lt;script&gt;") == 3


@pytest.mark.slow
def test_ten_answers_make_a_notebook_under_a_megabyte_that_draws_every_tree_when_reopened(
    tmp_path, browser, universal_derived_db  # noqa: F811
):
    nbformat = pytest.importorskip("nbformat", reason="nbformat is not installed (pip install -e '.[test]')")
    nbclient = pytest.importorskip("nbclient", reason="nbclient is not installed (pip install -e '.[test]')")
    pytest.importorskip("ipykernel", reason="ipykernel is not installed (pip install -e '.[test]')")
    notebook = nbformat.v4.new_notebook()
    notebook.cells = [nbformat.v4.new_code_cell(f"import foonkb\nkb = foonkb.connect({str(universal_derived_db)!r}, read_only=True)")]
    notebook.cells += [nbformat.v4.new_code_cell(f"kb.plan({goal!r})") for goal in LARGEST]
    nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3").execute()
    saved = tmp_path / "ten.ipynb"
    nbformat.write(notebook, str(saved))
    size = saved.stat().st_size
    assert size < 1_000_000, f"{size} bytes"
    text = saved.read_text(encoding="utf-8")
    assert text.count('type=\\"application/x-foonkb-viewer\\"') == 1  # the viewer once
    assert text.count('<iframe class=\\"foonkb-view\\"') == 10

    # Reopened: the saved outputs, in order, in one page as a front end renders them.
    reopened = nbformat.read(str(saved), as_version=4)
    outputs = [
        output["data"]["text/html"]
        for cell in reopened.cells[1:]
        for output in cell.outputs
        if output["output_type"] == "execute_result"
    ]
    assert len(outputs) == 10
    page_path = tmp_path / "outputs.html"
    page_path.write_text(
        "<!DOCTYPE html><html><body>" + "".join(f'<div class="output">{o}</div>' for o in outputs) + "</body></html>",
        encoding="utf-8",
    )
    page = browser.new_page(viewport={"width": 1100, "height": 900})
    requests: list[str] = []
    problems: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    page.on("console", lambda m: problems.append(m.text) if m.type in ("error", "warning") else None)
    page.on("pageerror", lambda e: problems.append(str(e)))
    try:
        page.goto(page_path.as_uri())
        frames = [f for f in page.frames if f != page.main_frame]
        assert len(frames) == 10
        drawn = []
        for frame in frames:
            frame.wait_for_function("window.foonkbView && window.foonkbView.ready", timeout=60_000)
            drawn.append(frame.evaluate("window.foonkbView.cy.nodes('[node = \"step\"]').length"))
        assert drawn == list(LARGEST.values())
        assert problems == []
        assert {r for r in requests} <= {page_path.as_uri(), "about:srcdoc"}  # offline: nothing fetched
    finally:
        page.close()

    # A later answer's output alone (the first answer's cell cleared): the frame says why it is empty.
    alone = tmp_path / "alone.html"
    alone.write_text(f"<!DOCTYPE html><html><body>{outputs[1]}</body></html>", encoding="utf-8")
    page = browser.new_page()
    try:
        page.goto(alone.as_uri())
        frame = page.frames[1]
        frame.wait_for_selector("#graph.missing-viewer")
        assert frame.inner_text("#graph").startswith("The viewer is not on this page")
    finally:
        page.close()
