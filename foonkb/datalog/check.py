"""Check stage: reject what Soufflé rejects, then stratify.

Checks, each an error naming the relation or variable and the line:

* every relation used is declared, with the declared arity; every type resolves to ``number`` or
  ``symbol`` (``.type T <: number``);
* every head variable, and every variable of a negation, comparison or expression, is grounded by a
  positive atom or by an equality with grounded terms (``p = i - 1``) or an aggregate;
* ``_`` does not appear in heads; only supported functors are used;
* negation and aggregates are stratified: no relation depends negatively on itself.

The result lists strata (strongly connected components) in evaluation order.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from . import ast
from .errors import DatalogError

BASE_TYPES = {"number": "number", "unsigned": "number", "symbol": "symbol"}
FUNCTORS = frozenset({"min", "max", "cat", "strlen", "to_number", "to_string"})


@dataclass
class Stratum:
    """Relations evaluated together; ``recursive`` when some rule reads a relation of its own stratum."""

    relations: list[str]
    rules: list[ast.Rule] = field(default_factory=list)
    subsumptions: list[ast.Subsumption] = field(default_factory=list)
    recursive: bool = False


@dataclass
class CheckedProgram:
    program: ast.Program
    column_types: dict[str, list[str]]  # relation -> base type of each column
    strata: list[Stratum]


def _base_type(program: ast.Program, name: str, line: int) -> str:
    seen = set()
    while name not in BASE_TYPES:
        if name in seen or name not in program.types:
            if name == "float":
                raise DatalogError(program.path, line, "type float is not supported by the embedded engine")
            raise DatalogError(program.path, line, f"unknown type {name}")
        seen.add(name)
        name = program.types[name][0]
    return BASE_TYPES[name]


def _atoms_in(literals: tuple[ast.Literal, ...]) -> list[tuple[ast.Atom, bool]]:
    """Every atom of a body, with whether it is negated or inside an aggregate (a negative edge)."""
    found: list[tuple[ast.Atom, bool]] = []

    def walk_expr(expr: ast.Expr) -> None:
        if isinstance(expr, ast.Aggregate):
            for atom, _ in _atoms_in(expr.body):
                found.append((atom, True))
            if expr.target is not None:
                walk_expr(expr.target)
        elif isinstance(expr, ast.BinOp):
            walk_expr(expr.left)
            walk_expr(expr.right)
        elif isinstance(expr, ast.Negate):
            walk_expr(expr.operand)
        elif isinstance(expr, ast.Functor):
            for arg in expr.args:
                walk_expr(arg)

    for literal in literals:
        if isinstance(literal, ast.Atom):
            found.append((literal, False))
            for arg in literal.args:
                walk_expr(arg)
        elif isinstance(literal, ast.Negation):
            found.append((literal.atom, True))
        elif isinstance(literal, ast.Comparison):
            walk_expr(literal.left)
            walk_expr(literal.right)
    return found


def _check_atom(program: ast.Program, atom: ast.Atom) -> None:
    declaration = program.declarations.get(atom.relation)
    if declaration is None:
        raise DatalogError(program.path, atom.line, f"undefined relation {atom.relation}")
    if declaration.arity != len(atom.args):
        raise DatalogError(
            program.path,
            atom.line,
            f"mismatching arity of relation {atom.relation} (expected {declaration.arity}, got {len(atom.args)})",
        )


def _check_expr(program: ast.Program, expr: ast.Expr, line: int, outer: frozenset[str] = frozenset()) -> None:
    """``outer``: the variables the enclosing body grounds, which an aggregate's body may use."""
    if isinstance(expr, ast.Functor):
        if expr.name not in FUNCTORS:
            raise DatalogError(program.path, expr.line, f"unsupported functor {expr.name}")
        for arg in expr.args:
            _check_expr(program, arg, line, outer)
    elif isinstance(expr, ast.BinOp):
        _check_expr(program, expr.left, line, outer)
        _check_expr(program, expr.right, line, outer)
    elif isinstance(expr, ast.Negate):
        _check_expr(program, expr.operand, line, outer)
    elif isinstance(expr, ast.Aggregate):
        if expr.kind == "mean":
            raise DatalogError(program.path, expr.line, "aggregate mean is not supported by the embedded engine")
        _check_body(program, expr.body, set(outer), line)
        if expr.target is not None:
            _check_expr(program, expr.target, line, outer)


