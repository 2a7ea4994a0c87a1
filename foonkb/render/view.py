"""Task trees you can look at: one self-contained HTML page per tree, for a browser or a notebook.

The last stage of the pipeline (parse → facts → rules → queries → plan → **view**). A page embeds
its data as JSON and, inline, the vendored Cytoscape.js and cytoscape-dagre (``foonkb/render/static/``,
from the npm registry with their licences, see ``VENDORED.md``) and foonkb's own ``view.js`` and
``view.css``: it opens from a file with no network and no server.

What a page shows: one node per unit (a box, numbered in execution order, with its motion, its
success rate and, planned with a human helper, who does it; adapted and added steps marked) and
one node per distinct object, told apart by kind (:data:`KINDS`: the goal, kitchen items,
utensils, what the cook brings, intermediate objects, and objects a step lacks), with a legend;
layered by depth (dagre), utensils beside the step that first uses them so a shared knife does not
pull edges across the picture. Hover or click shows an object in full; clicking a step lists its
inputs and outputs; a step's sub-tree collapses and expands; a search box finds objects; a replay
control steps through execution, marking what is available after each step, from the same
needed-and-made sets :func:`foonkb.plan.replay.replay` uses.

The page's data, one set of kinds for the page and the static drawing, is built in
:mod:`foonkb.render.view_data`; the drawing's DOT in :mod:`foonkb.render.view_dot`. :func:`tree_page`
draws a tree, :func:`neighbourhood_page` the units around one object of the
corpus (``foonkb view``), :func:`index_page` links a folder of pages (``plan --all -f html``).
"""

from __future__ import annotations

import html
import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from importlib import resources

from foonkb.foon.model import FoonObject
from foonkb.plan.planner import Goal, Planner
from foonkb.plan.replay import Kitchen
from foonkb.plan.strategies import NEIGHBOURHOOD_LIMIT
from foonkb.render.view_data import (
    KINDS,
    STEP_KINDS,
    ViewStep,
    legend_rows,
    neighbourhood_data,
    tree_data,
)
from foonkb.runtime.resources import query_text

# ViewStep and tree_data are read from here too (adapt, consolidate, notebooks).
__all__ = ["View", "ViewStep", "index_page", "neighbourhood_page", "object_page", "page", "tree_data", "tree_page"]

def _asset(name: str) -> str:
    return resources.files("foonkb.render").joinpath("static", name).read_text(encoding="utf-8")


# Characters JSON's strings may hold that HTML reads inside a <script> element: "<" ("</script>",
# "<!--<script>", which makes the parser swallow the scripts after it), ">" and "&" for good
# measure, and the line separators older JavaScript took for line ends. JSON gives each as \uXXXX,
# which only a string can hold, so the data the page parses is the same.
_SCRIPT_ESCAPES = {ord(c): f"\\u{ord(c):04x}" for c in "<>&\u2028\u2029"}


def _script_json(data: object) -> str:
    """JSON safe inside a <script> element: no "<" at all, so nothing in it can end the element or
    change how HTML reads it."""
    return json.dumps(data, ensure_ascii=False).translate(_SCRIPT_ESCAPES)


@dataclass(frozen=True)
class View:
    """One graph of a page: its name (a strategy; the page's selector shows it), the lines that
    say what it is, and its data (:func:`tree_data` or :func:`neighbourhood_data`)."""

    name: str
    summary: tuple[str, ...]
    data: dict[str, object]


def _bundle(views: Sequence[View]) -> dict[str, object]:
    """The JSON a page's view.js reads: each view with its legend, and the kinds."""
    if not views:
        raise ValueError("a page shows at least one view")
    return {
        "views": [
            {"name": v.name, "summary": list(v.summary), "legend": [[kind, step] for kind, step, _ in legend_rows(v.data)]}
            | v.data
            for v in views
        ],
        "kinds": [{"kind": k, "css": f"object-{k}", "text": t} for k, t in KINDS]
        + [{"kind": k, "css": f"step-{k}", "text": t, "step": True} for k, t in STEP_KINDS],
    }


