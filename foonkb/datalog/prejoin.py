"""Join each recursive rule's lower-strata atoms once, before the fixpoint, instead of every round.

In ``chain_depth(u, i, max(d1, d2)) :- chain_depth(u, p, d1), p = i - 1, unit_input(u, i, o),
required(u, o), depth(o, d2)`` only ``chain_depth`` and ``depth`` change while the stratum runs;
``unit_input ⋈ required`` (with ``p = i - 1``) is the same in every round. This stage moves such
parts into a temporary table of their own, a relation named ``@prejoin<k>`` (a name no program can
use), so each round joins the deltas with one table instead of several:

* the lower-strata positive atoms of a rule form the group, when they share variables (no cross
  products) and there are at least two;
* comparisons and negations whose variables the group binds join it, and so does an equality
  that binds a new variable from the group's (``p = i - 1``), which then becomes a column;
* the group's table keeps the variables the rest of the rule uses; the rule reads it as one atom.

The rewritten rules derive exactly what the originals do.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from . import ast
from .check import Stratum
from .sql import BodyCompiler


@dataclass(frozen=True)
class Prejoined:
    """A stratum whose rules read pre-joined tables, and the queries that fill those tables."""

    stratum: Stratum
    tables: dict[str, str]  # relation name -> SELECT giving its rows as c0, c1, ...


def _connected(atoms: list[ast.Atom]) -> bool:
    groups = [ast.variables(a) for a in atoms]
    reached = set(groups[0])
    pending = list(range(1, len(groups)))
    while pending:
        joined = [i for i in pending if groups[i] & reached]
        if not joined:
            return False
        for i in joined:
            reached |= groups[i]
        pending = [i for i in pending if i not in joined]
    return True


def _split(rule: ast.Rule, members: set[str]) -> tuple[list[ast.Literal], list[ast.Literal], set[str]] | None:
    """(group, rest, variables the group binds), or None when the rule gains nothing."""
    atoms = [lit for lit in rule.body if isinstance(lit, ast.Atom) and lit.relation not in members]
    if len(atoms) < 2 or not _connected(atoms):
        return None
    bound: set[str] = set().union(*(ast.variables(a) for a in atoms))
    group: list[ast.Literal] = list(atoms)
    rest = [lit for lit in rule.body if not (isinstance(lit, ast.Atom) and lit.relation not in members)]
    moved = True
    while moved:
        moved = False
        for lit in list(rest):
            if isinstance(lit, ast.Atom):
                continue
            names = ast.variables(lit)
            binds = (
                isinstance(lit, ast.Comparison)
                and lit.op == "="
                and any(
                    isinstance(side, ast.Var) and side.name not in bound and ast.variables(other) <= bound
                    for side, other in ((lit.left, lit.right), (lit.right, lit.left))
                )
            )
            if names <= bound or binds:
                group.append(lit)
                rest.remove(lit)
                bound |= names
                moved = True
    return group, rest, bound


def prejoin(stratum: Stratum, compiler: BodyCompiler, first_number: int = 0) -> Prejoined:
    """Rewrite the recursive rules of ``stratum``; non-recursive rules run once and stay as they are."""
    members = set(stratum.relations)
    tables: dict[str, str] = {}
    rules = []
    for rule in stratum.rules:
        reads_stratum = any(isinstance(lit, ast.Atom) and lit.relation in members for lit in rule.body)
        split = _split(rule, members) if reads_stratum else None
        if split is None:
            rules.append(rule)
            continue
        group, rest, bound = split
        used: set[str] = set().union(*(ast.variables(h) for h in rule.heads), *(ast.variables(lit) for lit in rest))
        exported = sorted(bound & used)
        if not exported:
            rules.append(rule)
            continue
        name = f"@prejoin{first_number + len(tables)}"
        atom = ast.Atom(name, tuple(ast.Var(v) for v in exported), rule.line)
        tables[name] = compiler.rule_select(ast.Rule((atom,), tuple(group), rule.line), atom)
        rules.append(replace(rule, body=(atom, *rest)))
    return Prejoined(replace(stratum, rules=rules), tables)
