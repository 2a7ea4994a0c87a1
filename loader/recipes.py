"""Recipes given as ingredient lists: ``{"id", "type", "title"?, "ingredients": [{"object", "state"}]}``,
the inputs of ``foonkb adapt`` (the evaluation inputs of approximate task tree retrieval, Sakib et
al. 2022). Every error is one line naming the file and line, like every other input.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from foonkb.foon.json_form import _line, load_json
from foonkb.foon.model import check_name, normalise_name
from foonkb.runtime.errors import InputError


@dataclass(frozen=True)
class Ingredient:
    """One ingredient of a recipe, as listed (names normalised) and where."""

    object: str
    state: str | None
    line: int


@dataclass(frozen=True)
class Recipe:
    """A recipe given as an ingredient list."""

    id: str
    type: str
    ingredients: tuple[Ingredient, ...]
    path: str
    line: int | None = None  # where the recipe object opens in its file
    # The dish's name as written ("Pancakes"; Recipe1M has titles), or None: its words choose the
    # reference dish first (queries/adapt/dish_candidates.sql), before the ingredients.
    title: str | None = None

    @property
    def distinct(self) -> list[Ingredient]:
        """The ingredients, each (object, state) once, in the order first listed."""
        seen: dict[tuple[str, str | None], Ingredient] = {}
        for ingredient in self.ingredients:
            seen.setdefault((ingredient.object, ingredient.state), ingredient)
        return list(seen.values())


def read_recipe(path: str | Path, purpose: str = "adapt") -> Recipe:
    """A recipe file; every error is one line naming the file (and line). ``purpose``: what the
    recipe is read for, named when it lists nothing (``adapt``, ``check``)."""
    path = Path(path)
    data = load_json(path)
    if not isinstance(data, dict):
        raise InputError(path, _line(data, 1), 'a recipe must be a JSON object {"id", "type", "ingredients"}')
    at = _line(data, 1)
    if "ingredients" not in data:
        raise InputError(path, at, 'recipe has no "ingredients" list')
    kind = data.get("type")
    if not isinstance(kind, str) or not kind.strip():
        raise InputError(path, at, 'recipe has no "type" string (a dish type, such as "salad")')
    title = data.get("title")
    if title is not None and not isinstance(title, str):
        raise InputError(path, _line(title, at), '"title" must be a string (the dish\'s name, such as "Pancakes") or null')
    title = " ".join(title.split()) or None if title is not None else None
    listed = data["ingredients"]
    if not isinstance(listed, list):
        raise InputError(path, _line(listed, at), '"ingredients" must be a list of {"object", "state"}')
    if not listed:
        raise InputError(path, _line(listed, at), f"recipe lists no ingredients: there is nothing to {purpose}")
    ingredients = []
    for item in listed:
        where = _line(item, _line(listed, at))
        if not isinstance(item, dict) or not isinstance(item.get("object"), str):
            raise InputError(path, where, 'an ingredient must be an object with an "object" label')
        state = item.get("state")
        if state is not None and not isinstance(state, str):
            raise InputError(path, where, '"state" must be a string or null')
        name, state = normalise_name(item["object"]), normalise_name(state) if state else None
        check_name(name, "label", str(path), where)
        if state is not None:
            check_name(state, "state", str(path), where)
        ingredients.append(Ingredient(name, state, where))
    recipe_id = data.get("id", path.stem)
    return Recipe(str(recipe_id), normalise_name(kind), tuple(ingredients), str(path), at, title)


def recipe_paths(paths: Iterable[str | Path]) -> list[Path]:
    """The recipe files among ``paths``: files as given, folders searched for ``*.json`` (sorted)."""
    found: list[Path] = []
    for path in map(Path, paths):
        if path.is_dir():
            files = sorted(p for p in path.rglob("*.json") if p.is_file())
            if not files:
                raise InputError(path, None, "holds no recipe (*.json) file")
            found.extend(files)
        elif path.exists():
            found.append(path)
        else:
            raise InputError(path, None, "no such file or folder")
    return list(dict.fromkeys(found))
