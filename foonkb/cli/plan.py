"""plan, pddl and validate: a task tree for a goal, its planning problem, a tree replayed."""

from __future__ import annotations

import sys
from fractions import Fraction
from pathlib import Path

import click

from foonkb.cli.common import (
    DB_OPTION,
    Level,
    Probability,
    open_kb,
    open_knowledge_base,
    reports_errors,
    time_limit_option,
    write_or_print,
)
from foonkb.plan.strategies import (
    DEFAULT_TIME_LIMIT,
    LEVELS,
    PDDL,
    PDDL_COSTS,
    STRATEGIES,
    TREE_STRATEGIES,
    WITH_HUMAN,
)
from foonkb.render.outputs import OutputFolder, goal_file_names
from foonkb.render.plan_folder import (
    PLAN_FORMATS,
    answer_bytes,
    should_replay_but_does_not,
    strategy_helpers,
)
from foonkb.runtime.errors import FoonkbError


@click.command()
@click.argument("goal", required=False)
@DB_OPTION
@click.option(
    "-s",
    "--strategy",
    "strategies",
    multiple=True,
    type=click.Choice(STRATEGIES),
    help="idfs (default): the shallowest tree; h1: highest motion success rate; h2: fewest inputs; "
    "fewest-units, most-reliable, fewest-inputs: the provably best tree under that objective (clingo); "
    "with-human: the fewest steps for a human helper such that the plan succeeds with probability "
    "at least --success (clingo, tree and helper chosen together); "
    "paper-*: the seed paper's searches exactly (trees may not replay); "
    "pddl: the fewest units, by Fast Downward on the goal's PDDL problem (the planning extra), "
    "pddl-costs (or pddl --costs): the most reliable, with costs from -log(success rate). Repeat with --all.",
)
@click.option("--costs", is_flag=True, help="With -s pddl: plan with action costs (the same as -s pddl-costs).")
@click.option(
    "--success", "success", metavar="P", type=Probability("the success threshold (--success)", zero=False),
    help="with-human: the probability the whole plan must succeed with, 0 < P <= 1 (default 0.5); "
    "a plan whose success is exactly P meets it.",
)
@click.option(
    "--human-rate", "human_rate", metavar="H", type=Probability("the human's rate (--human-rate)", zero=True),
    help="with-human, most-reliable --human-steps: the human's success rate at every motion, 0..1 (default 1).",
)
@click.option(
    "--human-motions", type=click.Path(dir_okay=False),
    help="The human's success rate per motion, in motion.txt's format (motions it leaves out: --human-rate; 0: not the human's).",
)
@click.option(
    "--human-steps", type=click.IntRange(0), metavar="N",
    help="most-reliable: the most reliable plan with at most N steps by a human helper.",
)
@click.option(
    "-f", "--format", "output_format", type=click.Choice(list(PLAN_FORMATS)), default="foon", show_default=True,
    help="foon: the paper's output file format; json: steps, status and explanation; dot: Graphviz; "
    "svg, png: drawn by Graphviz's dot program; html: an interactive page that needs no network "
    "(with --all: one page per goal with every strategy, and index.html).",
)
@click.option(
    "-o", "--output", type=click.Path(),
    help="Write to this file ('-': standard output, the default; with --all: this folder, default plans/).",
)
@click.option(
    "--all", "all_goals", is_flag=True,
    help="Plan every goal of the goals file, one file per goal and strategy (html: per goal); a line "
    "per goal and strategy on standard error.",
)
@click.option("-q", "--quiet", is_flag=True, help="With --all: no line per goal, only problems and the count of files.")
@click.option(
    "--level", type=Level(), default="3", show_default=True,
    help="FOON's level of detail GOAL is matched at: 3 the whole object; 2 its label and states; 1 its "
    "label. Below 3 the best matching object is planned (the kitchen's or a reachable one, the shallowest).",
)
@time_limit_option(
    "Optimal strategies: seconds per goal; past it, the best tree found is written, labelled "
    "'best found, not proven optimal', with the solver's bound (pddl: none is written).",
    DEFAULT_TIME_LIMIT,
)
@reports_errors
def plan(
    goal: str | None,
    db_path: str,
    strategies: tuple[str, ...],
    costs: bool,
    quiet: bool,
    output_format: str,
    output: str | None,
    all_goals: bool,
    level: int,
    time_limit: float,
    success: Fraction | None,
    human_rate: Fraction | None,
    human_motions: str | None,
    human_steps: int | None,
) -> None:
    """Plan a task tree for GOAL from the kitchen: can the robot make it, and how?

    GOAL is a label from the goals file (or of a unique object in the FOON), an object id (841), or
    a JSON object such as '{"label": "ice", "states": ["crushed", "frozen"], "container": "drinking
    glass"}'. The
    tree is written in an order a robot can follow and is replayed from the kitchen before it is
    called valid. The optimal strategies say whether the tree is proven optimal. A goal the
    kitchen cannot reach gets no tree: the answer lists the blocked objects and the fewest kitchen
    additions that would make it. With a human helper (with-human, or most-reliable and
    --human-steps), each step is marked robot or human. Needs 'foonkb derive' to have run on the
    database. Exit status: 0 when a tree (or nothing, for a goal already in the kitchen) was
    written, 1 when the goal cannot be made, no tree was found within the time limit, a tree of a
    strategy other than paper-* does not replay, or no plan meets --success whoever does each
    step (with-human writes the most reliable plan then); the last two are written all the same,
    for inspection. With --all: 0 when every tree a strategy gave is written, 1 when one of a
    strategy other than paper-* does not replay or a goal has no plan within --success or
    --human-steps; a goal that cannot be made is reported, with what to add, and is no failure.
    """
    from foonkb.render.answer import (
        BELOW_THRESHOLD,
        CANNOT_BE_MADE,
        NO_PLAN,
        NOT_FOUND_IN_TIME,
    )

    if all_goals == (goal is not None):
        raise click.UsageError("give either a GOAL or --all")
    if quiet and not all_goals:
        raise click.UsageError("--quiet is for --all (one goal prints one line)")
    if all_goals and level != 3:
        raise click.UsageError("--level matches one GOAL; --all plans the goals file's objects as they are")
    if not all_goals and len(strategies) > 1:
        raise click.UsageError("give one --strategy for one goal (several only with --all)")
    if costs:
        if PDDL not in strategies:
            raise click.UsageError("--costs is for -s pddl")
        strategies = tuple(PDDL_COSTS if s == PDDL else s for s in strategies)
    chosen = strategies or (("idfs",) if not all_goals else TREE_STRATEGIES)
    helpers = _helpers(chosen, success, human_rate, human_motions, human_steps)
    if not all_goals and output not in (None, "-") and Path(output).is_dir():  # before any planning
        raise click.UsageError(f"-o {output} is a folder: give a file name for one goal's tree (folders are for --all)")
    if not all_goals and output not in (None, "-"):
        from foonkb.render.outputs import refuse_missing_parent

        refuse_missing_parent(Path(output), Path(output), "-o")  # before any planning too
    options = {name: value for name, value in (("success", success), ("human_rate", human_rate),
               ("human_motions", human_motions), ("human_steps", human_steps)) if value is not None}
    kb = open_knowledge_base(db_path)
    if not all_goals:
        assert goal is not None
        found = kb.goal(goal, level)
        if level != 3:
            click.echo(f"goal at level {level} ({LEVELS[level]}): {found.obj.describe()} (object {found.object_id})", err=True)
        answer = kb.plan(found, chosen[0], time_limit, **(options if chosen[0] in helpers else {}))
        click.echo(answer.summary(), err=True)
        if answer.status in (NOT_FOUND_IN_TIME, NO_PLAN):
            sys.exit(1)
        if answer.status == CANNOT_BE_MADE and output_format != "json":
            click.echo("\n".join(answer.explanation_lines()))
            sys.exit(1)
        if output_format in ("png", "html") and output in (None, "-") and sys.stdout.isatty():
            raise click.UsageError(f"a {output_format.upper()} file is not for the terminal: give -o FILE.{output_format}")
        write_or_print(output, answer_bytes(answer, output_format), [db_path])
        if answer.status in (CANNOT_BE_MADE, BELOW_THRESHOLD) or should_replay_but_does_not(answer):
            sys.exit(1)
        return
    if output == "-":
        raise click.UsageError("plan --all writes a folder of files: give -o FOLDER, not standard output")
    folder = Path(output or "plans")

    def said(answer) -> None:  # type: ignore[no-untyped-def]
        if not quiet:
            click.echo(answer.summary(), err=True)
            if answer.status == CANNOT_BE_MADE and output_format != "json":
                for line in answer.additions_lines():
                    click.echo(f"    {line}", err=True)

    written = kb.write_plans(folder, chosen, output_format, time_limit, on_answer=said, **options)
    failures, short = written.failures, written.short
    click.echo(f"wrote {written.written} file(s) to {folder}/", err=True)
    if failures:
        click.echo(f"foonkb: {failures} tree(s) of strategies whose trees must replay do not (see above)", err=True)
    if short:
        click.echo(f"foonkb: {short} goal(s) have no plan within --success or --human-steps (see above)", err=True)
    if failures or short:
        sys.exit(1)


