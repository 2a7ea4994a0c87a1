"""The seed paper's Tables 1 and 2, recomputed from the data, and the same goals under foonkb's strategies.

Table 1 counts the lines of each paper-mode output file, Table 2 its units
(``../shared/docs/reference-semantics.md``). A third table puts the default family (``idfs``,
``h1``, ``h2``) beside them, with whether each tree replays from the kitchen (the independent check
of :mod:`foonkb.plan.replay`), so what the paper's trees get wrong is visible next to them. A fourth
table puts the greedy strategies against the optimal ones (:mod:`foonkb.plan.optimal`): units, success
probability and input objects, and whether the optimum is proven. A fifth puts plans with a human
helper (``with-human``, the human succeeding always) beside the lab's way to the same end, the
greedy baseline: the most reliable tree, then its least reliable steps to the human until the plan
succeeds with probability P, for P = 0.5 and 0.9.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

from foonkb.plan.exact import exact_rate
from foonkb.plan.optimal import HumanHelper
from foonkb.plan.planner import Goal, Planner, TaskTree
from foonkb.plan.replay import Kitchen
from foonkb.plan.strategies import (
    DEFAULT_STRATEGIES,
    OPTIMAL_STRATEGIES,
    PAPER_STRATEGIES,
    WITH_HUMAN,
)
from foonkb.render.answer import CANNOT_BE_MADE, IN_KITCHEN, VALID, Answer, answer_many
from foonkb.render.tables import markdown_table


def all_answers(planner: Planner, goals: Sequence[Goal], kitchen: Kitchen) -> dict[str, list[Answer]]:
    """Every goal under every strategy (paper ones first, optimal ones last); no kitchen-addition search."""
    return {
        strategy: answer_many(planner, goals, strategy, kitchen, explain=False)
        for strategy in PAPER_STRATEGIES + DEFAULT_STRATEGIES + OPTIMAL_STRATEGIES
    }


# The success thresholds of the human-helper table.
HELPER_THRESHOLDS = (Fraction(1, 2), Fraction(9, 10))


def helper_answers(
    planner: Planner, goals: Sequence[Goal], kitchen: Kitchen, thresholds: Sequence[Fraction] = HELPER_THRESHOLDS
) -> dict[Fraction, list[Answer]]:
    """Every goal under with-human (the human's rate 1), for each threshold."""
    return {
        p: answer_many(planner, goals, WITH_HUMAN, kitchen, explain=False, helper=HumanHelper(success=p))
        for p in thresholds
    }


def greedy_handover(tree: TaskTree, helper: HumanHelper) -> int | None:
    """The greedy baseline: hand the tree's least reliable steps (unrated first, then by rate, then
    unit id) to the human one by one until it succeeds with at least ``helper.success``; the number
    handed over, or None when even every step by the human falls short (or there is no tree)."""
    if not tree.steps:
        return None
    robot = [(exact_rate(step.success_rate) or Fraction(0), step.unit_id, step.motion) for step in tree.steps]
    order = sorted(robot)
    for handed in range(len(order) + 1):
        probability = Fraction(1)
        for n, (rate, _, motion) in enumerate(order):
            probability *= (helper.rate_for(motion) or Fraction(0)) if n < handed else rate
        if probability >= helper.success:
            return handed
    return None


def helper_table(answers: dict[str, list[Answer]], helped: dict[Fraction, list[Answer]], names: Sequence[str]) -> str:
    """Human steps per goal under with-human beside the greedy baseline (on the most reliable tree)."""
    reliable = answers["most-reliable"]
    heads, columns = [], []
    for p, column in helped.items():
        heads += [f"P={float(p):g} with-human", f"P={float(p):g} greedy", f"P={float(p):g} success"]
        columns.append((p, column))
    rows = []
    for i, name in enumerate(names):
        row: list[object] = [name]
        for p, column in columns:
            answer = column[i]
            if answer.status != VALID:
                row += [_verdict_helper(answer), None, None]
                continue
            greedy = greedy_handover(reliable[i].tree, HumanHelper(success=p))
            row += [answer.tree.human_steps, greedy if greedy is not None else "not met", f"{answer.tree.success_probability:.3g}"]
        rows.append(row)
    return markdown_table(["goal"] + heads, rows)


def _verdict_helper(answer: Answer) -> str:
    return {IN_KITCHEN: "in kitchen", CANNOT_BE_MADE: "cannot be made"}.get(answer.status, answer.status)


# Each greedy strategy beside the objective it approximates: (greedy, optimal, measure).
GREEDY_AGAINST_OPTIMAL = (
    ("idfs", "fewest-units", "units"),
    ("h1", "most-reliable", "success probability"),
    ("h2", "fewest-inputs", "input objects"),
)


def measure(answer: Answer, what: str) -> float | int | None:
    """A tree's units, success probability or input objects; None when there is no tree."""
    tree = answer.tree
    if not tree.steps:
        return None
    if what == "units":
        return len(tree.steps)
    if what == "success probability":
        return tree.success_probability
    return tree.total_inputs


def _cell(value: float | None) -> str | int | None:
    return f"{value:.3g}" if isinstance(value, float) else value


def _proven(answers: dict[str, list[Answer]], index: int) -> str:
    """yes, no, or why there is no optimum (the goal cannot be made, or is in the kitchen)."""
    optima = [answers[s][index].tree.optimum for s in OPTIMAL_STRATEGIES]
    if all(o is None for o in optima):
        return _verdict(answers[OPTIMAL_STRATEGIES[0]][index])
    return "yes" if all(o is None or (o.found and o.proven) for o in optima) else "no"


def greedy_against_optimal(answers: dict[str, list[Answer]], names: Sequence[str]) -> str:
    """Each goal's greedy trees against the optimal ones, as Markdown."""
    heads = [f"{name} {what}" for greedy, best, what in GREEDY_AGAINST_OPTIMAL for name in (greedy, best)]
    rows = [
        [name]
        + [_cell(measure(answers[s][i], what)) for greedy, best, what in GREEDY_AGAINST_OPTIMAL for s in (greedy, best)]
        + [_proven(answers, i)]
        for i, name in enumerate(names)
    ]
    return markdown_table(["goal"] + heads + ["optimum proven"], rows)


def _verdict(answer: Answer) -> str:
    """yes; no (wrong order): another order of the same steps replays; no (no order): none does."""
    if answer.status in (VALID, IN_KITCHEN, CANNOT_BE_MADE):
        return {VALID: "yes", IN_KITCHEN: "in kitchen", CANNOT_BE_MADE: "cannot be made"}[answer.status]
    assert answer.replay is not None
    return "no (wrong order)" if answer.replay.any_order and answer.replay.goal_reached else "no (no order)"


TABLE_COLUMNS = ["goal", "object_id", "strategy", "units", "lines", "replays", "success_probability"]


def paper_table_rows(planner: Planner, goals: Sequence[Goal], kitchen: Kitchen) -> list[tuple[object, ...]]:
    """The figures of Tables 1 and 2 and of foonkb's strategies beside them, one row per goal and
    strategy (:data:`TABLE_COLUMNS`; ``paper-table --format csv|json``): units and lines are null
    where the strategy gives no tree, ``replays`` as the tables say it."""
    rows = []
    for strategy in PAPER_STRATEGIES + DEFAULT_STRATEGIES:
        for goal, answer in zip(goals, answer_many(planner, goals, strategy, kitchen, explain=False)):
            tree = answer.tree
            made = bool(tree.steps)
            rows.append((
                goal.label, goal.object_id, strategy, len(tree.steps) if made else None, tree.lines if made else None,
                _verdict(answer), tree.success_probability if made else None,
            ))
    return rows


def paper_tables(planner: Planner, goals: Sequence[Goal], kitchen: Kitchen) -> str:
    """Tables 1 and 2, then the comparisons, as Markdown."""
    answers = all_answers(planner, goals, kitchen)
    helped = helper_answers(planner, goals, kitchen)
    names = [goal.label for goal in goals]
    paper = [answers[s] for s in PAPER_STRATEGIES]
    ours = [answers[s] for s in DEFAULT_STRATEGIES]
    heads = ["IDFS", "H1", "H2"]
    table1 = markdown_table(
        ["goal"] + [f"{h} lines" for h in heads],
        [[name] + [column[i].tree.lines for column in paper] for i, name in enumerate(names)],
    )
    table2 = markdown_table(
        ["goal"] + [f"{h} units" for h in heads] + [f"{h} replays" for h in heads],
        [
            [name] + [len(column[i].tree.steps) for column in paper] + [_verdict(column[i]) for column in paper]
            for i, name in enumerate(names)
        ],
    )
    table3 = markdown_table(
        ["goal"] + [f"{s} {what}" for s in DEFAULT_STRATEGIES for what in ("units", "lines", "replays")],
        [
            [name]
            + [
                value
                for column in ours
                for value in (
                    len(column[i].tree.steps) if column[i].tree.steps else None,
                    column[i].tree.lines if column[i].tree.steps else None,
                    _verdict(column[i]),
                )
            ]
            for i, name in enumerate(names)
        ],
    )
    failing = {s: sum(a.status not in (VALID, IN_KITCHEN) for a in answers[s]) for s in PAPER_STRATEGIES}
    summary = ", ".join(f"{s} {n}" for s, n in failing.items())
    legend = (
        "replays: yes, or no (wrong order: another order of the same units would replay), "
        "or no (no order: the units feed each other in a cycle or need what none makes)\n"
    )
    return (
        "Table 1: lines of the output file (paper-idfs, paper-h1, paper-h2)\n\n"
        + table1
        + "\nTable 2: functional units, and whether the tree replays from the kitchen\n\n"
        + table2
        + "\n" + legend
        + f"\nPaper-mode trees of these {len(goals)} goals that do not replay: {summary}.\n"
        + "\nfoonkb's strategies (only units whose inputs are shallower than what they make)\n\n"
        + table3
        + "\nGreedy against optimal: each greedy strategy beside the objective it approximates "
        "(fewest-units, most-reliable, fewest-inputs: the provably best tree, by clingo)\n\n"
        + greedy_against_optimal(answers, names)
        + "\nWith a human helper: the fewest steps a human (succeeding always) must take over so that the "
        "plan succeeds with probability P (with-human: tree and helper chosen together, proven by clingo), "
        "beside the greedy baseline (the most reliable tree, then its least reliable steps to the human "
        "until P is met), and with-human's success\n\n"
        + helper_table(answers, helped, names)
    )