def _body(title: str, views: Sequence[View]) -> str:
    """The page's markup: the graph, and the panel beside it."""
    selector = (
        '<label for="view-select">Strategy</label> <select id="view-select">'
        + "".join(f'<option value="{i}">{html.escape(v.name)}</option>' for i, v in enumerate(views))
        + "</select>"
    )
    return f"""<main id="foonkb-view">
<div id="graph" aria-label="task tree"></div>
<aside id="panel">
<h1 title="{html.escape(title, quote=True)}">{html.escape(title)}</h1>
<div id="choose"{"" if len(views) > 1 else " hidden"}>{selector}</div>
<div id="summary"></div>
<section id="legend"><h2>Legend</h2><ul id="legend-list"></ul>
<p class="hint">Scroll to zoom, drag to pan; where labels are too small to read, a click zooms in there; click a node for its details; double-click a step to collapse or expand what feeds it. A step lists the kitchen's items and utensils it takes.</p>
<button id="fit">Fit to the window</button> <button id="raw">Show the kitchen's items</button></section>
<section id="search"><h2>Find an object</h2>
<input id="search-box" type="search" placeholder="label, state or ingredient"><p id="search-status"></p></section>
<section id="replay"><h2>Replay</h2>
<div class="buttons"><button id="replay-start" title="before the first step">|&#x25C0;</button>
<button id="replay-back" title="one step back">&#x25C0;</button>
<button id="replay-next" title="one step on">&#x25B6;</button>
<button id="replay-end" title="after the last step">&#x25B6;|</button></div>
<input id="replay-slider" type="range" min="0" value="0">
<p id="replay-status"></p></section>
<section id="details"><h2>Details</h2><div id="details-body"></div></section>
</aside>
<div id="tooltip" hidden></div>
</main>"""


