"""Records shared by the parsers and the normaliser.

An object is identified by its label, its set of states, its set of ingredients and its
container (``../shared/docs/reference-semantics.md``, Identity). The order of states and
ingredients is kept only for writing objects back out.

One refinement the data forces: ingredients compare as a multiset, not a set. The universal FOON
writes ``lentil kofta`` once with ``paprika`` listed twice, as a distinct object from the one with
``paprika`` once; the paper's tool kept them apart, and its count of 4,305 objects depends on it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from foonkb.runtime.errors import InputError

ObjectKey = tuple[str, frozenset[str], tuple[str, ...], "str | None"]


# What a name may not hold, whatever the input form, because FOON text could not carry it: the
# text has one line per node and TAB-separated fields (so no control or line-separator character:
# TAB, CR, LF, U+0085, U+2028, U+2029), writes an object's ingredients as {a,b} (so no comma in an
# ingredient), and reads a state with an unclosed '{' or '[' as an error. Anything else, brackets
# in a container, braces in an ingredient, balanced brackets in a state (`under [cooking pan]`, as
# the universal FOON writes), reads back as written: tests/test_roundtrip_properties.py checks it.
FORBIDDEN_IN = {"ingredient": ","}


# Unicode's control characters (category Cc: U+0000-U+001F, U+007F-U+009F) and its line and
# paragraph separators (Zl, Zp: U+2028, U+2029), as one pattern: checking every name of a large
# FOON character by character would cost the loader a third of its time.
# Control and line-separator characters, and lone surrogates (JSON's "\udc80": no UTF-8 holds one).
_UNCARRIABLE = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\ud800-\udfff]")
# Unicode's bidirectional controls (the Bidi_Control property: U+061C, U+200E, U+200F,
# U+202A-U+202E, U+2066-U+2069): invisible, they show a name in another order than it is
# stored (U+202E turns "eci" into what reads "ice"), so a label could pass for another.
BIDI_CONTROLS = re.compile("[\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069]")


def check_name(text: str, what: str, path: str, line: int | None) -> None:
    """An InputError (``FILE:LINE``) when ``text`` holds a character no FOON file can carry."""
    found = _UNCARRIABLE.search(text)
    if found:
        char = found.group()
        kind = "a lone surrogate, which no UTF-8 file can hold" if 0xD800 <= ord(char) <= 0xDFFF else "a control or line-separator character"
        raise InputError(path, line, f"{what} {shown(text)} holds U+{ord(char):04X}, {kind}")
    found = BIDI_CONTROLS.search(text)
    if found:
        raise InputError(
            path, line, f"{what} {shown(text)} holds U+{ord(found.group()):04X}, a bidirectional control, "
            "which shows a name in another order than it is written"
        )
    for char in FORBIDDEN_IN.get(what, ""):
        if char in text:
            raise InputError(path, line, f"{what} {shown(text)} holds {char!r}, which FOON text uses as a delimiter")
    if what == "motion" and text.endswith("*"):
        # One star marks a starred motion (pour*) and is not part of the name: a name that still
        # ends with one (mix**) would be written back as mix* and read as mix.
        raise InputError(
            path, line, f"motion {shown(text)} ends with '*', which FOON text cannot carry (one '*' after a motion marks it starred)"
        )
    if what == "state":
        for opening, closing in (("{", "}"), ("[", "]")):
            if text.count(opening) > text.count(closing):
                raise InputError(path, line, f"state {shown(text)} has an unclosed {opening!r}, which FOON text cannot read back")


def check_object(obj: FoonObject, path: str, line: int | None) -> FoonObject:
    """``obj``, once every name in it passed :func:`check_name`."""
    check_name(obj.label, "label", path, line)
    for state in obj.states:
        check_name(state, "state", path, line)
    for ingredient in obj.ingredients:
        check_name(ingredient, "ingredient", path, line)
    if obj.container is not None:
        check_name(obj.container, "container", path, line)
    return obj


def shown(text: str, limit: int = 60) -> str:
    """User text for an error message: quoted, and cut when long (a 10 MB line is not echoed)."""
    return repr(text if len(text) <= limit else text[:limit] + "...")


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
    # The identity, taken once: the planner and adapt's rewrite ask for it millions of times.
    _key: ObjectKey = field(init=False, repr=False, compare=False, hash=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_key", (self.label, frozenset(self.states), tuple(sorted(self.ingredients)), self.container))

    @property
    def key(self) -> ObjectKey:
        """The identity of the object: equal keys are the same object."""
        return self._key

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


@dataclass(frozen=True)
class TreeStep:
    """One step of a task tree: a functional unit's motion, inputs and outputs, and the FOON unit it
    is or was made from (``units.unit_id``; None for a step no unit of the knowledge base is behind).

    The one step type the planner, adapt and the view share; each adds what is its own:
    :class:`foonkb.plan.trees.Step` (a planned unit: its depth, its success rate, who does it, the
    objects' ids), :class:`foonkb.adapt.model.AdaptedStep` (what adapt changed, what the step
    prepares or puts onto the dish's line) and :class:`foonkb.render.view_data.ViewStep` (what a
    page draws of either). A unit as a file writes it, before it is a step of any tree, is a
    :class:`UnitOccurrence` (its source and line, no unit id)."""

    unit_id: int | None
    motion: str
    inputs: tuple[FoonObject, ...]
    outputs: tuple[FoonObject, ...]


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
