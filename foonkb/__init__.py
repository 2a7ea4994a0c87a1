"""foonkb: a relational and Datalog knowledge base for FOON task tree retrieval.

The pipeline, one stage per module:

* ``foonkb.loader`` — parse FOON files (text and JSON forms), normalise objects and units by the
  reference identity rules, store them as relational facts in a DuckDB file;
* ``foonkb.datalog`` — run the Soufflé programs in ``rules/`` on the real ``souffle`` binary or on
  the embedded DuckDB engine;
* ``foonkb.derive`` — run ``rules/`` over a loaded knowledge base and store the derived relations;
* ``foonkb.cli`` — the ``foonkb`` command.
"""

__version__ = "0.1.0"
