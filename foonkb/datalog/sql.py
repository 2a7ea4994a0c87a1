"""SQL generation stage: one checked rule body → one DuckDB ``SELECT``.

A body becomes ``SELECT DISTINCT <head> FROM <positive atoms> WHERE <joins and conditions>``:
the first occurrence of a variable binds it to a column, later ones join on it; ``x = expr`` binds
``x`` to an expression; negations become ``NOT EXISTS``; aggregates become correlated scalar
subqueries (``count`` and ``sum`` of nothing are 0; ``min``/``max`` of nothing do not fire).

Relation ``r`` lives in table ``"r_r"`` with columns ``c0, c1, ...``; a semi-naive variant reads
one atom from the delta table ``"d_r"`` instead. Program constants are rendered as SQL literals
(strings with ``'`` doubled); no user input reaches this module.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from . import ast

COMPARATORS = {"=": "=", "!=": "<>", "<": "<", "<=": "<=", ">": ">", ">=": ">="}
ARITHMETIC = {"+": "+", "-": "-", "*": "*", "/": "//", "%": "%"}


def table(relation: str) -> str:
    return f'"r_{relation}"'


def delta_table(relation: str, parity: int = 0) -> str:
    """The delta of ``relation``; rounds alternate between two tables, so none is renamed."""
    return f'"d{parity}_{relation}"'


def literal(value: int | str) -> str:
    if isinstance(value, int):
        return str(value)
    return "'" + value.replace("'", "''") + "'"


@dataclass
class _Scope:
    bindings: dict[str, str]
    from_items: list[str] = field(default_factory=list)
    conditions: list[str] = field(default_factory=list)


class BodyCompiler:
    """Compiles rule bodies; ``alias_counter`` keeps aliases unique across nested subqueries."""

    def __init__(self) -> None:
        self.alias_counter = 0

    def _alias(self) -> str:
        self.alias_counter += 1
        return f"t{self.alias_counter}"

    def expression(self, expr: ast.Expr, scope: _Scope) -> str:
        if isinstance(expr, ast.Var):
            return scope.bindings[expr.name]
        if isinstance(expr, ast.Const):
            return literal(expr.value)
        if isinstance(expr, ast.BinOp):
            return f"({self.expression(expr.left, scope)} {ARITHMETIC[expr.op]} {self.expression(expr.right, scope)})"
        if isinstance(expr, ast.Negate):
            return f"(- {self.expression(expr.operand, scope)})"
        if isinstance(expr, ast.Functor):
            args = [self.expression(a, scope) for a in expr.args]
            if expr.name == "min":
                return f"least({', '.join(args)})"
            if expr.name == "max":
                return f"greatest({', '.join(args)})"
            if expr.name == "cat":
                return f"concat({', '.join(args)})"
            if expr.name == "strlen":
                return f"cast(length({args[0]}) as bigint)"
            if expr.name == "to_number":
                return f"cast({args[0]} as bigint)"
            return f"cast({args[0]} as varchar)"  # to_string
        if isinstance(expr, ast.Aggregate):
            return self._aggregate(expr, scope)
        raise AssertionError(f"cannot compile {expr!r}")  # wildcards are filtered by the checker

    def _aggregate(self, agg: ast.Aggregate, outer: _Scope) -> str:
        inner = self.body(agg.body, dict(outer.bindings), {})
        if agg.kind == "count":
            value = "count(*)"
        else:
            assert agg.target is not None
            function = {"sum": "sum", "min": "min", "max": "max"}[agg.kind]
            value = f"{function}({self.expression(agg.target, inner)})"
            if agg.kind == "sum":
                value = f"coalesce({value}, 0)"
        query = f"(select {value}{self._from_where(inner)})"
        if agg.kind in ("min", "max"):
            outer.conditions.append(f"{query} is not null")
        return query

    @staticmethod
    def _from_where(scope: _Scope) -> str:
        text = f" from {', '.join(scope.from_items)}" if scope.from_items else ""
        if scope.conditions:
            text += " where " + " and ".join(scope.conditions)
        return text

    def body(
        self, literals: tuple[ast.Literal, ...], bindings: dict[str, str], sources: dict[int, str]
    ) -> _Scope:
        """Bind variables and collect FROM items and conditions; ``sources`` maps the index of a
        literal to the table it reads instead of its relation's (the semi-naive delta)."""
        scope = _Scope(dict(bindings))
        deferred: list[tuple[str, ast.Expr]] = []
        for index, lit in enumerate(literals):
            if not isinstance(lit, ast.Atom):
                continue
            alias = self._alias()
            scope.from_items.append(f"{sources.get(index, table(lit.relation))} as {alias}")
            for column, arg in enumerate(lit.args):
                ref = f"{alias}.c{column}"
                if isinstance(arg, ast.Wildcard):
                    continue
                if isinstance(arg, ast.Var):
                    if arg.name in scope.bindings:
                        scope.conditions.append(f"{ref} = {scope.bindings[arg.name]}")
                    else:
                        scope.bindings[arg.name] = ref
                else:
                    deferred.append((ref, arg))
        used: set[int] = set()
        changed = True
        while changed:
            changed = False
            for index, lit in enumerate(literals):
                if index in used or not isinstance(lit, ast.Comparison) or lit.op != "=":
                    continue
                for this, other in ((lit.left, lit.right), (lit.right, lit.left)):
                    if (
                        isinstance(this, ast.Var)
                        and this.name not in scope.bindings
                        and ast.variables(other) <= scope.bindings.keys()
                    ):
                        scope.bindings[this.name] = self.expression(other, scope)
                        used.add(index)
                        changed = True
                        break
        for ref, arg in deferred:
            scope.conditions.append(f"{ref} = {self.expression(arg, scope)}")
        for index, lit in enumerate(literals):
            if index in used:
                continue
            if isinstance(lit, ast.Comparison):
                left, right = self.expression(lit.left, scope), self.expression(lit.right, scope)
                scope.conditions.append(f"{left} {COMPARATORS[lit.op]} {right}")
            elif isinstance(lit, ast.Negation):
                scope.conditions.append(self._not_exists(lit.atom, scope))
            elif isinstance(lit, ast.BoolLiteral) and not lit.value:
                scope.conditions.append("false")
        return scope

    def _not_exists(self, atom: ast.Atom, scope: _Scope) -> str:
        alias = self._alias()
        conditions = [
            f"{alias}.c{column} = {self.expression(arg, scope)}"
            for column, arg in enumerate(atom.args)
            if not isinstance(arg, ast.Wildcard)
        ]
        where = f" where {' and '.join(conditions)}" if conditions else ""
        return f"not exists (select 1 from {table(atom.relation)} as {alias}{where})"

    def rule_select(
        self, rule: ast.Rule, head: ast.Atom, sources: dict[int, str] | None = None, distinct: bool = True
    ) -> str:
        """``SELECT DISTINCT`` of the head's tuples that ``rule`` derives (``distinct=False``: the
        caller removes duplicates itself)."""
        scope = self.body(rule.body, {}, sources or {})
        columns = ", ".join(f"{self.expression(arg, scope)} as c{i}" for i, arg in enumerate(head.args))
        keyword = "select distinct" if distinct else "select"
        return f"{keyword} {columns or 'true as c0'}{self._from_where(scope)}"

    def subsumed_select(self, sub: ast.Subsumption, dominated_source: str, dominating_source: str) -> str:
        """The tuples of ``dominated_source`` that ``sub`` says a different tuple of
        ``dominating_source`` dominates."""
        atoms = (
            ast.Atom(sub.dominated.relation, sub.dominated.args, sub.line),
            ast.Atom(sub.dominating.relation, sub.dominating.args, sub.line),
        )
        scope = self.body(atoms + sub.body, {}, {0: dominated_source, 1: dominating_source})
        first, second = (item.rsplit(" as ", 1)[1] for item in scope.from_items[:2])
        arity = len(sub.dominated.args)
        same = " and ".join(f"{first}.c{i} = {second}.c{i}" for i in range(arity))
        scope.conditions.append(f"not ({same})")
        columns = ", ".join(f"{first}.c{i} as c{i}" for i in range(arity))
        return f"select distinct {columns}{self._from_where(scope)}"


def semi_naive_variants(rule: ast.Rule, stratum: set[str], parity: int = 0) -> list[dict[int, str]]:
    """For each body atom of a relation in ``stratum``: read that atom from its delta table."""
    return [
        {index: delta_table(lit.relation, parity)}
        for index, lit in enumerate(rule.body)
        if isinstance(lit, ast.Atom) and lit.relation in stratum
    ]
