"""The loader stage: FOON files → normalised relational facts in DuckDB.

Installed as ``foonkb.loader``. Modules, in pipeline order:

* :mod:`.model` — the object and unit records the Python parsers produce;
* :mod:`.text_sql` — FOON text parsed in DuckDB (``queries/load/text_parse.sql``), the fast path;
* :mod:`.foon_text` — the FOON text forms (simple, numbered, lab) in Python: files the SQL hands
  back, and the reference the SQL is tested against;
* :mod:`.foon_json` — JSON subgraphs, kitchen and goal files (with line numbers for errors);
* :mod:`.read` — which file goes to which parser;
* :mod:`.stage` — the staging tables both parsers write;
* :mod:`.sidecars` — utensils and motion success rates;
* :mod:`.recipe_tables` — the lookup tables of recipe adaptation (dish categories, ...);
* :mod:`.recipes` — recipes given as ingredient lists, the inputs of ``foonkb adapt``;
* :mod:`.normalise` — identity, deduplication and provenance in Python (the reference;
  ``queries/load/normalise.sql`` does it for a load);
* :mod:`.store` — the DuckDB schema (``schema.sql``) and one-transaction writes;
* :mod:`.facts` — Soufflé ``.facts`` export of the base relations;
* :mod:`.load` — the whole load, as ``foonkb load`` runs it.
"""

from .facts import FACT_RELATIONS, export_facts
from .load import LoadResult, Sidecars, load, load_into, read_knowledge_base
from .normalise import KnowledgeBase, build_knowledge_base
from .read import read_foon_paths
from .store import BASE_TABLES, load_database

__all__ = [
    "BASE_TABLES",
    "FACT_RELATIONS",
    "KnowledgeBase",
    "LoadResult",
    "Sidecars",
    "build_knowledge_base",
    "export_facts",
    "load",
    "load_into",
    "load_database",
    "read_foon_paths",
    "read_knowledge_base",
]
