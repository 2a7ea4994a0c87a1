"""The small files beside a FOON: label lists (utensils, default ingredients) and motion success rates."""

from __future__ import annotations

from pathlib import Path

from foonkb.runtime.errors import InputError
from foonkb.runtime.textfile import read_text_file

from .model import check_name, normalise_name


def read_utensils(path: Path) -> list[str]:
    """``utensils.txt``: one utensil label a line; blank lines and ``#`` comments skipped."""
    return read_labels(path)


def read_labels(path: Path) -> list[str]:
    """A list of labels, one a line (``utensils.txt``, ``default_ingredients.txt``), each once;
    blank lines and ``#`` comments skipped."""
    labels: list[str] = []
    for number, line in enumerate(read_text_file(path).splitlines(), start=1):
        label = normalise_name(line)
        if label and not label.startswith("#"):
            check_name(label, "label", str(path), number)  # a bidirectional control, say
            if label not in labels:
                labels.append(label)
    return labels


def read_motion_rates(path: Path) -> dict[str, float]:
    """``motion.txt``: ``motion<TAB>success rate`` a line, the rate a number from 0 to 1. A motion
    rated twice with the same rate is fine; with two rates it is an error at the second line (which
    one was meant cannot be guessed, and keeping the first silently hid the second)."""
    rates: dict[str, float] = {}
    lines: dict[str, int] = {}
    for number, line in enumerate(read_text_file(path).splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = line.rstrip("\r").split("\t")
        while len(fields) > 2 and not fields[-1].strip():
            fields.pop()  # a trailing TAB is not a field
        if len(fields) < 2:
            raise InputError(path, number, "expected 'motion<TAB>success rate'")
        if len(fields) > 2:  # dropped silently before: a rate meant for another motion, perhaps
            raise InputError(
                path, number, f"expected 'motion<TAB>success rate', found {len(fields)} fields (extra: {fields[2].strip()!r})"
            )
        motion = normalise_name(fields[0])
        try:
            rate = float(fields[1])
        except ValueError:
            raise InputError(path, number, f"success rate {fields[1].strip()!r} is not a number") from None
        if not motion:
            raise InputError(path, number, "empty motion label")
        if not 0.0 <= rate <= 1.0:
            raise InputError(path, number, f"success rate {rate} is outside 0..1")
        if motion in rates and rates[motion] != rate:
            raise InputError(
                path, number, f"motion {motion!r} is rated {fields[1].strip()} here and {rates[motion]:g} at line {lines[motion]}"
            )
        rates.setdefault(motion, rate)
        lines.setdefault(motion, number)
    return rates