def _helpers(
    strategies: tuple[str, ...],
    success: Fraction | None,
    human_rate: Fraction | None,
    human_motions: str | None,
    human_steps: int | None,
) -> dict:  # type: ignore[type-arg]
    """The human helper of each strategy that plans with one (with-human; most-reliable with
    --human-steps), from the options; an option no chosen strategy uses is an error."""
    if success is not None and WITH_HUMAN not in strategies:
        raise click.UsageError(f"--success is for -s {WITH_HUMAN}")
    if human_steps is not None and "most-reliable" not in strategies:
        raise click.UsageError("--human-steps is for -s most-reliable")
    uses = WITH_HUMAN in strategies or human_steps is not None
    if (human_rate is not None or human_motions is not None) and not uses:
        raise click.UsageError(f"--human-rate and --human-motions are for -s {WITH_HUMAN} or -s most-reliable --human-steps N")
    return strategy_helpers(strategies, success, human_rate, human_motions, human_steps)


@click.command()
@click.argument("goal", required=False)
@DB_OPTION
@click.option("-o", "--output", type=click.Path(file_okay=False), help="Write domain.pddl and problem.pddl into this folder (default pddl/).")
@click.option("--all", "all_goals", is_flag=True, help="Every goal of the goals file: one folder per goal inside the output folder.")
@click.option(
    "--costs", is_flag=True,
    help="Action costs from the success rates: round(1000 * -ln(rate)), so a cheapest plan is a most reliable one.",
)
@reports_errors
def pddl(goal: str | None, db_path: str, output: str | None, all_goals: bool, costs: bool) -> None:
    """Write GOAL's planning problem as PDDL, for Fast Downward or any other PDDL planner.

    domain.pddl has one action per functional unit of the goal's backward closure (preconditions:
    the objects it requires; effects: the objects it makes; nothing is deleted) and a constant per
    object; problem.pddl has the kitchen as the initial state and the goal object as the goal.
    Comments name every unit and object. GOAL is given as plan takes it. Needs 'foonkb derive'.
    """
    from foonkb.plan import pddl as pddl_problems

    if all_goals == (goal is not None):
        raise click.UsageError("give either a GOAL or --all")
    if output == "-":
        raise click.UsageError("pddl writes domain.pddl and problem.pddl to a folder: give -o FOLDER, not standard output")
    kb = open_knowledge_base(db_path)
    planner = kb.planner
    folder = Path(output or "pddl")
    if all_goals:
        goals = planner.goals()
    else:
        assert goal is not None
        goals = [kb.goal(goal)]
    if not goals:
        raise FoonkbError(f"{db_path}: the knowledge base has no goals (load a goals file with --goals)")
    names = goal_file_names(goals)
    with OutputFolder(folder, inputs=[db_path]) as out:
        for found in goals:
            problem = pddl_problems.goal_problem(planner.con, found, costs)
            where = out.staging / names[found.object_id] if all_goals else out.staging
            where.mkdir(exist_ok=True)
            problem.write(where)
            click.echo(
                f"{found.obj.describe()} (object {found.object_id}): {len(problem.actions)} action(s), "
                f"{len(problem.initial)} kitchen object(s) in the initial state", err=True,
            )
    click.echo(f"wrote {folder}/" + ("" if not all_goals else f" ({len(goals)} goal folders)"), err=True)