def _head(title: str) -> str:
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="foonkb">
<title>{html.escape(title)}</title>"""


def page(title: str, views: Sequence[View]) -> str:
    """A whole HTML page: ``title`` and one graph per view (a selector switches between them; the
    address's ``#name`` opens that one)."""
    bundle = _bundle(views)
    return f"""{_head(title)}
<style>
{_asset("view.css")}
</style>
</head>
<body>
{_body(title, views)}
<script type="application/json" id="foonkb-data">{_script_json(bundle)}</script>
<script>{_asset("cytoscape.min.js")}</script>
<script>{_asset("cytoscape-dagre.min.js")}</script>
<script>
{_asset("view.js")}
</script>
</body>
</html>
"""


# ---- in a notebook: the viewer once per page, each answer its data -------------------------------

# The viewer's files, in the order a frame runs them (the style sheet first).
VIEWER_FILES = ("view.css", "cytoscape.min.js", "cytoscape-dagre.min.js", "view.js")


def _packed(text: str) -> str:
    """``text`` gzipped and in base64: no character a <script> element or an attribute must escape."""
    import base64
    import gzip

    return base64.b64encode(gzip.compress(text.encode("utf-8"), mtime=0)).decode("ascii")


def viewer_id() -> str:
    """The id of the element holding the viewer on a notebook's page: named for its files' hash, so
    frames find the viewer of their own version of foonkb."""
    import hashlib

    digest = hashlib.sha256("\0".join(_asset(name) for name in VIEWER_FILES).encode("utf-8")).hexdigest()
    return f"foonkb-viewer-{digest[:16]}"


def viewer_element() -> str:
    """The viewer (view.css, Cytoscape.js, cytoscape-dagre, view.js) as one inert element of a
    notebook's page: JSON of the four files, gzipped, in base64 (about 0.2 MB). It runs nothing
    itself; each answer's frame reads it and runs it in its own document."""
    files = json.dumps([_asset(name) for name in VIEWER_FILES], ensure_ascii=False)
    return f'<script type="application/x-foonkb-viewer" id="{viewer_id()}">{_packed(files)}</script>'


# A frame's loader: find the viewer in the page holding the frame, unpack it and the frame's data,
# and run the viewer on them; without the viewer, say where it comes from.
FRAME_LOADER = """(function () {
  "use strict";
  function unpack(text) {
    const bytes = Uint8Array.from(atob(text.trim()), function (c) { return c.charCodeAt(0); });
    return new Response(new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"))).text();
  }
  function say(text) {
    const graph = document.getElementById("graph");
    graph.textContent = text;
    graph.className = "missing-viewer";
  }
  let store = null;
  try { store = window.parent.document.getElementById(VIEWER_ID); } catch (e) { store = null; }
  if (!store) {
    say("The viewer is not on this page: it comes with the first answer a kernel displays. " +
        "Run the notebook's cells again from the top (or open answer.html_text() as a page).");
    return;
  }
  Promise.all([unpack(store.textContent), unpack(document.getElementById("foonkb-packed").textContent)]).then(function (unpacked) {
    const files = JSON.parse(unpacked[0]);
    const style = document.createElement("style");
    style.textContent = files[0];
    document.head.appendChild(style);
    const data = document.createElement("script");
    data.type = "application/json";
    data.id = "foonkb-data";
    data.textContent = unpacked[1];
    document.body.appendChild(data);
    files.slice(1).forEach(function (code) {
      const script = document.createElement("script");
      script.textContent = code;
      document.body.appendChild(script);
    });
  }).catch(function (error) { say("The viewer could not be unpacked: " + error); });
})();"""


def frame_page(title: str, views: Sequence[View]) -> str:
    """The page inside a notebook answer's frame: its data (gzipped, base64) and a loader that runs
    the viewer the notebook's page holds once (:func:`viewer_element`)."""
    bundle = _bundle(views)
    return f"""{_head(title)}
</head>
<body>
{_body(title, views)}
<script type="application/x-foonkb-data" id="foonkb-packed">{_packed(json.dumps(bundle, ensure_ascii=False))}</script>
<script>
{FRAME_LOADER.replace("VIEWER_ID", json.dumps(viewer_id()))}
</script>
</body>
</html>
"""


def tree_page(
    title: str,
    summary: Sequence[str],
    steps: Sequence[ViewStep],
    goal: FoonObject | None,
    kitchen: Kitchen | None,
    brought: Iterable[FoonObject] = (),
    name: str = "tree",
) -> str:
    """The page of one task tree (see the module documentation)."""
    return page(title, [View(name, tuple(summary), tree_data(steps, goal, kitchen, brought))])


def neighbourhood_page(
    title: str, summary: Sequence[str], focus: FoonObject, units: Sequence[ViewStep], kitchen: Kitchen | None
) -> str:
    """The units that make and use one object, as ``foonkb view`` finds them."""
    return page(title, [View("neighbourhood", tuple(summary), neighbourhood_data(focus, units, kitchen))])


@dataclass(frozen=True)
class IndexRow:
    """One line of a folder's index: a goal under a strategy, its verdict, its page (if any)."""

    goal: str
    strategy: str
    status: str
    units: int
    file: str | None


INDEX_HEADINGS = ("goal", "strategy", "status", "units", "page")


def index_page(title: str, rows: Sequence[IndexRow], headings: Sequence[str] = INDEX_HEADINGS) -> str:
    """A page linking the pages of a folder: one row per goal and strategy (or recipe)."""
    head = "".join(f"<th>{html.escape(h)}</th>" for h in headings)
    body = "\n".join(
        "<tr>"
        f"<td>{html.escape(row.goal)}</td><td>{html.escape(row.strategy)}</td><td>{html.escape(row.status)}</td>"
        f"<td class=\"number\">{row.units}</td>"
        + (
            f'<td><a href="{html.escape(row.file, quote=True)}">{html.escape(row.file)}</a></td>'
            if row.file is not None
            else "<td>(no page)</td>"
        )
        + "</tr>"
        for row in rows
    )
    return f"""<!DOCTYPE html>
<html lang="en">
<head><meta charset="utf-8"><meta name="generator" content="foonkb"><title>{html.escape(title)}</title>
<style>
body {{ font-family: Helvetica, Arial, sans-serif; margin: 2em; }}
table {{ border-collapse: collapse; }}
td, th {{ border: 1px solid #ccc; padding: 0.3em 0.6em; text-align: left; }}
td.number {{ text-align: right; }}
</style></head>
<body>
<h1>{html.escape(title)}</h1>
<table id="index">
<thead><tr>{head}</tr></thead>
<tbody>
{body}
</tbody>
</table>
</body>
</html>
"""


def html_table(header: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A plain HTML table, every cell escaped."""
    head = "".join(f"<th>{html.escape(str(cell))}</th>" for cell in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(cell))}</td>" for cell in row) + "</tr>" for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def embedded(page_html: str, height: int = 640) -> str:
    """A page inside an iframe (its own document: no clash with a notebook's scripts or styles)."""
    return (
        f'<iframe class="foonkb-view" srcdoc="{html.escape(page_html, quote=True)}" '
        f'style="width: 100%; height: {height}px; border: 1px solid #ddd;" title="foonkb task tree"></iframe>'
    )


# Whether this process (a notebook's kernel) has displayed the viewer, and in which cell (where
# the front end says: JupyterLab and Notebook 7 send the cell's id with each execution).
_viewer_shown: dict[str, object] = {"shown": False, "cell": None}


def _kernel_cell() -> tuple[bool, str | None]:
    """(running in a notebook's kernel?, the id of the cell being run, where the front end sent it)."""
    try:
        from IPython import get_ipython
    except ImportError:
        return False, None
    shell = get_ipython()
    if shell is None or getattr(shell, "kernel", None) is None:
        return False, None
    header = getattr(shell, "parent_header", None) or {}
    cell = (header.get("metadata") or {}).get("cellId")
    return True, cell if isinstance(cell, str) else None


def notebook_html(title: str, views: Sequence[View], height: int = 640) -> str:
    """An answer's view in a notebook: a frame holding the tree's data, and, with the first answer
    a kernel displays (or when that answer's cell is run again), the viewer, once, beside it
    (:func:`viewer_element`). Every frame runs the viewer it finds on the notebook's page, so ten
    answers carry it once. Outside a kernel, a self-contained page in a frame."""
    in_kernel, cell = _kernel_cell()
    if not in_kernel:
        return embedded(page(title, views), height)
    carry = not _viewer_shown["shown"] or (cell is not None and cell == _viewer_shown["cell"])
    if carry:
        _viewer_shown.update(shown=True, cell=cell)
    return (viewer_element() if carry else "") + embedded(frame_page(title, views), height)


def object_page(planner: Planner, focus: Goal, kitchen: Kitchen | None, limit: int = NEIGHBOURHOOD_LIMIT) -> tuple[str, int, int]:
    """``foonkb view``: the page of the units that make and use ``focus``, two levels out
    (``queries/view/neighbourhood.sql``), with how many units it shows and how many there are."""
    rows = planner.con.execute(query_text("view/neighbourhood.sql"), {"object": focus.object_id, "limit": limit}).fetchall()
    total = rows[0][3] if rows else 0
    order = {("makes", 2): 0, ("makes", 1): 1, ("uses", 1): 2, ("uses", 2): 3}
    rows.sort(key=lambda r: (order[(r[2], r[1])], r[0]))
    steps = planner.steps(r[0] for r in rows)
    units = [
        ViewStep(u, steps[u].motion, steps[u].inputs, steps[u].outputs, steps[u].success_rate) for u, *_ in rows
    ]
    made = sum(1 for _, level, role, _ in rows if level == 1 and role == "makes")
    used = sum(1 for _, level, role, _ in rows if level == 1 and role == "uses")
    summary = [
        (
            f"{focus.obj.describe()} (object {focus.object_id}): made by {made} unit(s), used by {used}; "
            "with the units that make their inputs and use their outputs, two levels out."
        ),
        f"{len(rows)} of {total} unit(s) shown" + (f" (the nearest {limit}; raise --limit for more)" if total > len(rows) else "") + ".",
        "Each unit is labelled by its unit id (not an order to run).",
    ]
    title = f"{focus.obj.describe()}: the units around it"
    return neighbourhood_page(title, summary, focus.obj, units, kitchen), len(rows), total


# ---- the static drawing (plan -f dot|svg|png): Graphviz DOT from the same data ----------------

# Each kind as Graphviz draws it, in the page's colours (view.css, view.js).
