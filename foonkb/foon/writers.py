"""Writing objects and units back out: FOON text (the paper's output file format) and JSON
(drawings are :mod:`foonkb.render.view`'s).

An object is ``O<TAB>label``, one ``S<TAB>state`` line per state, then ``S<TAB>contains<TAB>{a,b}``
if it has ingredients and ``S<TAB>in<TAB>[c]`` if it has a container; a unit is its inputs, the
``M`` line, its outputs, then ``//``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from foonkb.foon.model import FoonObject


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


def node_json(obj: FoonObject, object_id: int | None) -> dict[str, object]:
    """An object of an answer: :func:`object_json` with its ``object_id`` (``objects.object_id``;
    None for an object the knowledge base does not hold, such as an adapted tree's new ingredient)."""
    return {"object_id": object_id} | object_json(obj)


def step_json(
    inputs: Sequence[FoonObject],
    motion: str,
    outputs: Sequence[FoonObject],
    input_ids: Sequence[int | None],
    output_ids: Sequence[int | None],
) -> dict[str, object]:
    """A step of an answer: :func:`unit_json` with each node's ``object_id``."""
    return {
        "input_nodes": [node_json(o, i) for o, i in zip(inputs, input_ids, strict=True)],
        "motion_node": motion,
        "output_nodes": [node_json(o, i) for o, i in zip(outputs, output_ids, strict=True)],
    }


def unit_json(inputs: Sequence[FoonObject], motion: str, outputs: Sequence[FoonObject]) -> dict[str, object]:
    """A unit in the JSON subgraph form (``input_nodes``, ``motion_node``, ``output_nodes``)."""
    return {
        "input_nodes": [object_json(o) for o in inputs],
        "motion_node": motion,
        "output_nodes": [object_json(o) for o in outputs],
    }
