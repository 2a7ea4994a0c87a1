"""An Answer in a real notebook: executed headless by nbclient, its display opened in Chromium."""

from __future__ import annotations

import pytest
from conftest import DATA
from test_view import browser  # noqa: F401 (the browser fixture)


def test_a_notebook_shows_the_interactive_view(tmp_path, browser):  # noqa: F811
    nbformat = pytest.importorskip("nbformat", reason="nbformat is not installed (pip install -e '.[test]')")
    nbclient = pytest.importorskip("nbclient", reason="nbclient is not installed (pip install -e '.[test]')")
    pytest.importorskip("ipykernel", reason="ipykernel is not installed (pip install -e '.[test]')")
    notebook = nbformat.v4.new_notebook()
    notebook.cells = [
        nbformat.v4.new_code_cell(
            f"import foonkb\nkb = foonkb.connect({str(tmp_path / 'kb.duckdb')!r})\n"
            f"kb.load({str(DATA)!r})\nkb.derive()\nanswer = kb.plan('scrambled eggs')"
        ),
        nbformat.v4.new_code_cell("answer"),
        nbformat.v4.new_code_cell("len(answer.steps), answer.status"),
    ]
    nbclient.NotebookClient(notebook, timeout=300, kernel_name="python3").execute()
    (shown,) = [o for o in notebook.cells[1].outputs if o["output_type"] == "execute_result"]
    bundle = shown["data"]
    assert {"text/html", "text/markdown", "text/plain"} <= set(bundle)
    assert bundle["text/html"].count('<iframe class="foonkb-view"') == 1
    steps, status = eval(notebook.cells[2].outputs[0]["data"]["text/plain"])
    assert status == "valid" and steps > 0
    # The notebook's HTML output, opened as a frontend would show it: the view inside draws the tree.
    path = tmp_path / "output.html"
    path.write_text(f"<!DOCTYPE html><html><body>{bundle['text/html']}</body></html>", encoding="utf-8")
    page = browser.new_page()
    try:
        page.goto(path.as_uri())
        frame = page.frame_locator("iframe.foonkb-view")
        frame.locator("#graph canvas").first.wait_for(timeout=30_000)
        inner = page.frames[1]
        inner.wait_for_function("window.foonkbView && window.foonkbView.ready")
        assert inner.evaluate("window.foonkbView.cy.nodes('[node = \"step\"]').length") == steps
    finally:
        page.close()
