"""The lookup tables of recipe adaptation (approximate task tree retrieval, Sakib et al. 2022).

They lie beside a FOON, as in ``../shared/foon/universal-2022/``, and ``foonkb adapt`` reads them
from the knowledge base once ``foonkb load`` stored them:

* ``recipe_category.json``: dish categories, keyed by the comma-separated names a recipe's
  ``type`` may take (``"bread,dough,cornbread"``), each a list of the FOON's dish objects;
* ``default_ingredients.txt``: ingredients a dish keeps whether or not a recipe lists them;
* ``default_ingredient_mapping.json``: fixed mappings ``{"object,state": {"object", "state"}}`` of a
  recipe's ingredient to the FOON's name for it.

Errors name the file and line, like every other input.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from foonkb.foon.json_form import _line, load_json, object_from_json
from foonkb.foon.model import FoonObject, normalise_name
from foonkb.runtime.errors import InputError

# A dish may carry the object number of the tool that wrote the file; foonkb finds the object by
# its identity (label, states, ingredients, container) instead.
DISH_FIELDS = frozenset({"id"})


@dataclass(frozen=True)
class DishCategory:
    """One key of ``recipe_category.json``: the type names it stands for and its dishes."""

    types: tuple[str, ...]
    dishes: tuple[tuple[FoonObject, int], ...]  # each dish object with the line it starts on
    line: int


@dataclass(frozen=True)
class IngredientMapping:
    """A recipe's (object, state) and the FOON object (and state, if given) it stands for."""

    object: str
    state: str
    to_object: str
    to_state: str | None
    line: int


def _keyed_entries(path: Path, not_an_object: str) -> list[tuple[str, Any, int]]:
    """A JSON object of comma-separated keys, as (key, value, line of the value) in file order;
    ``not_an_object`` is the error when the file holds something else."""
    data = load_json(path)
    if not isinstance(data, dict):
        raise InputError(path, _line(data, 1), not_an_object)
    return [(key, value, _line(value, _line(data, 1))) for key, value in data.items()]


def _key_names(key: str) -> list[str]:
    return [normalise_name(part) for part in key.split(",")]


def read_dish_categories(path: Path) -> list[DishCategory]:
    """``recipe_category.json``: an object from comma-separated type names to lists of dishes."""
    categories = []
    for key, dishes, at in _keyed_entries(
        path, 'a dish category file must be a JSON object {"type,type": [dishes]}'
    ):
        types = tuple(dict.fromkeys(name for name in _key_names(key) if name))
        if not types:
            raise InputError(path, at, f"category {key!r} names no dish type")
        if not isinstance(dishes, list):
            raise InputError(path, at, f"category {key!r} must be a list of dish objects")
        listed = tuple((object_from_json(item, path, at, ignored=DISH_FIELDS), _line(item, at)) for item in dishes)
        categories.append(DishCategory(types, listed, at))
    return categories


def read_ingredient_mappings(path: Path) -> list[IngredientMapping]:
    """``default_ingredient_mapping.json``: ``{"object,state": {"object": ..., "state": ...}}``."""
    mappings = []
    for key, target, at in _keyed_entries(
        path, 'an ingredient mapping file must be a JSON object {"object,state": {...}}'
    ):
        parts = _key_names(key)
        if len(parts) != 2 or not all(parts):
            raise InputError(path, at, f"key {key!r} must be 'object,state'")
        if not isinstance(target, dict) or not isinstance(target.get("object"), str) or not target["object"].strip():
            raise InputError(path, at, f"mapping of {key!r} must be an object with an \"object\" label")
        state = target.get("state")
        if state is not None and not isinstance(state, str):
            raise InputError(path, at, f"\"state\" of {key!r} must be a string or null")
        mappings.append(
            IngredientMapping(parts[0], parts[1], normalise_name(target["object"]), normalise_name(state) if state else None, at)
        )
    return mappings
