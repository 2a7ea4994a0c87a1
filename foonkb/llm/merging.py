"""Normalising and merging the candidates' labels (``consolidate``'s step 2, :mod:`foonkb.llm.consolidate`):
every label read as a name of the recipe or the knowledge base, each merge with its reason.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from foonkb.foon.model import FoonObject
from foonkb.llm.cases import _Case
from foonkb.llm.check import _insert
from foonkb.llm.consolidation import Merge, NetworkUnit, Origin
from foonkb.llm.order import (
    best_line,
    step_words,
)
from foonkb.runtime.resources import query_text

MERGE_COLUMNS = [("recipe", "VARCHAR"), ("label", "VARCHAR"), ("name", "VARCHAR"), ("state", "VARCHAR"), ("reason", "VARCHAR")]
GLUED = re.compile(r"[a-z]{7,}")  # a label that may be words glued together
SHORT_WORDS = ("the", "to", "of", "in", "and", "with", "into", "on", "for", "a")


def _split_words(label: str, known: set[str]) -> list[str]:
    """``label`` as the fewest known words, glued (the longer last word on a tie); [] if none."""
    n = len(label)
    best: list[list[str] | None] = [None] * (n + 1)
    best[n] = []
    for i in range(n - 1, -1, -1):
        for j in range(n, i, -1):  # the longer word first
            rest = best[j]
            if rest is not None and label[i:j] in known and (best[i] is None or len(rest) + 1 < len(best[i] or [])):
                best[i] = [label[i:j], *rest]
    return best[0] or []


def _signature(motion: str, inputs: Sequence[FoonObject], outputs: Sequence[FoonObject]) -> tuple[object, ...]:
    """A unit as the candidates agree on it: the motion and the labels in and out."""
    return (motion, tuple(sorted({o.label for o in inputs})), tuple(sorted({o.label for o in outputs})))


class _Normalising:
    """The consolidator's normalising and merging (a part of :class:`foonkb.llm.consolidate.Consolidator`)."""

    def _normalise(self, cases: Sequence[_Case]) -> None:
        for case in cases:
            asked, states = set(), set()
            for candidate in case.candidates.values():
                for step in candidate.steps:
                    for obj in (*step.inputs, *step.outputs):
                        asked.add(obj.label)
                        asked.update(obj.ingredients)
                        if obj.container:
                            asked.add(obj.container)
                        states.update(obj.states)
            listed = sorted({i.object for i in case.recipe.ingredients if i.object})
            rows = self.con.execute(query_text("consolidate/merges.sql"),
                                    {"asked": sorted(asked), "listed": listed, "states": sorted(states)}).fetchall()
            case.merges = {label: Merge(label, name, state, reason) for label, name, state, reason in rows}
            for label, merge in self._split_merges(sorted(asked - set(case.merges)), listed).items():
                case.merges[label] = merge
            units: list[tuple[Origin, str, tuple[FoonObject, ...], tuple[FoonObject, ...]]] = []
            for number, candidate in sorted(case.candidates.items()):
                for n, step in enumerate(candidate.steps, start=1):
                    units.append((Origin(number, n), step.motion, self._objects(case, step.inputs), self._objects(case, step.outputs)))
            agreement: dict[tuple[object, ...], list[Origin]] = {}
            for origin, motion, inputs, outputs in units:
                agreement.setdefault(_signature(motion, inputs, outputs), []).append(origin)
            case.units = [NetworkUnit(o, m, i, out, tuple(agreement[_signature(m, i, out)])) for o, m, i, out in units]
            if case.instructions is not None:  # each candidate step's line: the candidates follow the lines
                lines = case.instructions.words()
                previous: dict[int, int | None] = {}
                for unit in case.units:
                    line = best_line(step_words(unit.motion, unit.inputs, unit.outputs), lines,
                                     previous.get(unit.origin.candidate))
                    line = line if line is not None else previous.get(unit.origin.candidate)
                    previous[unit.origin.candidate] = line
                    if line is not None:
                        case.lines[unit.origin] = line
            self.con.execute(query_text("consolidate/forget.sql"), {"recipe": case.recipe.path})
            _insert(self.con, "consolidate_merges", MERGE_COLUMNS,
                    [(case.recipe.path, m.label, m.name, m.state, m.reason) for m in case.merges.values()])

    def _split_merges(self, labels: Sequence[str], listed: Sequence[str]) -> dict[str, Merge]:
        """Glued labels no other way reads (``butterthemixtosauce``): split into the fewest known
        words (a noun of the lexicon, a word of a knowledge base's name, or a short word such as
        ``the``, ``to``; ``queries/consolidate/known_words.sql``), and read as the name that the
        longest run of words ending with the last spells, the head of the compound
        (``queries/consolidate/split_names.sql``: the recipe's names first): ``butter the mix to
        sauce`` is ``sauce``; ``strawberry milkshake``, whose last word names nothing known, stays."""
        glued = [label for label in labels if GLUED.fullmatch(label)]
        if not glued:
            return {}
        if self._known_words is None:  # read once per run
            from foonkb.adapt.lexicon import wordnet_folder

            found = self.con.execute(query_text("consolidate/known_words.sql"), {"folder": str(wordnet_folder())}).fetchall()
            self._known_words = frozenset(w for (w,) in found) | frozenset(SHORT_WORDS)
        known = self._known_words
        splits = {g: words for g in glued if len(words := _split_words(g, known)) > 1}
        runs = sorted({" ".join(w[i:j]) for w in splits.values() for i in range(len(w)) for j in range(i + 1, len(w) + 1)})
        if not runs:
            return {}
        names = {run: (name, source) for run, name, source in
                 self.con.execute(query_text("consolidate/split_names.sql"), {"runs": runs, "listed": list(listed)}).fetchall()}
        merges = {}
        for label, words in splits.items():
            best: tuple[tuple[int, int, int], str] | None = None
            for i in range(len(words)):  # the runs ending with the last word: the head of the compound
                named = names.get(" ".join(words[i:]))
                if named is not None and words[i] not in SHORT_WORDS:
                    rank = (len(words) - i, -named[1], 0)
                    if best is None or rank > best[0]:
                        best = (rank, named[0])
            if best is None:
                merges[label] = Merge(label, label, None, "no split", " ".join(words))
                continue
            head = best[1]
            # the words before the head naming a listed food too (avocado milk beside milk): two foods
            # glued, not a kind of the head, so the split is refused and the merge says why
            before = words[:len(words) - best[0][0]]
            other = next((" ".join(before[i:j]) for i in range(len(before)) for j in range(len(before), i, -1)
                          if " ".join(before[i:j]) in listed and " ".join(before[i:j]) != head), None)
            if other is not None and head in listed:
                merges[label] = Merge(label, label, None, "no split", " ".join(words), other)
            else:
                merges[label] = Merge(label, head, None, "split", " ".join(words))
        return merges

    def _objects(self, case: _Case, objects: Sequence[FoonObject]) -> tuple[FoonObject, ...]:
        return tuple(dict.fromkeys(self._object(case, o) for o in objects))

    def _object(self, case: _Case, obj: FoonObject) -> FoonObject:
        def name(label: str) -> str:
            merge = case.merges.get(label)
            return merge.name if merge is not None else label

        merge = case.merges.get(obj.label)
        states = list(obj.states)
        if merge is not None and merge.state and merge.state not in states:
            states.insert(0, merge.state)
        label = name(obj.label)
        if label in self.kitchen.utensils and states == ["empty"] and not obj.ingredients and not obj.container:
            case.merges.setdefault(f"{obj.label} (empty)", Merge(f"{obj.label} (empty)", label, None, "empty"))
            states = []
        states = [s for s in states if s != label]  # grinder (grinder)
        states = [t for t in (self._state(case, label, x) for x in states) if t]
        ingredients = tuple(dict.fromkeys(name(x) for x in obj.ingredients))
        return FoonObject(label, tuple(dict.fromkeys(states)), ingredients, name(obj.container) if obj.container else None)

    def _state(self, case: _Case, label: str, state: str) -> str | None:
        """A state the knowledge base has, as written; an unknown one (check's ``unknown-state``)
        read as the known state it spells but for case and spaces (``Liquid``) or ends with
        (``roughlychopped``: chopped), else as no state; each reading a merge ``(state)``."""
        listed = {i.state for i in case.recipe.ingredients if i.object == label and i.state}
        if state in self._known or state in listed:
            return state
        squashed = state.lower().replace(" ", "")
        found = sorted((k for k in self._known if k.replace(" ", "") == squashed), key=len) or sorted(
            (k for k in self._known if len(k) >= 4 and squashed.endswith(k.replace(" ", ""))), key=lambda k: (-len(k), k))
        name = found[0] if found else None
        reason = "known state" if name else "unknown state"
        case.merges.setdefault(f"({state})", Merge(f"({state})", f"({name})" if name else "(no state)", None, reason))
        return name