@click.command()
@click.argument("tree", type=click.Path(dir_okay=False))
@click.option("--db", "db_path", type=click.Path(dir_okay=False), help="Take the kitchen and utensils from this knowledge base.")
@click.option("--kitchen", type=click.Path(dir_okay=False), help="Take the kitchen from this JSON file instead.")
@click.option("--utensils", type=click.Path(dir_okay=False), help="Utensil labels (default: utensils.txt beside --kitchen).")
@click.option("--goal", help="The goal to check for at the end: a JSON object, or (with --db) a goal label.")
@click.option(
    "--bring", type=click.Path(dir_okay=False),
    help="Objects the cook brings, added to the kitchen: 'foonkb adapt -f json' output (its \"brought\") "
    "or a JSON list of objects.",
)
@click.option(
    "-f", "--format", "output_format", type=click.Choice(["text", "json"]), default="text", show_default=True,
    help="text: the replay told for people; json: steps, replays, failure (step, motion, line, lacking), goal reached.",
)
@reports_errors
def validate(
    tree: str,
    db_path: str | None,
    kitchen: str | None,
    utensils: str | None,
    goal: str | None,
    bring: str | None,
    output_format: str,
) -> None:
    """Replay the task tree TREE from the kitchen, step by step.

    TREE is FOON text (the paper's output format) or JSON (as 'foonkb plan --format json' writes
    it, or a JSON subgraph); '-' reads it from standard input. Reports the first step that needs an object neither the kitchen nor
    an earlier step provides, or that every step runs and the goal is reached. This check shares
    no code with the planner beyond the parser. Exit status 0: the tree replays; 1: it does not.
    """
    from foonkb.plan import replay as check

    if (db_path is None) == (kitchen is None):
        raise click.UsageError("give either --db or --kitchen")
    from foonkb.api import replay_tree

    read = _read_tree_from_stdin() if tree == "-" else None
    if db_path is not None:
        result = open_knowledge_base(db_path).validate(tree, goal, bring) if read is None else \
            replay_tree(tree, open_kb(db_path), goal=goal, bring=bring, read=read)
    else:
        result = replay_tree(tree, kitchen=kitchen, utensils=utensils, goal=goal, bring=bring, read=read)
    if output_format == "json":
        import json

        click.echo(json.dumps(check.report_json(result, tree), indent=2, ensure_ascii=False))
    else:
        for line in check.report(result, tree):
            click.echo(line)
    sys.exit(0 if result.ok else 1)


def _read_tree_from_stdin():  # type: ignore[no-untyped-def]
    """validate -: the tree from standard input (JSON when it opens with a brace, else FOON text),
    its errors placed at ``-:LINE``."""
    import tempfile

    from foonkb.plan import replay as check
    from foonkb.runtime.errors import InputError

    text = sys.stdin.read()
    suffix = ".json" if text.lstrip().startswith(("{", "[")) else ".txt"
    with tempfile.TemporaryDirectory(prefix="foonkb-stdin-") as folder:
        path = Path(folder) / f"stdin{suffix}"
        path.write_text(text, encoding="utf-8")
        try:
            return check.read_tree(path)
        except InputError as error:
            raise InputError("-", error.line, error.message) from None
