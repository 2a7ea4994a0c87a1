"""Hand-made knowledge bases for the tests of ``adapt``: a few FOON units written as text, a kitchen,
its utensils and the dish categories in a folder, loaded and derived, and the checks every
composed tree must pass (it replays, covers, and a cook's measures find nothing).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import foonkb
from foonkb.adapt.measures import measure_trees


def foon_unit(inputs: list[str], motion: str, outputs: list[str]) -> str:
    """One functional unit in the FOON text format: ``O``/``S`` lines in, the motion, lines out, ``//``."""
    return "\n".join([*inputs, f"M\t{motion}", *outputs, "//"])


def kitchen_item(label: str, states: list[str], container: str | None = None) -> dict[str, Any]:
    """One object of a kitchen.json, holding no ingredients."""
    return {"label": label, "states": states, "ingredients": [], "container": container}


@contextmanager
def composed_kb(folder: Path, foon: str, kitchen: list[dict[str, Any]], utensils: list[str],
                categories: dict[str, list[str]]) -> Iterator[foonkb.KnowledgeBase]:
    """The knowledge base of ``folder`` (``recipe.txt``, ``kitchen.json``, ``utensils.txt``,
    ``recipe_category.json`` and no default ingredients), loaded and derived; closed after."""
    (folder / "recipe.txt").write_text(foon)
    (folder / "kitchen.json").write_text(json.dumps(kitchen))
    (folder / "utensils.txt").write_text("".join(f"{u}\n" for u in utensils))
    (folder / "recipe_category.json").write_text(json.dumps(categories))
    (folder / "default_ingredients.txt").write_text("")
    kb = foonkb.connect(folder / "kb.duckdb")
    try:
        kb.load(folder)
        kb.derive()
        yield kb
    finally:
        kb.close()


def assert_sound(adapter: Any, adapted: Any) -> None:
    """The tree replays and covers, and the cook's measures find no raw food served, no cut
    ingredient whole, no uncracked egg, no unlisted food, none lost and none on the stove."""
    assert adapted.replays and adapted.covers and adapted.unreached == ()
    (m,) = measure_trees([adapted], adapter.not_food)
    assert (m.raw_served, m.whole, m.uncracked, m.unlisted, m.not_reaching, m.non_vessel) == (False, (), (), (), (), ())
