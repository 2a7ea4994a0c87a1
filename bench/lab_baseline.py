"""The lab's merge rule, re-implemented from its description, as the consolidate bench's baseline.

Sakib and Sun (ICRA 2024; ``sadman3/consolidating-task-trees``) merge a recipe's candidate trees
into a small FOON and retrieve one tree from it:

1. **Merge** (their ``graph_merger/merge.py``): every unit of candidates 1, 2, ... in order is kept
   when it has ``input_nodes``, ``motion_node`` and ``output_nodes`` and its state change is in
   ``physical_state_transitions.json``: for each input that is not a utensil, its first state,
   then the first state of the output of the same label; when both exist and differ, they must be
   two consecutive states of some sequence (any food). A unit that cannot be read so is dropped.
   A unit already kept (the same motion, inputs and outputs) is kept once.
2. **Retrieve** (their ``graph_search/retrieve_task_tree.py``, ``search_one_path``): from the
   goal, breadth first, each object's *first* producer in the merged network (bare objects,
   without states, ingredients or container, have none); a utensil holding one ingredient beside
   that ingredient in it is not searched; the units taken, reversed, are the tree.

Their goal is written into the script by hand; here it is the dish (what the last unit makes,
bare objects aside) of the first candidate, in order, whose dish the merged network makes. An
object is its label, its set of states, its ingredients and its container (their ``Object`` class
is not published). Written here from that description alone; no code of theirs is copied.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

Unit = dict[str, Any]
Key = tuple[str, frozenset[str], tuple[str, ...], str | None]


def key(obj: dict[str, Any]) -> Key:
    """An object's identity: label, states (a set), ingredients (sorted), container."""
    return (obj["label"], frozenset(obj.get("states") or ()), tuple(sorted(obj.get("ingredients") or ())), obj.get("container"))


def _bare(k: Key) -> bool:
    return not k[1] and not k[2] and k[3] is None


def consecutive_pairs(sequences: Sequence[Sequence[str]]) -> set[tuple[str, str]]:
    """Every (state, next state) of the lab's transition model."""
    return {(s[i], s[i + 1]) for s in sequences for i in range(len(s) - 1)}


def transition_ok(unit: Unit, pairs: set[tuple[str, str]], utensils: set[str]) -> bool:
    """The lab's test of a unit's state change (each non-utensil input's first state, then its
    output's of the same label); a unit it cannot read is not ok."""
    try:
        change: dict[str, list[str]] = {}
        for node in unit["input_nodes"]:
            change[node["label"]] = []
            if node["label"] not in utensils and node["states"]:
                change[node["label"]].append(node["states"][0])
        for node in unit["output_nodes"]:
            if node["label"] in change and node["states"]:
                change[node["label"]].append(node["states"][0])
        return all(len(s) < 2 or s[0] == s[1] or (s[0], s[1]) in pairs for s in change.values())
    except (KeyError, TypeError, IndexError, AttributeError):
        return False


def merge(candidates: Sequence[Any], pairs: set[tuple[str, str]], utensils: set[str]) -> list[Unit]:
    """The merged network: the candidates' units the lab keeps, in order, each once."""
    kept: list[Unit] = []
    seen = set()
    for tree in candidates:
        for unit in tree if isinstance(tree, list) else ():
            if not isinstance(unit, dict) or not {"input_nodes", "motion_node", "output_nodes"} <= unit.keys():
                continue
            if not transition_ok(unit, pairs, utensils):
                continue
            signature = (unit["motion_node"], frozenset(map(key, unit["input_nodes"])), frozenset(map(key, unit["output_nodes"])))
            if signature not in seen:
                seen.add(signature)
                kept.append(unit)
    return kept


def dish(tree: Any) -> dict[str, Any] | None:
    """What a tree's last unit makes, bare objects aside (None: nothing)."""
    try:
        return next(o for o in tree[-1]["output_nodes"] if not _bare(key(o)))
    except (KeyError, TypeError, IndexError, AttributeError, StopIteration):
        return None


def retrieve(network: Sequence[Unit], goal: Key, utensils: set[str]) -> list[Unit]:
    """``search_one_path``: each object's first producer, breadth first from the goal, reversed."""
    producers: dict[Key, list[int]] = {}
    for index, unit in enumerate(network):
        for obj in unit["output_nodes"]:
            k = key(obj)
            if not _bare(k):
                producers.setdefault(k, []).append(index)
    taken: list[int] = []
    queue, searched = [goal], set()
    while queue:
        item = queue.pop(0)
        if item in searched:
            continue
        searched.add(item)
        if item not in producers or producers[item][0] in taken:
            continue
        best = producers[item][0]
        taken.append(best)
        inputs = network[best]["input_nodes"]
        for node in inputs:
            k = key(node)
            held_beside = node["label"] in utensils and len(k[2]) == 1 and any(
                o["label"] == k[2][0] and o.get("container") == node["label"] for o in inputs)
            if k not in queue and not held_beside:
                queue.append(k)
    return [network[i] for i in reversed(taken)]


def _plain(obj: dict[str, Any]) -> dict[str, Any]:
    """An object as FOON JSON writes it: its four fields alone (a field FOON does not have is left out)."""
    return {"label": obj["label"], "states": list(obj.get("states") or ()),
            "ingredients": list(obj.get("ingredients") or ()), "container": obj.get("container")}


def baseline(candidates: Sequence[Any], sequences: Sequence[Sequence[str]], utensils: set[str]) -> list[Unit]:
    """The lab's tree for one recipe's candidates (parsed JSON, in order); [] when none is found."""
    network = merge(candidates, consecutive_pairs(sequences), utensils)
    made = {key(o) for unit in network for o in unit["output_nodes"]}
    for tree in candidates:
        goal = dish(tree)
        if goal is not None and key(goal) in made:
            return [{"input_nodes": [_plain(o) for o in u["input_nodes"]], "motion_node": u["motion_node"],
                     "output_nodes": [_plain(o) for o in u["output_nodes"]]} for u in retrieve(network, key(goal), utensils)]
    return []


def read_files(paths: Sequence[Path]) -> list[Any]:
    """The candidate files as parsed JSON; a file that is not JSON is an empty tree, as it would be to the lab."""
    trees = []
    for path in paths:
        try:
            trees.append(json.loads(Path(path).read_text(encoding="utf-8")))
        except ValueError:
            trees.append([])
    return trees


def as_replayable(tree: Sequence[Unit], listed: Sequence[str]) -> dict[str, Any]:
    """A plain tree (a list of units) in the form the bench's independent replay reads: its steps,
    its goal (the dish), the recipe's ingredients, and what the cook brings, as ``check`` allows
    (``brought`` in ``rules/check.dl``): every single food (no ingredients) a step takes in whose
    label the recipe lists, in whatever state and container the step takes it."""
    brought: list[dict[str, Any]] = []
    for unit in tree:
        for obj in unit["input_nodes"]:
            if not obj.get("ingredients") and obj["label"] in listed and obj not in brought:
                brought.append(obj)
    steps = [{"step": n, **unit} for n, unit in enumerate(tree, start=1)]
    return {"steps": steps, "goal": dish(tree) if tree else None, "brought": brought,
            "ingredients": [{"object": label} for label in listed]}