def bound_variables(literals: tuple[ast.Literal, ...], outer: set[str]) -> set[str]:
    """Variables a body grounds: those of positive atoms, then equalities with grounded sides."""
    bound = set(outer)
    for literal in literals:
        if isinstance(literal, ast.Atom):
            bound |= {a.name for a in literal.args if isinstance(a, ast.Var)}
    changed = True
    while changed:
        changed = False
        for literal in literals:
            if isinstance(literal, ast.Comparison) and literal.op == "=":
                for this, other in ((literal.left, literal.right), (literal.right, literal.left)):
                    if isinstance(this, ast.Var) and this.name not in bound and ast.variables(other) <= bound:
                        bound.add(this.name)
                        changed = True
    return bound


def _check_body(program: ast.Program, body: tuple[ast.Literal, ...], outer: set[str], line: int) -> set[str]:
    for literal in body:
        if isinstance(literal, ast.Atom):
            _check_atom(program, literal)
        elif isinstance(literal, ast.Negation):
            _check_atom(program, literal.atom)
    bound = bound_variables(body, outer)
    grounded = frozenset(bound)
    for literal in body:
        if isinstance(literal, ast.Atom):
            for arg in literal.args:
                _check_expr(program, arg, line, grounded)
        elif isinstance(literal, ast.Comparison):
            _check_expr(program, literal.left, line, grounded)
            _check_expr(program, literal.right, line, grounded)
    for literal in body:
        used: set[str] = set()
        if isinstance(literal, ast.Negation):
            used = ast.variables(literal.atom)
        elif isinstance(literal, ast.Comparison):
            used = ast.variables(literal)
        elif isinstance(literal, ast.Atom):
            used = set().union(*(ast.variables(a) for a in literal.args if not isinstance(a, ast.Var))) if literal.args else set()
        for name in sorted(used - bound):
            raise DatalogError(program.path, line, f"ungrounded variable {name}")
    return bound


def _check_rule(program: ast.Program, rule: ast.Rule) -> None:
    bound = _check_body(program, rule.body, set(), rule.line)
    for head in rule.heads:
        _check_atom(program, head)
        for arg in head.args:
            if isinstance(arg, ast.Wildcard):
                raise DatalogError(program.path, rule.line, f"underscore in the head of {head.relation}")
            if isinstance(arg, ast.Aggregate):
                raise DatalogError(program.path, rule.line, "aggregate in a rule head")
            _check_expr(program, arg, rule.line)
            for name in sorted(ast.variables(arg) - bound):
                raise DatalogError(program.path, rule.line, f"ungrounded variable {name}")


def _strongly_connected(nodes: list[str], edges: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's algorithm; components come out dependencies first."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components: list[list[str]] = []
    counter = 0

    def visit(root: str) -> None:
        nonlocal counter
        work = [(root, iter(sorted(edges.get(root, ()))))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            advanced = False
            for child in children:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(edges.get(child, ())))))
                    advanced = True
                    break
                if child in on_stack:
                    low[node] = min(low[node], index[child])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                components.append(sorted(component))

    for node in nodes:
        if node not in index:
            visit(node)
    return components


FUNCTOR_TYPES = {"cat": "symbol", "to_string": "symbol", "strlen": "number", "to_number": "number"}


def _expr_type(expr: ast.Expr, variables: dict[str, str]) -> str | None:
    """The base type an expression has, where it is known (None: a variable of unknown type)."""
    if isinstance(expr, ast.Var):
        return variables.get(expr.name)
    if isinstance(expr, ast.Const):
        return "symbol" if isinstance(expr.value, str) else "number"
    if isinstance(expr, (ast.BinOp, ast.Negate, ast.Aggregate)):
        return "number"
    if isinstance(expr, ast.Functor):
        if expr.name in FUNCTOR_TYPES:
            return FUNCTOR_TYPES[expr.name]
        known = {_expr_type(arg, variables) for arg in expr.args} - {None}
        return known.pop() if len(known) == 1 else None  # min, max: the type of their arguments
    return None


