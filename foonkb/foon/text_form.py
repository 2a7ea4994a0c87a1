"""Parser for the FOON text forms.

One tokenizer reads all three forms found in ``../shared/foon/``:

* simple (``universal/FOON.txt``): ``O<TAB>label``, ``S<TAB>state``, ``M<TAB>motion``;
* numbered (``universal-numbered/``): ``O1``, ``S1``, ``M1`` tags and starred motions ``pour*``;
* lab (``foon-111/``, ``subgraphs/txt/``): ids in the tags (``O278``), an in-motion flag after object
  labels, motion times after the motion (``0:12<TAB>0:15`` or ``<1:10,1:11>``), ``# Source:`` lines.

Blocks are separated by lines starting with ``//``; ``#`` lines are comments. A state line
``S<TAB>contains<TAB>{a,b}`` gives ingredients and ``S<TAB>in<TAB>[bowl]`` gives the container. The
lab form also writes other relations with such arguments (``on<TAB>[stove]``, ``buttered<TAB>{butter}``):
any braced argument gives the ingredients and any bracketed one the container, and where an object
has several, the last one counts, as in the lab's own JSON export of the same files. Ids,
flags and times are provenance; they never take part in identity.

Anything the parser cannot read raises :class:`foonkb.runtime.errors.InputError` with file and line.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass

from foonkb.runtime.errors import InputError

from .model import (
    BIDI_CONTROLS,
    FoonObject,
    UnitOccurrence,
    check_name,
    normalise_name,
    shown,
    split_motion,
)

_TAG = re.compile(r"^([OSM])(\d*)$")


class BadBlockError(InputError):
    """A block whose lines read but whose structure is wrong (no motion, two motions).

    The only error ``skip_bad_blocks`` may pass over: the real lab data has two such blocks
    (a missing ``//`` in ``subgraphs/txt/0032-cheeseburger.txt``, a block without motion in
    ``0083-pastel-fried_savory_pastry.txt``).
    """


@dataclass(slots=True)
class _Line:
    number: int
    kind: str  # "O", "S", "M", "sep", "comment", "blank"
    tag_id: str | None
    fields: list[str]


# The characters check_name refuses (foonkb/foon/model.py) but TAB, which separates a line's fields.
_DIGITS = re.compile("[0-9]*")
# The bidirectional controls too (BIDI_CONTROLS), in the same search.
_UNCARRIABLE_IN_LINE = re.compile("[\x00-\x08\x0a-\x1f\x7f-\x9f\u2028\u2029\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069]")


def _tokenize(text: str, path: str) -> Iterator[_Line]:
    # Lines end at LF (CRLF too) only: str.splitlines would also split at U+2028, U+0085 or a form
    # feed inside a line, and every later error would name the wrong line.
    for number, raw in enumerate(text.split("\n"), start=1):
        line = raw.rstrip("\r")
        if line.startswith("//"):
            yield _Line(number, "sep", None, [])
            continue
        if line.startswith("#"):
            yield _Line(number, "comment", None, [line])
            continue
        if not line.strip():
            yield _Line(number, "blank", None, [])
            continue
        fields = line.split("\t")
        while len(fields) > 2 and not fields[-1].strip():
            fields.pop()  # a trailing TAB is not a field
        # One search per line, not one per name (every name of the line is in it); on a hit, the
        # fields as names keep them (trimmed: white space at the ends is not part of a name).
        if _UNCARRIABLE_IN_LINE.search(line):
            for field in fields:
                found = _UNCARRIABLE_IN_LINE.search(field.strip())
                if found:
                    what = {"O": "label", "S": "state", "M": "motion"}.get(fields[0].strip()[:1], "line")
                    kind = (
                        "a bidirectional control, which shows a name in another order than it is written"
                        if BIDI_CONTROLS.match(found.group()) else "a control or line-separator character"
                    )
                    raise InputError(path, number, f"{what} {shown(field.strip())} holds U+{ord(found.group()):04X}, {kind}")
        match = _TAG.match(fields[0].strip())
        if match is None:
            raise InputError(path, number, f"unknown line tag {shown(fields[0].strip())} (expected O, S, M, // or #)")
        if len(fields) < 2:
            raise InputError(path, number, f"{match.group(1)} line has no text after its tag")
        yield _Line(number, match.group(1), match.group(2) or None, fields[1:])


class _ObjectBuilder:
    """Collects the S lines of one object."""

    def __init__(self, label: str, flag: int | None) -> None:
        self.label = label
        self.flag = flag
        self.states: list[str] = []
        self.ingredients: list[str] = []
        self.container: str | None = None

    def add_state(self, fields: list[str], path: str, number: int) -> None:
        if len(fields) > 2:
            raise InputError(
                path, number, f"S line has {len(fields)} fields after its tag, the third {shown(fields[2].strip())}: "
                "a state line holds a state, or a relation and one argument ({ingredients} or [container])"
            )
        relation = normalise_name(fields[0])
        argument = fields[1].strip() if len(fields) > 1 else ""
        _check_brackets(fields[0], path, number)
        if not relation and not argument:
            raise InputError(path, number, "empty state")
        if not argument:
            self._add_unique(self.states, relation)
            return
        if argument.startswith("{"):
            if not argument.endswith("}"):
                raise InputError(path, number, f"unterminated '{{' in {shown(argument)}")
            # The last braced state wins, like the last bracketed one; a repeated ingredient
            # inside one list counts (see model.py).
            self.ingredients = [name for name in map(normalise_name, argument[1:-1].split(",")) if name]
            return
        if argument.startswith("["):
            if not argument.endswith("]"):
                raise InputError(path, number, f"unterminated '[' in {shown(argument)}")
            name = normalise_name(argument[1:-1])
            if name:  # the last bracketed state wins, as in the lab's JSON export; `[]` is no container
                self.container = name
            return
        _check_brackets(argument, path, number)
        state = normalise_name(f"{fields[0]} {argument}")
        self._add_unique(self.states, state)

    @staticmethod
    def _add_unique(items: list[str], item: str) -> None:
        if item not in items:
            items.append(item)

    def build(self) -> FoonObject:
        return FoonObject(self.label, tuple(self.states), tuple(self.ingredients), self.container)


def _check_brackets(text: str, path: str, number: int) -> None:
    for opening, closing in (("{", "}"), ("[", "]")):
        if text.count(opening) > text.count(closing):
            raise InputError(path, number, f"unterminated '{opening}' in {shown(text.strip())}")


def _object_label(line: _Line, path: str) -> tuple[str, int | None]:
    label = normalise_name(line.fields[0])
    if not label:
        raise InputError(path, line.number, "empty object label")
    # The lab's form writes an in-motion flag and a number after the label (O189<TAB>fudge<TAB>1<TAB>8):
    # digits, if anything; a word there (O<TAB>onion<TAB>chopped) is a state put on the wrong line.
    extra = [field.strip() for field in line.fields[1:]]
    wrong = [field for field in extra if not _DIGITS.fullmatch(field)] or extra[2:]
    if wrong:
        raise InputError(
            path, line.number, f"O line has {shown(wrong[0])} after its label: an O line holds a label, then "
            "at most the lab's in-motion flag and one number, TAB-separated (a state goes on an S line)"
        )
    flag: int | None = None
    if len(line.fields) > 1 and line.fields[1].strip() in ("0", "1"):
        flag = int(line.fields[1].strip())
    return label, flag


class _BlockBuilder:
    """Collects the lines of one ``//``-separated block into a unit occurrence."""

    def __init__(self, path: str, first_line: int) -> None:
        self.path = path
        self.first_line = first_line
        self.inputs: list[_ObjectBuilder] = []
        self.outputs: list[_ObjectBuilder] = []
        self.current: _ObjectBuilder | None = None
        self.motion: str | None = None
        self.motion_line = 0
        self.motion_tag: str | None = None
        self.motion_times: str | None = None
        self.starred = False

    def add(self, line: _Line) -> None:
        if line.kind == "O":
            label, flag = _object_label(line, self.path)
            self.current = _ObjectBuilder(label, flag)
            (self.outputs if self.motion is not None else self.inputs).append(self.current)
        elif line.kind == "S":
            if self.current is None:
                where = "after the motion" if self.motion is not None else "in this block"
                raise InputError(self.path, line.number, f"S line before any O line {where}")
            self.current.add_state(line.fields, self.path, line.number)
        else:  # "M"
            if self.motion is not None:
                raise BadBlockError(
                    self.path,
                    line.number,
                    f"second motion in one block (the first is at line {self.motion_line}); is a // missing?",
                )
            motion, self.starred = split_motion(line.fields[0])
            if not motion:
                raise InputError(self.path, line.number, "empty motion label")
            check_name(motion, "motion", self.path, line.number)
            self.motion, self.motion_line = motion, line.number
            self.motion_tag = line.tag_id
            times = [field.strip() for field in line.fields[1:] if field.strip()]
            self.motion_times = "\t".join(times) or None
            self.current = None

    def build(self) -> UnitOccurrence:
        if self.motion is None:
            raise BadBlockError(self.path, self.first_line, "block has no motion (M line)")
        return UnitOccurrence(
            inputs=tuple(obj.build() for obj in self.inputs),
            motion=self.motion,
            outputs=tuple(obj.build() for obj in self.outputs),
            source=self.path,
            line=self.first_line,
            motion_tag=self.motion_tag,
            motion_times=self.motion_times,
            starred=self.starred,
            input_flags=tuple(obj.flag for obj in self.inputs),
            output_flags=tuple(obj.flag for obj in self.outputs),
        )


