"""The reference normaliser: identity, deduplication and provenance in Python.

The test oracle of ``queries/load/normalise.sql`` (``tests/test_loader_sql.py``, which loads every
corpus both ways): ``foonkb load`` does not use it.

Objects are the same when label, state set, ingredient set and container are equal; units are the
same when motion, input set and output set are equal (``../shared/docs/reference-semantics.md``).
Duplicates are dropped and the first is kept, but every occurrence stays as provenance. Objects are
numbered in order of first appearance (units in file order; inputs, then outputs), so ids match the
paper's tool; kitchen items, goals and dishes that the FOON lacks get ids after every FOON object.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from foonkb.loader.read import SourceFile
from foonkb.loader.recipe_tables import DishCategory, IngredientMapping

from foonkb.foon.model import FoonObject, ObjectKey


@dataclass(frozen=True, slots=True)
class Unit:
    """A distinct functional unit, its objects as ids in the order first written."""

    motion: str
    inputs: tuple[int, ...]
    outputs: tuple[int, ...]
    input_flags: tuple[int | None, ...]
    output_flags: tuple[int | None, ...]
    # As first written, repeats included (the universal FOON lists some inputs twice): what the
    # FOON writer prints, so paper-mode files have the paper tool's lines. Identity and rules use
    # the distinct ``inputs`` and ``outputs`` above.
    written_inputs: tuple[int, ...] = ()
    written_outputs: tuple[int, ...] = ()
    written_input_flags: tuple[int | None, ...] = ()
    written_output_flags: tuple[int | None, ...] = ()


@dataclass(frozen=True, slots=True)
class Occurrence:
    """Where a unit was written: one row per block of every file, duplicates included."""

    unit_id: int
    source_id: int
    line: int
    block: int  # ordinal of the block in its file, from 0
    motion_tag: str | None
    motion_times: str | None
    starred: bool


@dataclass(frozen=True, slots=True)
class Listed:
    """A kitchen item or a goal: the object it names and the line it stands on."""

    object_id: int
    line: int
    source: str


@dataclass
class KnowledgeBase:
    """Everything the loader knows, ready for :func:`oracle.store.load_database`."""

    objects: list[FoonObject] = field(default_factory=list)
    foon_object_count: int = 0
    units: list[Unit] = field(default_factory=list)
    occurrences: list[Occurrence] = field(default_factory=list)
    sources: list[SourceFile] = field(default_factory=list)
    kitchen: list[Listed] = field(default_factory=list)
    goals: list[Listed] = field(default_factory=list)
    utensils: list[str] = field(default_factory=list)
    motion_rates: dict[str, float] = field(default_factory=dict)
    # Recipe adaptation's lookup tables: each category's type names and dishes, the ingredients
    # a dish keeps, the fixed ingredient mappings.
    dish_categories: list[tuple[tuple[str, ...], list[Listed]]] = field(default_factory=list)
    default_ingredients: list[str] = field(default_factory=list)
    ingredient_mappings: list[IngredientMapping] = field(default_factory=list)
    _object_ids: dict[ObjectKey, int] = field(default_factory=dict, repr=False)

    def object_id(self, obj: FoonObject) -> int:
        """The id of ``obj``, adding it when it is new."""
        key = obj.key
        found = self._object_ids.get(key)
        if found is None:
            found = len(self.objects)
            self._object_ids[key] = found
            self.objects.append(obj)
        return found

    def find_object(self, obj: FoonObject) -> int | None:
        """The id of an object already known, or None."""
        return self._object_ids.get(obj.key)


def _distinct(ids: list[int], flags: Sequence[int | None]) -> tuple[tuple[int, ...], tuple[int | None, ...]]:
    seen: dict[int, int | None] = {}
    for position, object_id in enumerate(ids):
        if object_id not in seen:
            seen[object_id] = flags[position] if position < len(flags) else None
    return tuple(seen), tuple(seen.values())


def _padded(flags: Sequence[int | None], length: int) -> tuple[int | None, ...]:
    return tuple(flags[i] if i < len(flags) else None for i in range(length))


def build_knowledge_base(
    sources: Sequence[SourceFile],
    kitchen: Sequence[tuple[FoonObject, int]] = (),
    goals: Sequence[tuple[FoonObject, int]] = (),
    utensils: Sequence[str] = (),
    motion_rates: dict[str, float] | None = None,
    kitchen_path: str = "",
    goals_path: str = "",
    dish_categories: Sequence[DishCategory] = (),
    dishes_path: str = "",
    default_ingredients: Sequence[str] = (),
    ingredient_mappings: Sequence[IngredientMapping] = (),
) -> KnowledgeBase:
    """Merge parsed files into one universal FOON and attach the kitchen, goals and side files."""
    kb = KnowledgeBase(
        sources=list(sources),
        utensils=list(utensils),
        motion_rates=dict(motion_rates or {}),
        default_ingredients=list(default_ingredients),
        ingredient_mappings=list(ingredient_mappings),
    )
    unit_ids: dict[tuple[str, frozenset[int], frozenset[int]], int] = {}
    for source_id, source in enumerate(sources):
        for block, occurrence in enumerate(source.units):
            written_inputs = tuple(kb.object_id(o) for o in occurrence.inputs)
            written_outputs = tuple(kb.object_id(o) for o in occurrence.outputs)
            inputs, input_flags = _distinct(list(written_inputs), occurrence.input_flags)
            outputs, output_flags = _distinct(list(written_outputs), occurrence.output_flags)
            key = (occurrence.motion, frozenset(inputs), frozenset(outputs))
            unit_id = unit_ids.get(key)
            if unit_id is None:
                unit_id = unit_ids[key] = len(kb.units)
                kb.units.append(
                    Unit(
                        occurrence.motion,
                        inputs,
                        outputs,
                        input_flags,
                        output_flags,
                        written_inputs,
                        written_outputs,
                        _padded(occurrence.input_flags, len(written_inputs)),
                        _padded(occurrence.output_flags, len(written_outputs)),
                    )
                )
            kb.occurrences.append(
                Occurrence(
                    unit_id,
                    source_id,
                    occurrence.line,
                    block,
                    occurrence.motion_tag,
                    occurrence.motion_times,
                    occurrence.starred,
                )
            )
    kb.foon_object_count = len(kb.objects)
    kb.kitchen = [Listed(kb.object_id(obj), line, kitchen_path) for obj, line in kitchen]
    kb.goals = [Listed(kb.object_id(obj), line, goals_path) for obj, line in goals]
    kb.dish_categories = [
        (category.types, [Listed(kb.object_id(obj), line, dishes_path) for obj, line in category.dishes])
        for category in dish_categories
    ]
    return kb
