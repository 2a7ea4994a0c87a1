"""The syntax tree of a Soufflé program, as the parser builds it and later stages read it."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Var:
    name: str


@dataclass(frozen=True)
class Wildcard:
    pass


@dataclass(frozen=True)
class Const:
    value: int | str


@dataclass(frozen=True)
class BinOp:
    op: str  # + - * / %
    left: Expr
    right: Expr


@dataclass(frozen=True)
class Negate:
    operand: Expr


@dataclass(frozen=True)
class Functor:
    name: str
    args: tuple[Expr, ...]
    line: int


@dataclass(frozen=True)
class Aggregate:
    kind: str  # count, sum, min, max, mean
    target: Expr | None
    body: tuple[Literal, ...]
    line: int


Expr = Var | Wildcard | Const | BinOp | Negate | Functor | Aggregate


@dataclass(frozen=True)
class Atom:
    relation: str
    args: tuple[Expr, ...]
    line: int
    column: int = 0


@dataclass(frozen=True)
class Negation:
    atom: Atom


@dataclass(frozen=True)
class Comparison:
    op: str  # = != < <= > >=
    left: Expr
    right: Expr
    line: int


@dataclass(frozen=True)
class BoolLiteral:
    value: bool


Literal = Atom | Negation | Comparison | BoolLiteral


@dataclass(frozen=True)
class Rule:
    """``heads :- body.``; a fact has an empty body."""

    heads: tuple[Atom, ...]
    body: tuple[Literal, ...]
    line: int


@dataclass(frozen=True)
class Subsumption:
    """``dominated <= dominating :- body.``: a tuple matching ``dominated`` is dropped when a
    different tuple of the same relation matching ``dominating`` exists and ``body`` holds."""

    dominated: Atom
    dominating: Atom
    body: tuple[Literal, ...]
    line: int


@dataclass(frozen=True)
class Attribute:
    name: str
    type: str


@dataclass(frozen=True)
class Declaration:
    name: str
    attributes: tuple[Attribute, ...]
    line: int

    @property
    def arity(self) -> int:
        return len(self.attributes)


@dataclass(frozen=True)
class IODirective:
    kind: str  # input, output, printsize
    relation: str
    options: dict[str, str | int]
    line: int


@dataclass
class Program:
    path: str
    types: dict[str, tuple[str, int]] = field(default_factory=dict)  # name -> (base, line)
    declarations: dict[str, Declaration] = field(default_factory=dict)
    rules: list[Rule] = field(default_factory=list)
    subsumptions: list[Subsumption] = field(default_factory=list)
    directives: list[IODirective] = field(default_factory=list)

    def io(self, kind: str) -> list[IODirective]:
        return [d for d in self.directives if d.kind == kind]


def variables(expr: Expr | Literal | Atom) -> set[str]:
    """The variables of an expression, atom or literal (not those local to an aggregate)."""
    if isinstance(expr, Var):
        return {expr.name}
    if isinstance(expr, BinOp):
        return variables(expr.left) | variables(expr.right)
    if isinstance(expr, Negate):
        return variables(expr.operand)
    if isinstance(expr, Functor):
        return set().union(*(variables(a) for a in expr.args)) if expr.args else set()
    if isinstance(expr, Atom):
        return set().union(*(variables(a) for a in expr.args)) if expr.args else set()
    if isinstance(expr, Negation):
        return variables(expr.atom)
    if isinstance(expr, Comparison):
        return variables(expr.left) | variables(expr.right)
    return set()
