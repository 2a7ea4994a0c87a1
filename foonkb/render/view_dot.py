"""The static drawing of a view: Graphviz DOT from a view's data (:func:`dot_text`), with the
page's kinds (:mod:`foonkb.render.view_data`) as fills and outlines; :mod:`foonkb.render.graphviz`
runs ``dot`` on it."""

from __future__ import annotations

from foonkb.render.view_data import legend_rows

DOT_OBJECT_STYLES = {
    "goal": 'style="rounded,filled,bold", fillcolor="#ffd54f", color="#8d6e00", penwidth=2, peripheries=2',
    "focus": 'style="rounded,filled,bold", fillcolor="#ffd54f", color="#8d6e00", penwidth=2, peripheries=2',
    "kitchen": 'style="rounded,filled", fillcolor="#c6e5b1"',
    "utensil": 'style="filled", fillcolor="#e0e0e0", color="#888888"',
    "brought": 'style="rounded,filled", fillcolor="#d1c4e9"',
    "intermediate": 'style="rounded,filled", fillcolor="#ffffff"',
    "other": 'style="rounded,filled", fillcolor="#ffffff"',
    "lacking": 'style="rounded,filled,dashed", fillcolor="#ffcdd2", color="#c62828"',
}
DOT_STEP_FILL = {"robot": "#f4b6b6", "human": "#9ecae1"}
DOT_STEP_CHANGE = {"adapted": ', color="#7b1fa2", penwidth=3', "added": ', color="#ef6c00", penwidth=3, style="filled,dashed"'}
DOT_WIDTH = 26  # characters per line of a node's label


def _dot_step_style(actor: str, change: str) -> str:
    """A step box's Graphviz style: filled by who does it, edged by what adapt changed."""
    edge = DOT_STEP_CHANGE.get(change, "")
    return f'fillcolor="{DOT_STEP_FILL[actor]}"' + ("" if "style=" in edge else ', style="filled"') + edge
DOT_LINES = 4  # lines of an object's label at most


def _dot_quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _dot_label(text: str, most: int = DOT_LINES) -> str:
    import textwrap

    lines = textwrap.wrap(text, DOT_WIDTH, break_long_words=True) or [""]
    if len(lines) > most:
        lines = lines[: most - 1] + [lines[most - 1][: DOT_WIDTH - 1] + "…"]
    return "\n".join(lines)


def dot_text(data: dict[str, object], title: str) -> str:
    """Graphviz DOT of a page's data: objects as boxes with wrapped labels, by kind (the goal
    double-bordered in gold, kitchen items green, utensils grey, what the cook brings lavender),
    steps numbered in execution order with their success rate (and who does each, with a helper),
    steps of one depth on one rank, and each utensil drawn beside each step that uses it (one
    shared knife would pull edges across the picture), and a legend of the kinds drawn."""
    objects: list[dict] = data["objects"]  # type: ignore[assignment,type-arg]
    steps: list[dict] = data["steps"]  # type: ignore[assignment,type-arg]
    kinds = {o["id"]: o["kind"] for o in objects}
    texts = {o["id"]: o["text"] for o in objects}
    lines = [
        f"digraph {_dot_quote(title)} {{",
        "    rankdir=TB; newrank=true; nodesep=0.2; ranksep=0.35;",
        f"    label={_dot_quote(title)}; labelloc=t; fontname=\"Helvetica\";",
        '    node [shape=box, fontname="Helvetica", fontsize=10, margin="0.08,0.04"];',
        '    edge [color="#666666", arrowsize=0.6];',
    ]
    for o in objects:
        if o["kind"] != "utensil":
            lines.append(f"    {o['id']} [label={_dot_quote(_dot_label(o['text']))}, {DOT_OBJECT_STYLES[o['kind']]}];")
    for s in steps:
        head = f"{s['number']}. {s['motion']}" if data.get("replay") else f"unit {s['unit_id']}: {s['motion']}"
        info = " ".join(x for x in (f"{s['success_rate']:.2f}" if s["success_rate"] is not None else "", s["by"] or "") if x)
        label = _dot_label(head, 2) + (f"\n{info}" if info else "")
        style = _dot_step_style(s["by"] or "robot", s["change"] or "")
        lines.append(f"    {s['id']} [label={_dot_quote(label)}, fontname=\"Helvetica-Bold\", {style}];")
        for o in s["inputs"]:
            if kinds[o] == "utensil":
                copy = f"{o}_{s['id']}"
                lines.append(f"    {copy} [label={_dot_quote(_dot_label(texts[o]))}, {DOT_OBJECT_STYLES['utensil']}];")
                lines.append(f'    {copy} -> {s["id"]} [style=dashed, color="#aaaaaa"];')
            else:
                lines.append(f"    {o} -> {s['id']};")
        lines.extend(f"    {s['id']} -> {o};" for o in s["outputs"] if kinds[o] != "utensil")
    by_depth: dict[int, list[str]] = {}
    for s in steps:
        by_depth.setdefault(s["depth"], []).append(s["id"])
    lines.extend(f"    {{ rank=same; {'; '.join(ids)}; }}" for _, ids in sorted(by_depth.items()) if len(ids) > 1)
    used = legend_rows(data)
    if used:
        lines.append('    subgraph cluster_legend { label="legend"; fontsize=10; color="#cccccc";')
        for number, (kind, step, text) in enumerate(used):
            if not step:
                style = DOT_OBJECT_STYLES[kind]
            elif kind in DOT_STEP_FILL:
                style = _dot_step_style(kind, "")
            else:
                style = _dot_step_style("robot", kind)
            lines.append(f"        legend{number} [label={_dot_quote(text)}, {style}];")
        lines.append("    }")
    lines.append("}")
    return "\n".join(lines) + "\n"
