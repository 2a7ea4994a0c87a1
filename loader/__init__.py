"""The loader stage: FOON files → normalised relational facts in DuckDB.

Installed as ``foonkb.loader``. Modules, in pipeline order:

* :mod:`foonkb.foon.model` — the object and unit records the Python parsers produce;
* :mod:`.text_sql` — FOON text parsed in DuckDB (``queries/load/text_parse.sql``), the fast path;
* :mod:`foonkb.foon.text_form` — the FOON text forms (simple, numbered, lab) in Python: files the SQL hands
  back, and the reference the SQL is tested against;
* :mod:`foonkb.foon.json_form` — JSON subgraphs, kitchen and goal files (with line numbers for errors);
* :mod:`.read` — which file goes to which parser;
* :mod:`.stage` — the staging tables both parsers write;
* :mod:`foonkb.foon.sidecars` — utensils and motion success rates;
* :mod:`.recipe_tables` — the lookup tables of recipe adaptation (dish categories, ...);
* :mod:`.recipes` — recipes given as ingredient lists, the inputs of ``foonkb adapt``;
* :mod:`.store` — the DuckDB schema (``schema.sql``) and one-transaction writes;
* :mod:`.facts` — Soufflé ``.facts`` export of the base relations;
* :mod:`.loading` — the whole load, as ``foonkb load`` runs it.

The Python normaliser and writer the SQL loader is tested against are the test oracle, in
``tests/oracle/``.
"""

from __future__ import annotations

import importlib
from typing import Any

# Where each public name lives. They are imported on first use, so that a command that needs only
# the records (``foonkb plan`` reads foonkb.foon.model) does not import the whole loader.
_PUBLIC = {
    "BASE_TABLES": "store",
    "FACT_RELATIONS": "facts",
    "LoadResult": "loading",
    "Sidecars": "loading",
    "export_facts": "facts",
    "load": "loading",
    "load_into": "loading",
    "read_foon_paths": "read",
}

__all__ = sorted(_PUBLIC)  # noqa: PLE0605 -- a list, made from the lazy names above


def __getattr__(name: str) -> Any:
    if name not in _PUBLIC:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
