"""Writing objects and units back out in the FOON text form (the paper's output file format).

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


def foon_text(units: Iterable[tuple[Sequence[FoonObject], str, Sequence[FoonObject]]]) -> str:
    """A whole FOON file: a first ``//`` line, then each unit."""
    lines = ["//"]
    for inputs, motion, outputs in units:
        lines.extend(unit_lines(inputs, motion, outputs))
    return "\n".join(lines) + "\n"
