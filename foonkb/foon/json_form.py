"""JSON inputs: FOON subgraphs, kitchens and goals, with line numbers for every error.

The standard ``json`` module forgets where values stood, so this module decodes with the
pure-Python scanner and records the line of each object and array; shape errors then point to
the line of the offending value. A kitchen or goals file (a list of objects) is first read item by
item with json's C scanner, which is ten times faster and gives each item's line; only a file
with something wrong in it is read again the slow way, for the line of what is wrong.

Shapes (``../shared/foon/``):

* an object is ``{"label": str, "states": [str], "ingredients": [str], "container": str|null}``
  (``states``, ``ingredients`` and ``container`` may be missing);
* a subgraph is a list of ``{"input_nodes": [object], "motion_node": str, "output_nodes": [object]}``;
* a kitchen or a goals file is a list of objects.
"""

from __future__ import annotations

import bisect
import json
import json.decoder
import json.scanner
import re
import sys
from pathlib import Path
from typing import Any

from foonkb.runtime.errors import InputError
from foonkb.runtime.textfile import read_text_file

from .model import (
    FoonObject,
    UnitOccurrence,
    check_name,
    check_object,
    normalise_name,
    split_motion,
)


class _Dict(dict):  # type: ignore[type-arg]
    line = 0


class _List(list):  # type: ignore[type-arg]
    line = 0


class LongIntegerError(json.JSONDecodeError):
    """A JSON integer of more digits than Python converts (``sys.get_int_max_str_digits()``,
    4300): json raised a bare ValueError for it, a traceback in every command that read JSON."""


class _LongInteger(ValueError):
    pass


def _whole_number(digits: str) -> int:
    """json's ``parse_int``: ``int``, with the digit limit's ValueError told apart from others."""
    try:
        return int(digits)
    except ValueError:
        raise _LongInteger(digits) from None


# A JSON string, or a number (the first long integer outside a string is the one json stopped at).
_STRING_OR_NUMBER = re.compile(r'"(?:[^"\\]|\\.)*"|-?\d+(\.\d+)?([eE][-+]?\d+)?', re.DOTALL)


def _long_integer_error(text: str) -> LongIntegerError:
    limit = sys.get_int_max_str_digits()
    for found in _STRING_OR_NUMBER.finditer(text):
        token = found.group()
        digits = len(token.lstrip("-"))
        if token[0] != '"' and not found.group(1) and not found.group(2) and digits > limit:
            return LongIntegerError(f"an integer of {digits} digits (at most {limit} are read)", text, found.start())
    return LongIntegerError(f"an integer of over {limit} digits", text, 0)  # not met again: no position


def decode_json(text: str, decoder: json.JSONDecoder | None = None) -> Any:
    """``json.loads`` for every JSON text foonkb reads (files, ``--param``, goals): an integer too
    long for Python is a :class:`LongIntegerError` (a ``JSONDecodeError`` with its line), not a
    bare ValueError."""
    try:
        return (decoder or _DECODER).decode(text)
    except _LongInteger:
        raise _long_integer_error(text) from None


_DECODER = json.JSONDecoder(parse_int=_whole_number)


def _positioned_decoder(text: str) -> json.JSONDecoder:
    decoder = json.JSONDecoder(parse_int=_whole_number)
    newlines = [i for i, char in enumerate(text) if char == "\n"]

    def line_at(offset: int) -> int:
        return bisect.bisect_left(newlines, offset) + 1

    def parse_object(s_and_end, strict, scan_once, object_hook, object_pairs_hook, memo=None):  # type: ignore[no-untyped-def]
        value, new_end = json.decoder.JSONObject(s_and_end, strict, scan_once, object_hook, object_pairs_hook, memo)
        result = _Dict(value)
        result.line = line_at(s_and_end[1])
        return result, new_end

    def parse_array(s_and_end, scan_once):  # type: ignore[no-untyped-def]
        value, new_end = json.decoder.JSONArray(s_and_end, scan_once)
        result = _List(value)
        result.line = line_at(s_and_end[1])
        return result, new_end

    decoder.parse_object = parse_object  # type: ignore[attr-defined]
    decoder.parse_array = parse_array  # type: ignore[attr-defined]
    decoder.scan_once = json.scanner.py_make_scanner(decoder)  # type: ignore[attr-defined]
    return decoder


