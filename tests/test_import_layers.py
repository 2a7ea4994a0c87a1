"""The package's import structure (issue 42): no module imports, at any depth or inside a function,
a module that imports it back; and the freshness of derived tables (the base tables' fingerprint,
every stale mark) has one home.

Read from the source as text (ast), so it holds for whatever layout the packages have: ``foonkb/``
installs as ``foonkb``, the top-level ``loader/`` as ``foonkb.loader`` (pyproject's package-dir).
"""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx

REPO = Path(__file__).resolve().parents[1]
PACKAGES = {"foonkb": "foonkb", "loader": "foonkb.loader"}  # folder -> the package it installs as
# The queries that read the fingerprint or set a stale mark.
FRESHNESS_QUERIES = ("derive/fingerprint.sql", "derive/stored_fingerprint.sql", "derive/mark_stale.sql", "datalog/mark_stale.sql")


def _modules() -> dict[str, Path]:
    found = {}
    for folder, package in PACKAGES.items():
        for path in sorted((REPO / folder).rglob("*.py")):
            parts = list(path.relative_to(REPO / folder).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            found[".".join([package, *parts])] = path
    return found


def _imports(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """The package's modules that ``name`` imports, at the top or inside functions; a package's
    ``__init__`` is not counted as imported by its own modules."""
    in_package = path.name == "__init__.py"
    wanted = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if node.level:
                base = name.split(".") if in_package else name.split(".")[:-1]
                module = ".".join(base[: len(base) - node.level + 1] + ([module] if module else []))
            targets = [module, *(f"{module}.{alias.name}" for alias in node.names)]
        else:
            continue
        for target in targets:
            while target and target not in modules:
                target = target.rpartition(".")[0]
            own_package = modules.get(target, Path()).name == "__init__.py" and name.startswith(target + ".")
            if target and target != name and not own_package:
                wanted.add(target)
    return wanted


def test_no_module_imports_a_module_that_imports_it_back():
    modules = _modules()
    graph = nx.DiGraph()
    graph.add_nodes_from(modules)
    for name, path in modules.items():
        graph.add_edges_from((name, target) for target in _imports(name, path, modules))
    circles = sorted(" -> ".join(cycle) for cycle in nx.simple_cycles(graph))
    assert circles == []


def _stage(name: str, modules: dict[str, Path]) -> str:
    """A module's stage: its package (foonkb.loader, foonkb.datalog, ...), or the module itself
    where it sits in foonkb/ directly."""
    package = name if modules[name].name == "__init__.py" else name.rpartition(".")[0]
    return name if package == "foonkb" else package


def test_no_stage_imports_a_stage_that_imports_it_back():
    """Stages (packages) are floors too: the loader used query.py's unnest_select while query.py
    read the loader's JSON decoder, so no floor had the loader under it."""
    modules = _modules()
    graph = nx.DiGraph()
    for name, path in modules.items():
        graph.add_edges_from(
            (_stage(name, modules), _stage(target, modules))
            for target in _imports(name, path, modules)
            if _stage(target, modules) != _stage(name, modules)
        )
    circles = sorted(" -> ".join(cycle) for cycle in nx.simple_cycles(graph))
    assert circles == []


def test_the_fingerprint_and_every_stale_mark_have_one_home():
    """Before issue 42 the loader marked outputs stale through kb_datalog, query.py marked the
    derivation stale and plan.py computed the fingerprint; now one module does all four."""
    users = {
        name
        for name, path in _modules().items()
        if any(f'"{query}"' in path.read_text(encoding="utf-8") for query in FRESHNESS_QUERIES)
    }
    assert len(users) == 1 and next(iter(users)).rpartition(".")[2] == "freshness", users
