"""Wide rule bodies split into chains of narrower ones before evaluation.

DuckDB plans a join of a few dozen tables well, but not of hundreds: a rule of 1,000 body atoms
compiled to one ``SELECT`` exceeds its expression depth, and past that its join-order search
takes minutes and, when every atom shares a variable, all the memory there is. So a rule with more
than :data:`ATOMS_PER_STEP` positive atoms that are not of its own stratum becomes a chain: the
first atoms make an auxiliary relation of the variables still needed, each next step joins it with
the next atoms, and the rule itself reads the last one (its negations, comparisons and own-stratum
atoms stay in it). The meaning is unchanged: a join is associative. The auxiliary relations
(``_wide<n>_<step>``) are declared with the types of the columns their variables come from.
"""

from __future__ import annotations

import dataclasses
import itertools

from . import ast
from .check import CheckedProgram, check_program

ATOMS_PER_STEP = 16


def _needed_later(literals: list[ast.Literal], heads: tuple[ast.Atom, ...]) -> set[str]:
    names: set[str] = set()
    for literal in literals:
        names |= ast.variables(literal)
        if isinstance(literal, ast.Comparison):  # an aggregate's body may use outer variables
            names |= _aggregate_variables(literal.left) | _aggregate_variables(literal.right)
    for head in heads:
        names |= ast.variables(head)
        for arg in head.args:
            names |= _aggregate_variables(arg)
    return names


def _aggregate_variables(expr: ast.Expr) -> set[str]:
    if isinstance(expr, ast.Aggregate):
        found = set().union(*(ast.variables(l) for l in expr.body)) if expr.body else set()
        return found | (ast.variables(expr.target) if expr.target is not None else set())
    if isinstance(expr, ast.BinOp):
        return _aggregate_variables(expr.left) | _aggregate_variables(expr.right)
    if isinstance(expr, ast.Negate):
        return _aggregate_variables(expr.operand)
    if isinstance(expr, ast.Functor):
        return set().union(*(_aggregate_variables(a) for a in expr.args)) if expr.args else set()
    return set()


def split_wide_rules(checked: CheckedProgram) -> CheckedProgram:
    """``checked`` with every wide rule split (see the module docs); unchanged when none is wide."""
    program = checked.program
    stratum_of = {name: i for i, s in enumerate(checked.strata) for name in s.relations}
    counter = itertools.count()
    rules: list[ast.Rule] = []
    declarations = dict(program.declarations)
    changed = False
    for rule in program.rules:
        own = {stratum_of[h.relation] for h in rule.heads}
        joinable = [
            i for i, l in enumerate(rule.body)
            if isinstance(l, ast.Atom) and stratum_of[l.relation] not in own
        ]
        if len(joinable) <= ATOMS_PER_STEP:
            rules.append(rule)
            continue
        changed = True
        number = next(counter)
        kept = [l for i, l in enumerate(rule.body) if i not in set(joinable)]
        atoms = [rule.body[i] for i in joinable]
        types: dict[str, str] = {}
        for atom in atoms:
            for position, arg in enumerate(atom.args):  # type: ignore[union-attr]
                if isinstance(arg, ast.Var):
                    types.setdefault(arg.name, checked.column_types[atom.relation][position])  # type: ignore[union-attr]
        previous: ast.Atom | None = None
        bound: list[str] = []
        for step, start in enumerate(range(0, len(atoms), ATOMS_PER_STEP)):
            chunk = atoms[start : start + ATOMS_PER_STEP]
            for atom in chunk:
                for name in sorted(ast.variables(atom)):
                    if name not in bound:
                        bound.append(name)
            later = _needed_later(atoms[start + ATOMS_PER_STEP :] + kept, rule.heads)
            carried = [name for name in bound if name in later]
            name = f"_wide{number}_{step}"
            declarations[name] = ast.Declaration(
                name, tuple(ast.Attribute(v, types[v]) for v in carried), rule.line
            )
            head = ast.Atom(name, tuple(ast.Var(v) for v in carried), rule.line)
            body = tuple(([previous] if previous is not None else []) + chunk)
            rules.append(ast.Rule((head,), body, rule.line))
            previous, bound = head, carried
        assert previous is not None
        rules.append(dataclasses.replace(rule, body=(previous, *kept)))
    if not changed:
        return checked
    return check_program(dataclasses.replace(program, declarations=declarations, rules=rules))
