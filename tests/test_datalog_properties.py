"""Property tests: the embedded engine against plain-Python answers on random graphs."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from foonkb.datalog import Evaluator, check_program, parse_program

PROGRAM = """
.decl edge(x:number, y:number)
.decl node(n:number)
.decl path(x:number, y:number)
.decl unreached(n:number)
.decl out_degree(n:number, d:number)
node(x) :- edge(x, _).
node(y) :- edge(_, y).
path(x, y) :- edge(x, y).
path(x, z) :- path(x, y), edge(y, z).
unreached(n) :- node(n), !path(0, n).
out_degree(n, d) :- node(n), d = count : { edge(n, _) }.
"""

CHECKED = check_program(parse_program(PROGRAM))
edges = st.sets(st.tuples(st.integers(0, 7), st.integers(0, 7)), max_size=20)


def closure(pairs: set[tuple[int, int]]) -> set[tuple[int, int]]:
    result = set(pairs)
    while True:
        more = {(a, d) for a, b in result for c, d in pairs if b == c} - result
        if not more:
            return result
        result |= more


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(edges)
def test_recursion_negation_and_count_match_python(pairs):
    evaluator = Evaluator(CHECKED)
    evaluator.load_rows("edge", sorted(pairs))
    evaluator.run()
    nodes = {n for pair in pairs for n in pair}
    paths = closure(pairs)
    assert set(evaluator.rows("path")) == paths
    assert set(evaluator.rows("unreached")) == {(n,) for n in nodes if (0, n) not in paths}
    assert set(evaluator.rows("out_degree")) == {(n, sum(1 for a, _ in pairs if a == n)) for n in nodes}


SHORTEST = check_program(
    parse_program(
        """
.decl edge(x:number, y:number, w:number)
.decl dist(n:number, d:number)
.decl longest(n:number, d:number)
dist(0, 0).
dist(y, d + w) :- dist(x, d), edge(x, y, w).
dist(n, d1) <= dist(n, d2) :- d2 <= d1.
longest(0, 0).
longest(y, d + w) :- longest(x, d), edge(x, y, w), x < y.
longest(n, d1) <= longest(n, d2) :- d1 < d2.
"""
    )
)
weighted = st.sets(st.tuples(st.integers(0, 6), st.integers(0, 6), st.integers(1, 5)), max_size=18)


def relax(edges: set[tuple[int, int, int]], better, allowed=lambda x, y: True) -> set[tuple[int, int]]:
    best = {0: 0}
    for _ in range(len(edges) + 1):
        for x, y, w in edges:
            if x in best and allowed(x, y) and (y not in best or better(best[x] + w, best[y])):
                best[y] = best[x] + w
    return set(best.items())


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(weighted, st.booleans())
def test_subsumption_keeps_the_best_value_either_way(edges, recursive_query):
    """Least (``<=``) and greatest (``<``, larger wins) values, in one query or the statement loop."""
    evaluator = Evaluator(SHORTEST, recursive_query=recursive_query)
    evaluator.load_rows("edge", sorted(edges))
    evaluator.run()
    assert set(evaluator.rows("dist")) == relax(edges, lambda a, b: a < b)
    assert set(evaluator.rows("longest")) == relax(edges, lambda a, b: a > b, lambda x, y: x < y)


RANKS = check_program(
    parse_program(
        """
.decl item(x:number)
.decl rank(x:number, k:number)
rank(x, k) :- item(x), k = count : { item(y), y < x }.
"""
    )
)


@given(st.sets(st.integers(-50, 50), max_size=25))
@settings(max_examples=30, deadline=None)
def test_an_aggregate_body_may_use_a_variable_the_rule_binds(items):
    """``x`` is injected into the aggregate (Soufflé: grounded by the outer scope)."""
    evaluator = Evaluator(RANKS)
    evaluator.load_rows("item", [(x,) for x in sorted(items)])
    evaluator.run()
    assert set(evaluator.rows("rank")) == {(x, k) for k, x in enumerate(sorted(items))}


def closure_program(form: str) -> str:
    """A closure of ``edge`` in one of the three forms the bitset evaluation recognises, with a
    second base rule (a symbol-keyed ``start`` set) so that ``S`` is not ``E``."""
    recursive = {
        "left": "t(x, z) :- t(x, y), edge(y, z).",
        "right": "t(x, z) :- edge(x, y), t(y, z).",
        "doubling": "t(x, z) :- t(x, y), t(y, z).",
    }[form]
    return f"""
.decl edge(x:symbol, y:symbol)
.decl start(x:symbol, y:symbol)
.decl t(x:symbol, y:symbol)
t(x, y) :- edge(x, y).
t(x, y) :- start(x, y).
{recursive}
"""


def expected_closure(form: str, edges: set[tuple[str, str]], start: set[tuple[str, str]]) -> set[tuple[str, str]]:
    plus = closure(edges)
    seed = edges | start
    if form == "doubling":
        return closure(seed)
    if form == "left":  # S ∘ E*
        return seed | {(x, z) for x, y in seed for a, z in plus if a == y}
    return seed | {(x, z) for x, y in plus for a, z in seed if a == y}  # E* ∘ S


symbol_pairs = st.sets(st.tuples(st.sampled_from("abcdefg"), st.sampled_from("abcdefg")), max_size=18)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(["left", "right", "doubling"]), symbol_pairs, symbol_pairs, st.booleans())
def test_closures_on_bitsets_match_python_and_the_ordinary_loop(form, pairs, start, bitsets):
    import foonkb.datalog.closure as closure_module

    checked = check_program(parse_program(closure_program(form)))
    limit = closure_module.MAX_NODES
    closure_module.MAX_NODES = limit if bitsets else 0  # 0: too large for bitsets, the ordinary loop
    try:
        evaluator = Evaluator(checked)
        evaluator.load_rows("edge", sorted(pairs))
        evaluator.load_rows("start", sorted(start))
        stats = evaluator.run()
    finally:
        closure_module.MAX_NODES = limit
    assert set(evaluator.rows("t")) == expected_closure(form, pairs, start)
    if bitsets and pairs:  # the bitset rounds are counted under the relation's own name
        assert "t" in stats.rounds


def test_a_closure_with_a_constant_or_extra_literal_is_not_taken_for_one():
    from foonkb.datalog.closure import closure_form

    for body in ("t(x, y), edge(y, z), x != z", "t(x, 1), edge(1, z)", "t(x, y), edge(z, y)", "t(x, x), edge(x, z)"):
        checked = check_program(parse_program(
            ".decl edge(x:number, y:number)\n.decl t(x:number, z:number)\n"
            f"t(x, y) :- edge(x, y).\nt(x, z) :- {body}.\n"
        ))
        stratum = next(s for s in checked.strata if "t" in s.relations)
        assert closure_form(stratum, checked.column_types) is None, body
