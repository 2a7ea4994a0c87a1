"""Transitive closures recognised and evaluated on bitsets, in DuckDB.

A stratum of one binary relation ``T`` whose rules are any number of base rules (bodies without
``T``; their union is ``S``) and one recursive rule of these forms, with distinct variables and
nothing else in the body:

* left-linear ``T(x, z) :- T(x, y), E(y, z).``  — ``T = S ∘ E*``;
* right-linear ``T(x, z) :- E(x, y), T(y, z).`` — ``T = E* ∘ S`` (the left form, transposed);
* doubling ``T(x, z) :- T(x, y), T(y, z).``     — ``T = S⁺``, the left form with ``E = S``.

For these the semi-naive loop pays, every round, a comparison of the new tuples with all of ``T``
(millions of rows for the "unit feeds unit" closure of the universal FOON), and the doubling rule
joins ``T`` with itself: Soufflé does not finish that in 300 s. Here the nodes of ``E`` get dense
ids, the closure ``E⁺`` is one bitstring per node (``P[a] = succ(a) ∪ ⋃ P[b]`` over its successors,
repeated until the total bit count stops growing: one pass per path length, each a join of ``E``
with fixed-size bitstrings), then ``T[x] = ⋃ P[y]`` over ``S(x, y)``, and the bits are expanded
back into tuples. A closure too large for bitsets (:data:`MAX_NODES`, :data:`MAX_EXPANSION`)
goes to the ordinary loop.
"""

from __future__ import annotations

from dataclasses import dataclass

from . import ast
from .check import Stratum

MAX_NODES = 40_000  # bitstrings of n bits, one per node: n² / 8 bytes at most (200 MB)
MAX_EXPANSION = 400_000_000  # bit tests when turning bitstrings back into tuples


def fits(nodes: int, sources: int) -> bool:
    """Whether a closure of ``nodes`` nodes, read from ``sources`` distinct first columns, fits bitsets."""
    return nodes <= MAX_NODES and nodes * sources <= MAX_EXPANSION


@dataclass(frozen=True)
class ClosureForm:
    relation: str
    kind: str  # "left", "right" or "doubling"
    edges: str | None  # E, or None for doubling
    base_rules: tuple[ast.Rule, ...]


def _variables(atom: ast.Atom) -> list[str] | None:
    names = [a.name for a in atom.args if isinstance(a, ast.Var)]
    return names if len(names) == len(atom.args) else None


def closure_form(stratum: Stratum, column_types: dict[str, list[str]]) -> ClosureForm | None:
    """The closure form of a recursive stratum, or None when it is not one."""
    if len(stratum.relations) != 1 or stratum.subsumptions:
        return None
    (relation,) = stratum.relations
    if len(column_types[relation]) != 2:
        return None
    base, recursive = [], []
    for rule in stratum.rules:
        if len(rule.heads) != 1:
            return None
        reads_itself = any(isinstance(l, ast.Atom) and l.relation == relation for l in rule.body) or any(
            isinstance(l, ast.Negation) and l.atom.relation == relation for l in rule.body
        )
        (recursive if reads_itself else base).append(rule)
    if len(recursive) != 1 or not base:
        return None
    (rule,) = recursive
    head = _variables(rule.heads[0])
    if head is None or len(rule.body) != 2 or not all(isinstance(l, ast.Atom) for l in rule.body):
        return None
    first, second = rule.body  # type: ignore[misc]
    a, b = _variables(first), _variables(second)  # type: ignore[arg-type]
    if a is None or b is None or len(a) != 2 or len(b) != 2:
        return None
    x, z = head
    if len({x, z}) != 2:
        return None
    for left, right in ((first, second), (second, first)):
        (lx, ly), (ry, rz) = _variables(left), _variables(right)  # type: ignore[misc]
        if not (lx == x and rz == z and ly == ry and len({x, ly, z}) == 3):
            continue
        if left.relation == relation and right.relation == relation:  # type: ignore[union-attr]
            return ClosureForm(relation, "doubling", None, tuple(base))
        if left.relation == relation:  # type: ignore[union-attr]
            return ClosureForm(relation, "left", right.relation, tuple(base))  # type: ignore[union-attr]
        if right.relation == relation:  # type: ignore[union-attr]
            return ClosureForm(relation, "right", left.relation, tuple(base))  # type: ignore[union-attr]
    return None


def closure_statements(form: ClosureForm, relation_table: str, edges_table: str) -> dict[str, str]:
    """The SQL of each step. ``relation_table`` holds ``S`` (the base rules' tuples, ``c0, c1``)
    when the steps run; the result replaces it. Steps: ``setup`` (edges, nodes, ids: then ask
    ``size``), ``start`` (format ``last``: nodes - 1), ``round`` (repeated while ``total`` grows), ``finish`` (format ``n``: nodes), ``cleanup``."""
    swap = form.kind == "right"
    seed = f"select c1 as c0, c0 as c1 from {relation_table}" if swap else f"select c0, c1 from {relation_table}"
    edges = seed if form.kind == "doubling" else (
        f"select c1 as c0, c0 as c1 from {edges_table}" if swap else f"select c0, c1 from {edges_table}"
    )
    setup = ";\n".join([
        f"create or replace temp table _tc_seed as {seed}",
        f"create or replace temp table _tc_edges as select distinct c0, c1 from ({edges})",
        ("create or replace temp table _tc_nodes as select v, (row_number() over (order by v)) - 1 as id "
        "from (select c0 as v from _tc_edges union select c1 from _tc_edges)"),
        ("create or replace temp table _tc_eid as select a.id as a, b.id as b from _tc_edges "
        "join _tc_nodes a on a.v = _tc_edges.c0 join _tc_nodes b on b.v = _tc_edges.c1"),
    ])
    size = "select (select count(*) from _tc_nodes), (select count(distinct c0) from _tc_seed)"
    start = "create or replace temp table _tc_p as select a, bitstring_agg(b, 0, {last}) as bits from _tc_eid group by a"
    total = "select coalesce(sum(bit_count(bits)), 0) from _tc_p"
    round_sql = (
        "create or replace temp table _tc_p as select p.a, any_value(p.bits) | coalesce(bit_or(q.bits), any_value(p.bits)) as bits "
        "from _tc_p p left join _tc_eid e on e.a = p.a left join _tc_p q on q.a = e.b group by p.a"
    )
    out = "select t.c0, nodes.v as c1 from _tc_t t, range({n}) r(i), _tc_nodes nodes where get_bit(t.bits, r.i::integer) = 1 and nodes.id = r.i"
    back = "c1 as c0, c0 as c1" if swap else "c0, c1"  # the transposed form turned back
    finish = ";\n".join([
        ("create or replace temp table _tc_t as select s.c0, bit_or(p.bits) as bits from _tc_seed s "
        "join _tc_nodes n on n.v = s.c1 join _tc_p p on p.a = n.id group by s.c0"),
        (f"create or replace temp table {relation_table} as select distinct * from ("
        f"select {back} from ({out}) union all select {back} from _tc_seed)"),
    ])
    cleanup = ";\n".join(f"drop table if exists {t}" for t in ("_tc_seed", "_tc_edges", "_tc_nodes", "_tc_eid", "_tc_p", "_tc_t"))
    return {"setup": setup, "size": size, "start": start, "total": total, "round": round_sql, "finish": finish, "cleanup": cleanup}