TOO_DEEP = "JSON nested too deeply (FOON objects are at most a few levels deep)"


def load_json(path: Path) -> Any:
    """Decode a JSON file; errors name the file and line."""
    return _decode(path, read_text_file(path))


def _decode(path: Path, text: str) -> Any:
    try:
        return decode_json(text, _positioned_decoder(text))
    except json.JSONDecodeError as error:
        raise InputError(path, error.lineno, f"invalid JSON: {error.msg}") from None
    except RecursionError:
        raise InputError(path, None, TOO_DEEP) from None


def _line(value: Any, fallback: int) -> int:
    return getattr(value, "line", fallback)


def _string_list(value: Any, what: str, path: Path, line: int, unique: bool = True) -> tuple[str, ...]:
    if value is None:
        return ()
    if not isinstance(value, list) or not all(isinstance(item, str) for item in value):
        raise InputError(path, _line(value, line), f"{what} must be a list of strings")
    names: list[str] = []
    for item in value:
        name = normalise_name(item)
        if name and (not unique or name not in names):
            names.append(name)
    return tuple(names)


def json_kind(value: Any) -> str:
    """What a JSON value is, in JSON's words: an object, a list, a string, a number, true or false, null."""
    if isinstance(value, dict):
        return "an object"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, bool):
        return "true or false"
    if isinstance(value, (int, float)):
        return "a number"
    return "null" if value is None else type(value).__name__


def object_from_json(value: Any, path: Path, line: int, ignored: frozenset[str] = frozenset()) -> FoonObject:
    """Read one ``{label, states, ingredients, container}`` object; fields in ``ignored`` may stand
    beside them (the ``id`` of a dish in ``recipe_category.json``, another tool's numbering)."""
    if not isinstance(value, dict):
        raise InputError(path, _line(value, line), f"expected an object with a label, found {json_kind(value)}")
    at = _line(value, line)
    label = value.get("label")
    if not isinstance(label, str):
        raise InputError(path, at, "object has no \"label\" string")
    label = normalise_name(label)
    if not label:
        raise InputError(path, at, "empty object label")
    unknown = set(value) - {"label", "states", "ingredients", "container"} - ignored
    if unknown:
        raise InputError(path, at, f"unknown object field(s): {', '.join(sorted(unknown))}")
    container = value.get("container")
    if container is not None and not isinstance(container, str):
        raise InputError(path, at, "\"container\" must be a string or null")
    container = normalise_name(container) if container is not None else None
    obj = FoonObject(
        label,
        _string_list(value.get("states"), "\"states\"", path, at),
        _string_list(value.get("ingredients"), "\"ingredients\"", path, at, unique=False),
        container or None,
    )
    return check_object(obj, str(path), at)


def parse_object_text(text: str, where: str) -> FoonObject:
    """One object written as JSON on a command line (``where`` names the option in errors); the
    ``object_id`` and ``goal_id`` a plan's JSON gives its goal are read past (the caller checks them)."""
    try:
        value = decode_json(text)
    except json.JSONDecodeError as error:
        raise InputError(where, None, f"invalid JSON object: {error.msg}") from None
    except RecursionError:
        raise InputError(where, None, TOO_DEEP) from None
    return object_from_json(value, Path(where), 1, ANSWER_IDS | {"goal_id"})


_BLANK = re.compile(r"[ \t\n\r]*")  # what JSON allows between tokens


