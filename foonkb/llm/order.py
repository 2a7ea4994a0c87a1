"""The consolidated tree in the order of the recipe's instructions (issue 43).

A recipe's instructions (``llm-trees/instructions/ID.txt``: one numbered line each) say in what
order a cook does things; a candidate's steps follow them. Each step is matched to the line it
carries out by its words (its motion, counted twice, and its objects' labels against the line's
words, as stems: ``sliced`` and ``slices`` are ``slic``), and the steps are then emitted in a topological order
of the tree that prefers the lowest line: a step comes after every step it needs, and, among the
steps whose needs are met, the one with the lowest line (then the one found first) comes next.
"""

from __future__ import annotations

import heapq
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from foonkb.foon.model import FoonObject
from foonkb.runtime.errors import InputError

# Motions whose FOON name is not the verb a recipe uses for them (the verbs counted as the motion).
MOTION_WORDS = {
    "pick-and-place": ("place", "put", "add", "transfer"),
    "mix": ("mix", "stir", "whisk", "combine", "toss"),
    "pour": ("pour", "drizzle", "add"),
    "insert": ("put", "add", "insert"),
    "sprinkle": ("sprinkle", "season", "add"),
    "blend": ("blend", "puree", "process"),
    "squeeze": ("squeeze", "juice"),
}
STOP = {"a", "an", "and", "the", "of", "in", "into", "on", "onto", "to", "with", "it", "them", "until", "for", "or", "over"}
NUMBERED = re.compile(r"^\s*\d+\s*[.)]\s*")


@dataclass(frozen=True)
class Instructions:
    """A recipe's instructions: the file, and its lines (from 1) without their numbers."""

    path: str
    lines: tuple[str, ...]

    def words(self) -> list[set[str]]:
        return [words(line) for line in self.lines]


def read_instructions(path: str | Path) -> Instructions:
    """``ID.txt``: one instruction a line (``1. Wash ...``), blank lines left out."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(path, None, f"cannot read the instructions: {error}") from None
    lines = tuple(NUMBERED.sub("", line).strip() for line in text.splitlines() if line.strip())
    return Instructions(str(path), lines)


def find_instructions(recipe_id: str, candidates: Sequence[str | Path]) -> Instructions | None:
    """The instructions beside the candidates laid out as ``trees/K/ID.json``:
    ``trees/../instructions/ID.txt`` (the llm-trees layout), or None."""
    for candidate in candidates:
        path = Path(candidate).parent.parent.parent / "instructions" / f"{recipe_id}.txt"
        if path.is_file():
            return read_instructions(path)
    return None


def stem(word: str) -> str:
    """A word's stem, enough to match a recipe's words with FOON's labels and states."""
    w = word.lower()
    if w.endswith("ies") and len(w) > 4:
        w = w[:-3] + "y"
    else:
        for suffix in ("ing", "ed", "es", "s"):
            # what is left keeps a vowel: shred is not shr + ed (shredded is shred)
            if w.endswith(suffix) and len(w) - len(suffix) >= 3 and re.search("[aeiouy]", w[: -len(suffix)]):
                w = w[: -len(suffix)]
                if len(w) > 2 and w[-1] == w[-2] and w[-1] not in "s":  # chopped: chop
                    w = w[:-1]
                break
    if w.endswith("e") and len(w) > 3:
        w = w[:-1]
    return w


def words(text: str) -> set[str]:
    return {stem(w) for w in re.findall(r"[a-z]+", text.lower()) if w not in STOP}


def step_words(motion: str, inputs: Sequence[FoonObject], outputs: Sequence[FoonObject]) -> dict[str, int]:
    """What a step says, each word with its weight: its motion and the verbs recipes use for it
    (2: the action a line names), its objects' labels and containers, and the ingredients it puts
    into something (in an output, in no input) (1)."""
    said: dict[str, int] = {}
    for obj in (*inputs, *outputs):
        for w in words(obj.label) | (words(obj.container) if obj.container else set()):
            said[w] = 1
    had = {x for obj in inputs for x in obj.ingredients}
    for obj in outputs:
        for x in obj.ingredients:
            if x not in had:
                said.update(dict.fromkeys(words(x), 1))
    for w in words(motion.replace("-", " ")) | {stem(w) for w in MOTION_WORDS.get(motion, ())}:
        said[w] = 2
    return said


def best_line(said: dict[str, int], lines: Sequence[set[str]], after: int | None) -> int | None:
    """The line (from 1) sharing the most words with the step (by weight); on a tie the first at or after
    ``after`` (the line of the candidate's previous step), else the last before it; None when no
    line shares a word."""
    scores = [sum(weight for w, weight in said.items() if w in line) for line in lines]
    top = max(scores, default=0)
    if top == 0:
        return None
    tied = [n for n, score in enumerate(scores, start=1) if score == top]
    if after is None:
        return tied[0]
    later = [n for n in tied if n >= after]
    return later[0] if later else tied[-1]


def in_instruction_order(lines: Sequence[int | None], needs: Callable[[int, int], bool], last: int) -> list[int]:
    """A topological order of steps ``0..n-1`` (``needs(j, i)``: step j needs step i, for i < j)
    that prefers the lowest line; step ``last`` (the dish) comes last. A step without a line
    takes the lowest line of the steps that need it, else that of the step before it."""
    n = len(lines)
    before: list[set[int]] = [{i for i in range(j) if needs(j, i)} for j in range(n)]
    if 0 <= last < n:
        before[last] |= set(range(n)) - {last}
    after: list[set[int]] = [set() for _ in range(n)]
    for j, required in enumerate(before):
        for i in required:
            after[i].add(j)
    key: list[float] = [float(x) if x is not None else float("inf") for x in lines]
    for i in reversed(range(n)):  # a step without a line: the lowest line of what needs it
        if lines[i] is None:
            key[i] = min((key[j] for j in after[i] if j != last or lines[j] is not None), default=float("inf"))
    previous = 0.0
    for i in range(n):  # nothing needs it with a line: the line of the step before it
        if key[i] == float("inf"):
            key[i] = previous
        previous = key[i]
    waiting = [len(b) for b in before]
    ready = [(key[i], i) for i in range(n) if not waiting[i]]
    heapq.heapify(ready)
    order = []
    while ready:
        _, i = heapq.heappop(ready)
        order.append(i)
        for j in after[i]:
            waiting[j] -= 1
            if not waiting[j]:
                heapq.heappush(ready, (key[j], j))
    return order
