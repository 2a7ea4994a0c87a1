"""Writing objects and units back out: FOON text (the paper's output file format), JSON, Graphviz DOT.

An object is ``O<TAB>label``, one ``S<TAB>state`` line per state, then ``S<TAB>contains<TAB>{a,b}``
if it has ingredients and ``S<TAB>in<TAB>[c]`` if it has a container; a unit is its inputs, the
``M`` line, its outputs, then ``//``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from foonkb.loader.model import FoonObject


def object_lines(obj: FoonObject) -> list[str]:
    """The FOON text lines of one object."""
    lines = [f"O\t{obj.label}"]
    lines.extend(f"S\t{state}" for state in obj.states)
    if obj.ingredients:
        lines.append(f"S\tcontains\t{{{','.join(obj.ingredients)}}}")
    if obj.container is not None:
        lines.append(f"S\tin\t[{obj.container}]")
    return lines


def unit_lines(inputs: Sequence[FoonObject], motion: str, outputs: Sequence[FoonObject]) -> list[str]:
    """The FOON text lines of one unit, closed by ``//``."""
    lines: list[str] = []
    for obj in inputs:
        lines.extend(object_lines(obj))
    lines.append(f"M\t{motion}")
    for obj in outputs:
        lines.extend(object_lines(obj))
    lines.append("//")
    return lines


def foon_text(
    units: Iterable[tuple[Sequence[FoonObject], str, Sequence[FoonObject]]], notes: Sequence[str] | None = None
) -> str:
    """A whole FOON file: a first ``//`` line, then each unit; ``notes``: one ``#`` comment line
    per unit, written before it (FOON readers skip ``#`` lines)."""
    lines = ["//"]
    for number, (inputs, motion, outputs) in enumerate(units):
        if notes is not None:
            lines.append(f"# {notes[number]}")
        lines.extend(unit_lines(inputs, motion, outputs))
    return "\n".join(lines) + "\n"


def object_json(obj: FoonObject) -> dict[str, object]:
    """An object in the JSON form of kitchens, goals and subgraphs."""
    return {
        "label": obj.label,
        "states": list(obj.states),
        "ingredients": list(obj.ingredients),
        "container": obj.container,
    }


def unit_json(inputs: Sequence[FoonObject], motion: str, outputs: Sequence[FoonObject]) -> dict[str, object]:
    """A unit in the JSON subgraph form (``input_nodes``, ``motion_node``, ``output_nodes``)."""
    return {
        "input_nodes": [object_json(o) for o in inputs],
        "motion_node": motion,
        "output_nodes": [object_json(o) for o in outputs],
    }


def _dot_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _dot_object_label(obj: FoonObject) -> str:
    lines = [obj.label]
    if obj.states:
        lines.append(", ".join(obj.states))
    if obj.ingredients:
        lines.append("{" + ", ".join(obj.ingredients) + "}")
    if obj.container is not None:
        lines.append(f"in [{obj.container}]")
    return "\n".join(lines)


# Motion boxes: the robot's steps (and every step without a helper) in FOON's red, the human's in blue.
MOTION_COLOURS = {"robot": "#f4b6b6", "human": "#9ecae1"}


def dot_graph(
    units: Iterable[tuple[Sequence[FoonObject], str, Sequence[FoonObject]]],
    title: str = "task tree",
    actors: Sequence[str] | None = None,
) -> str:
    """Graphviz DOT in FOON's drawing convention: objects are circles (one node per distinct
    object), motions are boxes (one per unit), edges run from each input into the motion and from
    the motion to each output. ``actors``: who does each unit ("robot" or "human"), where planned
    with a human helper: the box is coloured and labelled by it."""
    lines = [
        f"digraph {_dot_string(title)} {{",
        "    rankdir=TB;",
        f"    label={_dot_string(title)}; labelloc=t;",
        '    node [fontname="Helvetica", fontsize=10];',
        '    edge [color="#555555"];',
    ]
    ids: dict[object, str] = {}

    def node(obj: FoonObject) -> str:
        if obj.key not in ids:
            ids[obj.key] = f"o{len(ids)}"
            lines.append(
                f"    {ids[obj.key]} [shape=circle, style=filled, fillcolor=\"#c6e5b1\", "
                f"label={_dot_string(_dot_object_label(obj))}];"
            )
        return ids[obj.key]

    for number, (inputs, motion, outputs) in enumerate(units):
        motion_id = f"m{number}"
        actor = actors[number] if actors is not None else "robot"
        label = motion if actors is None else f"{motion}\n({actor})"
        lines.append(
            f"    {motion_id} [shape=box, style=filled, fillcolor=\"{MOTION_COLOURS[actor]}\", label={_dot_string(label)}];"
        )
        for obj in inputs:
            lines.append(f"    {node(obj)} -> {motion_id};")
        for obj in outputs:
            lines.append(f"    {motion_id} -> {node(obj)};")
    lines.append("}")
    return "\n".join(lines) + "\n"
