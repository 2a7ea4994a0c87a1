"""Records shared by the parsers and the normaliser.

An object is identified by its label, its set of states, its set of ingredients and its
container (``../shared/docs/reference-semantics.md``, Identity). The order of states and
ingredients is kept only for writing objects back out.

One refinement the data forces: ingredients compare as a multiset, not a set. The universal FOON
writes ``lentil kofta`` once with ``paprika`` listed twice, as a distinct object from the one with
``paprika`` once; the paper's tool kept them apart, and its count of 4,305 objects depends on it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

ObjectKey = tuple[str, frozenset[str], tuple[str, ...], "str | None"]


def normalise_name(text: str) -> str:
    """How labels, states, ingredients and containers are compared: trimmed, lower-cased."""
    return text.strip().lower()


def split_motion(text: str) -> tuple[str, bool]:
    """A motion label and whether it was starred (``pour*``); the star is not part of identity."""
    motion = normalise_name(text)
    if motion.endswith("*"):
        return motion[:-1].rstrip(), True
    return motion, False


@dataclass(frozen=True, slots=True)
class FoonObject:
    """One object node: a label in some states, holding ingredients, inside a container."""

    label: str
    states: tuple[str, ...] = ()
    ingredients: tuple[str, ...] = ()
    container: str | None = None

    @property
    def key(self) -> ObjectKey:
        """The identity of the object: equal keys are the same object."""
        return (self.label, frozenset(self.states), tuple(sorted(self.ingredients)), self.container)

    def describe(self) -> str:
        """One line for people: ``mixing bowl (empty) containing {pudding} in [mixer]``."""
        text = self.label
        if self.states:
            text += f" ({', '.join(self.states)})"
        if self.ingredients:
            text += f" containing {{{', '.join(self.ingredients)}}}"
        if self.container:
            text += f" in [{self.container}]"
        return text

    @property
    def is_bare_tool(self) -> bool:
        """No state, no ingredient, no container (a ``knife``): never produced by a unit."""
        return not self.states and not self.ingredients and self.container is None


@dataclass(frozen=True, slots=True)
class UnitOccurrence:
    """One functional unit as it stands in one file, before deduplication."""

    inputs: tuple[FoonObject, ...]
    motion: str
    outputs: tuple[FoonObject, ...]
    source: str
    line: int
    # Provenance only, never identity: lab motion id and times, a starred motion (``pour*``),
    # and the in-motion flag of each input and output where the form writes one.
    motion_tag: str | None = None
    motion_times: str | None = None
    starred: bool = False
    input_flags: tuple[int | None, ...] = field(default=())
    output_flags: tuple[int | None, ...] = field(default=())