def _list_items_with_lines(text: str) -> list[tuple[Any, int]] | None:
    """The items of a JSON list, each with the line it starts on, decoded by json's C scanner;
    None when the text is not one well-formed list (the positioned decoder then says why)."""
    decoder = _DECODER  # a long integer: a ValueError, so None (the positioned decoder names its line)
    at = _BLANK.match(text).end()  # type: ignore[union-attr]
    if text[at:at + 1] != "[":
        return None
    at = _BLANK.match(text, at + 1).end()  # type: ignore[union-attr]
    items = []
    line, counted = 1, 0  # the line of text[counted]: newlines are counted once, between items
    if text[at:at + 1] == "]":
        at += 1
    else:
        while True:
            try:
                value, end = decoder.raw_decode(text, at)
            except (ValueError, RecursionError):
                return None
            line += text.count("\n", counted, at)
            counted = at
            items.append((value, line))
            at = _BLANK.match(text, end).end()  # type: ignore[union-attr]
            separator = text[at:at + 1]
            at = _BLANK.match(text, at + 1).end()  # type: ignore[union-attr]
            if separator == "]":
                break
            if separator != ",":
                return None
    return items if _BLANK.match(text, at).end() == len(text) else None  # type: ignore[union-attr]


def read_object_list(path: Path, what: str) -> list[tuple[FoonObject, int]]:
    """A kitchen or goals file: a list of objects, each with the line it starts on."""
    text = read_text_file(path)
    items = _list_items_with_lines(text)
    if items is not None:
        try:
            return [(object_from_json(item, path, line), line) for item, line in items]
        except InputError:
            pass  # read again below, where the error names the line of the value at fault
    data = _decode(path, text)
    if not isinstance(data, list):
        raise InputError(path, _line(data, 1), f"a {what} file must be a JSON list of objects")
    return [(object_from_json(item, path, data.line), _line(item, data.line)) for item in data]


def parse_foon_json(path: Path) -> list[UnitOccurrence]:
    """A JSON subgraph: a list of units with ``input_nodes``, ``motion_node``, ``output_nodes``."""
    data = load_json(path)
    if not isinstance(data, list):
        raise InputError(path, _line(data, 1), "a JSON subgraph must be a list of functional units")
    return _units_from_json(data, path)


def parse_task_tree_json(path: Path) -> tuple[list[UnitOccurrence], FoonObject | None]:
    """A task tree as ``foonkb plan --format json`` writes it, or a plain JSON subgraph.

    The tree form is ``{"goal": object, "steps": [unit, ...], ...}``; each step is a unit as in a
    subgraph (extra keys such as ``unit_id`` are ignored, and so are the objects' ``object_id`` and
    the goal's ``goal_id``). Returns the units and the goal, if any.
    """
    data = load_json(path)
    if isinstance(data, list):
        return _units_from_json(data, path), None
    if not isinstance(data, dict) or "steps" not in data:
        raise InputError(path, _line(data, 1), 'a task tree must be a list of units or an object with "steps"')
    steps = data["steps"]
    if not isinstance(steps, list):
        raise InputError(path, _line(steps, data.line), '"steps" must be a list of functional units')
    goal = data.get("goal")
    units = _units_from_json(steps, path, ANSWER_IDS)
    return units, None if goal is None else object_from_json(goal, path, data.line, ANSWER_IDS | {"goal_id"})


# The ids an answer's objects carry beside their identity (plan and adapt -f json): read past.
ANSWER_IDS = frozenset({"object_id"})


def _units_from_json(data: list[Any], path: Path, ignored: frozenset[str] = frozenset()) -> list[UnitOccurrence]:
    units = []
    for item in data:
        at = _line(item, _line(data, 1))
        if not isinstance(item, dict):
            raise InputError(path, at, "a functional unit must be a JSON object")
        missing = {"input_nodes", "motion_node", "output_nodes"} - set(item)
        if missing:
            raise InputError(path, at, f"functional unit lacks {', '.join(sorted(missing))}")
        if not isinstance(item["motion_node"], str) or not split_motion(item["motion_node"])[0]:
            raise InputError(path, at, "\"motion_node\" must be a non-empty string")
        motion, starred = split_motion(item["motion_node"])
        check_name(motion, "motion", str(path), at)
        sides = []
        for side in ("input_nodes", "output_nodes"):
            nodes = item[side]
            if not isinstance(nodes, list):
                raise InputError(path, _line(nodes, at), f"\"{side}\" must be a list of objects")
            sides.append(tuple(object_from_json(node, path, at, ignored) for node in nodes))
        units.append(UnitOccurrence(sides[0], motion, sides[1], str(path), at, starred=starred))
    return units
