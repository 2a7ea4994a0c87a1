"""Hand-made knowledge bases for tests: a FOON text, a kitchen and its utensils written to a
folder and loaded, and the FOON JSON objects LLM-written candidate trees are made of.

Many tests build a tiny KB of a few units (a tomato sliced, placed in a bowl, mixed into a salad)
to show one rule of ``check``, ``consolidate`` or ``adapt`` at work; this is the one way they do it.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

import foonkb


def foon_object(label: str, states: Sequence[str] = (), ingredients: Sequence[str] = (),
                container: str | None = None) -> dict[str, object]:
    """One object of a FOON JSON unit (``input_nodes``/``output_nodes``), as a candidate tree writes it."""
    return {"label": label, "states": list(states), "ingredients": list(ingredients), "container": container}


def write_kb_folder(folder: Path, foon_text: str, kitchen: list[dict[str, object]], utensils: Iterable[str] = ()) -> Path:
    """``folder`` holding ``foon.txt``, ``kitchen.json`` and, when ``utensils`` are given, ``utensils.txt``."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "foon.txt").write_text(foon_text, encoding="utf-8")
    (folder / "kitchen.json").write_text(json.dumps(kitchen), encoding="utf-8")
    names = list(utensils)
    if names:
        (folder / "utensils.txt").write_text("".join(f"{name}\n" for name in names), encoding="utf-8")
    return folder


@contextmanager
def loaded_kb(folder: Path, foon_text: str, kitchen: list[dict[str, object]], utensils: Iterable[str] = (),
              name: str = "kb.duckdb") -> Iterator[foonkb.KnowledgeBase]:
    """A knowledge base ``folder/name`` loaded from the folder :func:`write_kb_folder` writes; closed after."""
    write_kb_folder(folder, foon_text, kitchen, utensils)
    knowledge = foonkb.connect(folder / name)
    try:
        knowledge.load(folder)
        yield knowledge
    finally:
        knowledge.close()