def _check_types(program: ast.Program, rule: ast.Rule, column_types: dict[str, list[str]]) -> None:
    """Soufflé's type rule, for the two base types: a variable bound in a number column is a number
    (in a symbol column, a symbol), and every column it, a constant or an expression fills must be
    of that type."""
    variables: dict[str, str] = {}
    for literal in rule.body:
        if isinstance(literal, ast.Atom):
            for arg, kind in zip(literal.args, column_types[literal.relation]):
                if isinstance(arg, ast.Var) and variables.setdefault(arg.name, kind) != kind:
                    raise DatalogError(
                        program.path, rule.line, f"type error: variable {arg.name} is bound to both a number and a symbol"
                    )
    atoms = [literal for literal in rule.body if isinstance(literal, ast.Atom)]
    atoms += [literal.atom for literal in rule.body if isinstance(literal, ast.Negation)]
    for atom in atoms + list(rule.heads):
        for position, (arg, kind) in enumerate(zip(atom.args, column_types[atom.relation])):
            found = _expr_type(arg, variables)
            if found is not None and found != kind:
                what = f"variable {arg.name}" if isinstance(arg, ast.Var) else "the value"
                raise DatalogError(
                    program.path,
                    rule.line,
                    f"type error: {what} is a {found}, but column {position + 1} of {atom.relation} holds {kind}s",
                )


# Atoms of a rule's own stratum the embedded engine takes in one recursive rule: semi-naive
# evaluation writes one join per such atom, each of all the rule's atoms (k atoms: k joins of k),
# and past a few dozen DuckDB's planning alone outgrows memory and any time limit.
MOST_RECURSIVE_ATOMS = 64


def check_program(program: ast.Program) -> CheckedProgram:
    """Check ``program`` and stratify it; raises DatalogError on the first problem."""
    column_types = {
        name: [_base_type(program, a.type, d.line) for a in d.attributes] for name, d in program.declarations.items()
    }
    for directive in program.directives:
        if directive.relation not in program.declarations:
            raise DatalogError(program.path, directive.line, f"undefined relation {directive.relation} in .{directive.kind}")
    for rule in program.rules:
        _check_rule(program, rule)
        _check_types(program, rule, column_types)
    for sub in program.subsumptions:
        _check_atom(program, sub.dominated)
        _check_atom(program, sub.dominating)
        if sub.dominated.relation != sub.dominating.relation:
            raise DatalogError(program.path, sub.line, "both sides of a subsumption must be the same relation")
        _check_body(program, sub.body, ast.variables(sub.dominated) | ast.variables(sub.dominating), sub.line)

    # Dependency graph: head relation depends on body relations (edges point at dependencies).
    depends: dict[str, set[str]] = {name: set() for name in program.declarations}
    negative: list[tuple[str, str, int]] = []
    for rule in program.rules:
        for atom, is_negative in _atoms_in(rule.body):
            for head in rule.heads:
                depends[head.relation].add(atom.relation)
                if is_negative:
                    negative.append((head.relation, atom.relation, atom.line))
    for sub in program.subsumptions:
        for atom, _ in _atoms_in(sub.body):
            depends[sub.dominated.relation].add(atom.relation)
    components = _strongly_connected(list(program.declarations), depends)
    component_of = {name: i for i, component in enumerate(components) for name in component}
    for head, body, line in negative:
        if component_of[head] == component_of[body]:
            members = ", ".join(components[component_of[head]])
            raise DatalogError(
                program.path,
                line,
                f"unable to stratify relation(s) {{{members}}}: {head} depends on {body} through negation or an aggregate",
            )

    strata = [Stratum(component) for component in components]
    for rule in program.rules:
        for head in rule.heads:
            stratum = strata[component_of[head.relation]]
            if rule not in stratum.rules:
                stratum.rules.append(rule)
            own = sum(component_of[a.relation] == component_of[head.relation] for a, _ in _atoms_in(rule.body))
            if own:
                stratum.recursive = True
            if own > MOST_RECURSIVE_ATOMS:
                raise DatalogError(
                    program.path,
                    rule.line,
                    f"a rule with {own} atoms of its own recursive relations is beyond the embedded engine "
                    f"(at most {MOST_RECURSIVE_ATOMS}: semi-naive evaluation joins that many atoms that many "
                    "times a round); split it into rules with fewer",
                )
    for sub in program.subsumptions:
        strata[component_of[sub.dominated.relation]].subsumptions.append(sub)
    return CheckedProgram(program, column_types, strata)
