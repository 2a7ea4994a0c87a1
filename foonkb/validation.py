"""``foonkb validate``'s steps, once for the command and :meth:`foonkb.api.KnowledgeBase.validate`:
read the tree, take the kitchen, the goal and what the cook brings, refuse an empty tree that
proves nothing, replay (:mod:`foonkb.plan.replay`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import duckdb

from foonkb.runtime.errors import FoonkbError


def replay_tree(  # type: ignore[no-untyped-def]
    tree: str | Path,
    con: duckdb.DuckDBPyConnection | None = None,
    kitchen: str | Path | None = None,
    utensils: str | Path | None = None,
    goal: str | None = None,
    bring: str | Path | None = None,
    read: tuple[Any, Any] | None = None,
):
    """``foonkb validate``'s steps, the CLI's and :meth:`KnowledgeBase.validate`'s alike: the tree
    (``read``: its steps and goal, already read, as from standard input), the kitchen of the
    knowledge base on ``con`` or of the ``kitchen`` file (and ``utensils``), ``goal`` (text) in
    place of the file's, what the cook brings added; refused when empty and the goal is not in the
    kitchen; replayed."""
    from foonkb.plan import replay as check

    if goal is not None and not isinstance(goal, str):
        raise FoonkbError(f"validate: goal: give the goal's label or a JSON object as text, not {goal!r}")
    steps, goal_obj = read if read is not None else check.read_tree(Path(tree))
    if con is not None:
        start = check.kitchen_from_database(con)
    else:
        assert kitchen is not None
        start = check.kitchen_from_file(Path(kitchen), Path(utensils) if utensils else None)
    if goal is not None:
        goal_obj = check.goal_from_text(goal, con)
    if bring is not None:
        from foonkb.adapt.analogy import brought_kitchen

        start = brought_kitchen(start, check.brought_objects(Path(bring)))
    check.check_replayable(steps, goal_obj, start, tree)
    return check.replay(steps, start, goal_obj)