def refuse_cr_only(text: str, path: str) -> None:
    """Lines that end in CR alone (classic Mac OS) read as one line: an error saying so, at line
    1, rather than "holds no functional unit" (every reader of FOON text calls this)."""
    if "\r" in text and "\n" not in text:
        raise InputError(
            path, 1, "its lines end in CR alone (old Mac line endings); FOON text ends them with LF or CRLF "
            "(convert it: tr '\\r' '\\n')"
        )


def parse_foon_text(
    text: str, path: str, skipped: list[BadBlockError] | None = None
) -> list[UnitOccurrence]:
    """Parse FOON text (any of the three forms) into unit occurrences, in file order.

    With ``skipped`` given, a block with no motion or two motions is left out and its error
    appended there; without it, such a block is an error like any other.
    """
    refuse_cr_only(text, path)
    units: list[UnitOccurrence] = []
    block: _BlockBuilder | None = None
    skipping = False

    def close() -> None:
        try:
            units.append(block.build())  # type: ignore[union-attr]
        except BadBlockError as error:
            if skipped is None:
                raise
            skipped.append(error)

    for line in _tokenize(text, path):
        if line.kind == "sep":
            if block is not None and not skipping:
                close()
            block, skipping = None, False
        elif line.kind in ("O", "S", "M"):
            if block is None:
                block = _BlockBuilder(path, line.number)
            if skipping:
                continue
            try:
                block.add(line)
            except BadBlockError as error:
                if skipped is None:
                    raise
                skipped.append(error)
                skipping = True
    if block is not None and not skipping:
        close()
    return units


def source_comments(text: str) -> list[str]:
    """The ``# Source:`` lines of a lab-form file (provenance of the whole recipe)."""
    found = []
    for line in text.split("\n"):
        line = line.rstrip("\r")
        if line.startswith("#") and line[1:].strip().lower().startswith("source:"):
            found.append(line[1:].strip()[len("source:") :].strip())
    return found
