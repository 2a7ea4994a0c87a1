"""Parse stage: Soufflé source text → :class:`~foonkb.datalog.ast.Program`.

The grammar is ``souffle.lark`` (LALR). Syntax errors name the line and what was expected.
"""

from __future__ import annotations

import functools
from importlib import resources
from pathlib import Path

import lark
from lark import Token, v_args
from lark.visitors import Transformer_NonRecursive

from foonkb.runtime.textfile import read_text_file

from . import ast
from .errors import DatalogError, program_name


@functools.cache
def _parser() -> lark.Lark:
    # Building the LALR tables takes longer than parsing our rules; cache=True keeps them in the
    # temporary folder, keyed by the grammar's hash and lark's version, for the next process.
    grammar = resources.files("foonkb.datalog").joinpath("souffle.lark").read_text(encoding="utf-8")
    return lark.Lark(grammar, parser="lalr", propagate_positions=True, maybe_placeholders=False, cache=True)


def _unquote(token: str) -> str:
    body = token[1:-1]
    return body.encode("latin-1", "backslashreplace").decode("unicode_escape") if "\\" in body else body


def _int(token: str) -> int:
    return int(token, 0) if token.startswith(("0x", "0b")) else int(token)


@v_args(meta=True)
class _ToAst(Transformer_NonRecursive):  # type: ignore[type-arg]
    def __init__(self, path: str) -> None:
        super().__init__()
        self.program = ast.Program(path)

    # --- items -----------------------------------------------------------------------------
    def start(self, meta, items):  # type: ignore[no-untyped-def]
        return self.program

    def type_decl(self, meta, children):  # type: ignore[no-untyped-def]
        name, base = (str(c) for c in children)
        if name in self.program.types:
            raise DatalogError(self.program.path, meta.line, f"type {name} is declared twice")
        self.program.types[name] = (base, meta.line)

    def attribute(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.Attribute(str(children[0]), str(children[1]))

    def decl(self, meta, children):  # type: ignore[no-untyped-def]
        name = str(children[0])
        if name in self.program.declarations:
            first = self.program.declarations[name].line
            raise DatalogError(self.program.path, meta.line, f"relation {name} is declared twice (first at line {first})")
        self.program.declarations[name] = ast.Declaration(name, tuple(children[1:]), meta.line)

    def io_option(self, meta, children):  # type: ignore[no-untyped-def]
        key, value = children
        text = str(value)
        return str(key), _unquote(text) if text.startswith('"') else text

    def io_options(self, meta, children):  # type: ignore[no-untyped-def]
        return dict(children)

    def io_directive(self, meta, children):  # type: ignore[no-untyped-def]
        kind = str(children[0]).lstrip(".")
        options = children[-1] if isinstance(children[-1], dict) else {}
        for name in children[1:]:
            if isinstance(name, Token):
                self.program.directives.append(ast.IODirective(kind, str(name), options, meta.line))

    def plan(self, meta, children):  # type: ignore[no-untyped-def]
        return None  # query plans are hints for Soufflé; DuckDB plans its own joins

    def plan_version(self, meta, children):  # type: ignore[no-untyped-def]
        return None

    def clause(self, meta, children):  # type: ignore[no-untyped-def]
        body = children[-1] if isinstance(children[-1], tuple) else ()
        heads = tuple(c for c in children if isinstance(c, ast.Atom))
        self.program.rules.append(ast.Rule(heads, body, meta.line))

    def subsumption(self, meta, children):  # type: ignore[no-untyped-def]
        dominated, dominating, body = children
        self.program.subsumptions.append(ast.Subsumption(dominated, dominating, body, meta.line))

    # --- bodies ----------------------------------------------------------------------------
    def body(self, meta, children):  # type: ignore[no-untyped-def]
        return tuple(children)

    def atom(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.Atom(str(children[0]), tuple(children[1:]), meta.line, meta.column)

    def negation(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.Negation(children[0])

    def comparison(self, meta, children):  # type: ignore[no-untyped-def]
        left, op, right = children
        return ast.Comparison(str(op), left, right, meta.line)

    def true_literal(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.BoolLiteral(True)

    def false_literal(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.BoolLiteral(False)

    # --- expressions -----------------------------------------------------------------------
    def number(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.Const(_int(str(children[0])))

    def string(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.Const(_unquote(str(children[0])))

    def wildcard(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.Wildcard()

    def variable(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.Var(str(children[0]))

    def functor(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.Functor(str(children[0]), tuple(children[1:]), meta.line)

    def neg(self, meta, children):  # type: ignore[no-untyped-def]
        operand = children[0]
        if isinstance(operand, ast.Const) and isinstance(operand.value, int):
            return ast.Const(-operand.value)
        if isinstance(operand, ast.Negate) and isinstance(operand.operand, ast.Negate):
            # ---x is -x (in two's complement too): 500 minus signs are two deep, not 500 (DuckDB
            # refuses SQL nested past 1000); --x stays, so a symbol's negation is still refused
            return operand.operand
        return ast.Negate(operand)

    def add(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.BinOp("+", *children)

    def sub(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.BinOp("-", *children)

    def mul(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.BinOp("*", *children)

    def div(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.BinOp("/", *children)

    def mod(self, meta, children):  # type: ignore[no-untyped-def]
        return ast.BinOp("%", *children)

    def aggregate(self, meta, children):  # type: ignore[no-untyped-def]
        kind = str(children[0])
        target = children[1] if len(children) == 3 else None
        return ast.Aggregate(kind, target, children[-1], meta.line)

    def aggregate_body(self, meta, children):  # type: ignore[no-untyped-def]
        only = children[0]
        return only if isinstance(only, tuple) else (only,)


# Operators nested deeper than this (1+1+...+1 with more terms, x-(x-(...)) with more brackets)
# are refused at their rule's line: the later stages walk expressions recursively and
# would exhaust Python's stack near a thousand. (DuckDB refuses SQL nested past its own limit,
# a sum of over 500 terms, in one line too.)
MAX_NESTING = 800


def _nesting(node: object) -> int:
    """How deep the expressions of a rule (or any syntax tree node) nest, found without recursion."""
    deepest = 0
    todo = [(node, 0)]
    while todo:
        item, depth = todo.pop()
        deepest = max(deepest, depth)
        if isinstance(item, ast.BinOp | ast.Comparison):
            children: tuple[object, ...] = (item.left, item.right)
        elif isinstance(item, ast.Negate):
            children = (item.operand,)
        elif isinstance(item, ast.Functor | ast.Atom):
            children = item.args
        elif isinstance(item, ast.Aggregate):
            children = (item.target, *item.body)
        elif isinstance(item, ast.Negation):
            children = (item.atom,)
        elif isinstance(item, ast.Rule):
            children = (*item.heads, *item.body)
        elif isinstance(item, ast.Subsumption):
            children = (item.dominated, item.dominating, *item.body)
        else:
            continue
        todo.extend((child, depth + 1) for child in children)
    return deepest


def _refuse_deep(program: ast.Program) -> None:
    for item in [*program.rules, *program.subsumptions]:
        depth = _nesting(item)
        if depth > MAX_NESTING:
            raise DatalogError(
                program.path, item.line,
                f"an expression nested {depth} levels deep (at most {MAX_NESTING}): compute it in steps, over several rules",
            )


def parse_program(text: str, path: str = "<program>") -> ast.Program:
    """Parse Soufflé source; raises DatalogError with the line of any syntax error."""
    try:
        tree = _parser().parse(text)
    except lark.UnexpectedInput as error:
        line = getattr(error, "line", None)
        if isinstance(error, lark.UnexpectedToken):
            found = "end of file" if error.token.type == "$END" else repr(str(error.token))
            expected = ", ".join(sorted(error.accepts or error.expected))[:200]
            message = f"syntax error: unexpected {found} (expected one of: {expected})"
        elif isinstance(error, lark.UnexpectedCharacters):
            message = f"syntax error: unexpected character {text[error.pos_in_stream]!r}"
        else:
            message = "syntax error: unexpected end of program"
        raise DatalogError(path, line if isinstance(line, int) and line > 0 else None, message) from None
    try:
        # Not recursive: a sum of 500 terms or 500 minus signs is a tree as deep, which lark's
        # recursive Transformer could not walk (a RecursionError).
        program = _ToAst(path).transform(tree)
    except lark.exceptions.VisitError as error:
        if isinstance(error.orig_exc, DatalogError):
            raise error.orig_exc from None
        raise
    _refuse_deep(program)
    return program


def parse_file(path: str | Path) -> ast.Program:
    """Parse a ``.dl`` file."""
    path = Path(path)
    return parse_program(read_text_file(path), program_name(path))
