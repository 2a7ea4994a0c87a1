"""Export stage: the merged universal FOON (or a goal's sub-network) written back out.

``foonkb export --db KB -f foon|json|graphml`` writes what the knowledge base holds, from its base
tables (``queries/export/units.sql``; no derive needed for the whole FOON):

* ``foon``: FOON text, one block per distinct unit (the format ``foonkb load`` and FOON_API read);
* ``json``: the JSON subgraph form (a list of units with ``input_nodes``, ``motion_node``,
  ``output_nodes``), which ``foonkb load`` reads too;
* ``graphml``: the bipartite FOON graph for networkx, Gephi and Cytoscape: a node per object
  (``kind`` object, its label, its readable ``text``) and per unit (``kind`` motion, the motion and
  its success rate), an edge from each input to its unit and from each unit to each output.

Loading a ``foon`` or ``json`` export gives the same units and objects again, an object a unit
lists twice twice again (``unit_written``; tested).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from xml.etree import ElementTree

import duckdb

from foonkb.foon.model import FoonObject
from foonkb.foon.writers import foon_text, unit_json
from foonkb.runtime.resources import closure_rows

FORMATS = ("foon", "json", "graphml")
GRAPHML = "http://graphml.graphdrawing.org/xmlns"


@dataclass(frozen=True)
class ExportedUnit:
    unit_id: int
    motion: str
    success_rate: float | None
    inputs: tuple[int, ...]
    outputs: tuple[int, ...]
    written_inputs: tuple[int, ...]  # as the unit's first occurrence wrote them, repeats included
    written_outputs: tuple[int, ...]


def exported_units(con: duckdb.DuckDBPyConnection, goal: int | None = None) -> tuple[list[ExportedUnit], dict[int, FoonObject]]:
    """The units to write (all, or the backward closure of the object ``goal``) and their objects."""
    rows = closure_rows(con, "export/units.sql", {"goal": goal})
    units = [ExportedUnit(u, m, r, tuple(i), tuple(o), tuple(wi), tuple(wo)) for u, m, r, i, o, wi, wo in rows]
    from foonkb.plan.trees import read_objects

    return units, read_objects(con, sorted({i for unit in units for i in unit.inputs + unit.outputs}))


def export_text(con: duckdb.DuckDBPyConnection, output_format: str, goal: int | None = None) -> str:
    """The export in ``output_format`` (one of :data:`FORMATS`)."""
    units, objects = exported_units(con, goal)
    # Objects as written (an input listed twice stays twice: a load of the export gives the same
    # unit_written); the graph has each edge once.
    triples = [([objects[i] for i in u.written_inputs], u.motion, [objects[o] for o in u.written_outputs]) for u in units]
    if output_format == "foon":
        return foon_text(triples)
    if output_format == "json":
        return json.dumps([unit_json(*triple) for triple in triples], indent=1) + "\n"
    if output_format == "graphml":
        return graphml_text(units, objects)
    raise ValueError(f"unknown export format {output_format!r}")


def graphml_text(units: list[ExportedUnit], objects: dict[int, FoonObject]) -> str:
    """The bipartite graph of ``units`` as GraphML (see the module docs)."""
    ElementTree.register_namespace("", GRAPHML)
    root = ElementTree.Element(f"{{{GRAPHML}}}graphml")
    keys = [("kind", "string"), ("label", "string"), ("text", "string"), ("motion", "string"), ("success_rate", "double")]
    for name, kind in keys:
        ElementTree.SubElement(root, f"{{{GRAPHML}}}key", {"id": name, "for": "node", "attr.name": name, "attr.type": kind})
    ElementTree.SubElement(root, f"{{{GRAPHML}}}key", {"id": "side", "for": "edge", "attr.name": "side", "attr.type": "string"})
    graph = ElementTree.SubElement(root, f"{{{GRAPHML}}}graph", {"id": "foon", "edgedefault": "directed"})

    def node(identifier: str, data: dict[str, str]) -> None:
        element = ElementTree.SubElement(graph, f"{{{GRAPHML}}}node", {"id": identifier})
        for key, value in data.items():
            ElementTree.SubElement(element, f"{{{GRAPHML}}}data", {"key": key}).text = value

    def edge(source: str, target: str, side: str) -> None:
        element = ElementTree.SubElement(graph, f"{{{GRAPHML}}}edge", {"source": source, "target": target})
        ElementTree.SubElement(element, f"{{{GRAPHML}}}data", {"key": "side"}).text = side

    for object_id, obj in sorted(objects.items()):
        node(f"o{object_id}", {"kind": "object", "label": obj.label, "text": obj.describe()})
    for unit in units:
        data = {"kind": "motion", "motion": unit.motion, "label": unit.motion}
        if unit.success_rate is not None:
            data["success_rate"] = repr(float(unit.success_rate))
        node(f"u{unit.unit_id}", data)
        for i in unit.inputs:
            edge(f"o{i}", f"u{unit.unit_id}", "input")
        for o in unit.outputs:
            edge(f"u{unit.unit_id}", f"o{o}", "output")
    ElementTree.indent(root)
    return ElementTree.tostring(root, encoding="unicode", xml_declaration=True) + "\n"
