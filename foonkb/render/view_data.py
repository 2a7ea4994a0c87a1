"""What a view draws, as data: the kinds of node (:data:`KINDS`, :data:`STEP_KINDS`), a tree's
steps (:class:`ViewStep`) and the graph of a tree or of an object's neighbourhood
(:func:`tree_data`, :func:`neighbourhood_data`), which the HTML page (:mod:`foonkb.render.view`)
and the static drawing (:mod:`foonkb.render.view_dot`) both read, with the legend of the kinds they
use (:func:`legend_rows`)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from foonkb.foon.model import FoonObject, TreeStep
from foonkb.plan.replay import Kitchen, required_inputs

# The kinds of object node, in the legend's order: (kind, legend text).
KINDS = (
    ("goal", "goal"),
    ("kitchen", "kitchen item"),
    ("utensil", "utensil"),
    ("brought", "brought by the cook"),
    ("intermediate", "made by a step"),
    ("lacking", "needed, but not available"),
    ("focus", "the object asked about"),
    ("other", "other object"),
)
STEP_KINDS = (
    ("robot", "step (the robot's)"),
    ("human", "step (the human helper's)"),
    ("adapted", "step adapted from the dish's tree"),
    ("added", "step added for an ingredient"),
)
LABEL_LIMIT = 40  # characters of an object's label on its node; the full object is on hover


@dataclass(frozen=True)
class ViewStep(TreeStep):
    """One step as a page draws it (a :class:`TreeStep`; ``unit_id``: the FOON unit it is, or was
    adapted from), with what the page shows of a plan's step or an adapted one."""

    success_rate: float | None = None  # of whoever does it
    by: str | None = None  # "robot" or "human", where planned with a human helper
    change: str | None = None  # adapt: "unchanged", "adapted" or "added"
    changes: tuple[str, ...] = ()  # adapt: what was changed


def _short(obj: FoonObject, container: bool = False) -> str:
    """A node's label: the object's label and states, its first ingredients (``{feta, olive,
    +8}``) and, with ``container``, where it is (``in frying pan``), cut to :data:`LABEL_LIMIT`
    characters."""
    text = obj.label if not obj.states else f"{obj.label} ({', '.join(obj.states)})"
    where = f" in {obj.container}" if container and obj.container else ""
    limit = LABEL_LIMIT
    if len(text) > limit:
        return text[: max(limit - 1, 1)] + "…" + where
    if obj.ingredients:
        shown: list[str] = []
        for number, name in enumerate(obj.ingredients):
            rest = len(obj.ingredients) - number - 1
            tail = f", +{rest}}}" if rest else "}"
            if len(text) + len(" {" + ", ".join(shown + [name])) + len(tail) > limit and shown:
                shown.append(f"+{len(obj.ingredients) - number}")
                break
            shown.append(name)
        text += " {" + ", ".join(shown) + "}"
    return (text if len(text) <= limit else text[: max(limit - 1, 1)] + "…") + where


def _object_entry(node_id: str, obj: FoonObject, kind: str) -> dict[str, object]:
    return {
        "id": node_id,
        "node": "object",
        "kind": kind,
        "short": _short(obj),
        "text": obj.describe(),
        "label": obj.label,
        "states": list(obj.states),
        "ingredients": list(obj.ingredients),
        "container": obj.container,
        "made_by": [],
        "used_by": [],
    }


def tree_data(
    steps: Sequence[ViewStep],
    goal: FoonObject | None,
    kitchen: Kitchen | None,
    brought: Iterable[FoonObject] = (),
) -> dict[str, object]:
    """The page's data: objects, steps and edges, each object's kind, each step's depth (1 + the
    deepest step making one of its inputs) and the replay's needed and made objects per step.
    Without ``kitchen`` an object no step makes counts as a kitchen item."""
    brought_keys = {obj.key for obj in brought}
    utensils = kitchen.utensils if kitchen is not None else frozenset()
    made_keys = {obj.key for step in steps for obj in step.outputs}
    needed_keys = {obj.key for step in steps for obj in required_inputs(step.inputs, utensils)}
    ids: dict[object, str] = {}
    objects: list[dict[str, object]] = []

    def kind_of(obj: FoonObject) -> str:
        if goal is not None and obj.key == goal.key:
            return "goal"
        if obj.label in utensils and not obj.ingredients:
            return "utensil"
        if kitchen is not None and obj.key in kitchen.keys:
            return "kitchen"
        if obj.key in brought_keys:
            return "brought"
        if obj.key in made_keys:
            return "intermediate"
        if obj.label in utensils and obj.key not in needed_keys:
            return "utensil"  # a utensil holding an ingredient of the same step: the replay does not need it
        return "kitchen" if kitchen is None else "lacking"

    def node(obj: FoonObject) -> dict[str, object]:
        if obj.key not in ids:
            ids[obj.key] = f"o{len(ids) + 1}"
            objects.append(_object_entry(ids[obj.key], obj, kind_of(obj)))
        return objects[int(ids[obj.key][1:]) - 1]

    depth_of_object: dict[object, int] = {}
    step_entries: list[dict[str, object]] = []
    edges: list[dict[str, object]] = []
    for number, step in enumerate(steps, start=1):
        step_id = f"s{number}"
        depth = 1 + max((depth_of_object.get(obj.key, 0) for obj in step.inputs), default=0)
        needed = required_inputs(step.inputs, utensils)
        entry: dict[str, object] = {
            "id": step_id,
            "node": "step",
            "number": number,
            "motion": step.motion,
            "unit_id": step.unit_id,
            "success_rate": step.success_rate,
            "by": step.by,
            "change": step.change,
            "changes": list(step.changes),
            "depth": depth,
            "inputs": [],
            "outputs": [],
            "needs": [],
            "makes": [],
        }
        for obj in step.inputs:
            o = node(obj)
            entry["inputs"].append(o["id"])  # type: ignore[attr-defined]
            o["used_by"].append(number)  # type: ignore[attr-defined]
            edges.append({"source": o["id"], "target": step_id, "utensil": o["kind"] == "utensil"})
        entry["needs"] = [ids[obj.key] for obj in needed]
        for obj in step.outputs:
            o = node(obj)
            entry["outputs"].append(o["id"])  # type: ignore[attr-defined]
            o["made_by"].append(number)  # type: ignore[attr-defined]
            edges.append({"source": step_id, "target": o["id"], "utensil": False})
            if not obj.is_bare_tool:
                entry["makes"].append(o["id"])  # type: ignore[attr-defined]
                depth_of_object.setdefault(obj.key, depth)
        step_entries.append(entry)
    # Two objects that would read the same are named with their containers, and where that is not
    # enough, in full.
    keyed = {obj.key: obj for step in steps for obj in (*step.inputs, *step.outputs)}
    for name in (lambda obj: _short(obj, container=True), FoonObject.describe):
        by_short: dict[str, list[object]] = {}
        for key, node_id in ids.items():
            by_short.setdefault(str(objects[int(node_id[1:]) - 1]["short"]), []).append(key)
        for same in by_short.values():
            if len(same) > 1:
                for key in same:
                    objects[int(ids[key][1:]) - 1]["short"] = name(keyed[key])
    start = [o["id"] for o in objects if o["kind"] in ("kitchen", "utensil", "brought")]
    return {
        "objects": objects,
        "steps": step_entries,
        "edges": edges,
        "goal": ids.get(goal.key) if goal is not None else None,
        "start": start,
        "replay": True,
    }


# tree_data's kinds as a neighbourhood names them: the object asked about, and objects that are
# neither the kitchen's nor utensils (made, or needed and not made: no tree runs here).
NEIGHBOURHOOD_KINDS = {"goal": "focus", "intermediate": "other", "lacking": "other", "brought": "other"}


def neighbourhood_data(
    focus: FoonObject, units: Sequence[ViewStep], kitchen: Kitchen | None
) -> dict[str, object]:
    """The data of :func:`neighbourhood_page`: the units as steps (numbered in the order given,
    not an execution order, so no replay), the object asked about marked."""
    data = tree_data(units, focus, kitchen)
    for o in data["objects"]:  # type: ignore[attr-defined]
        o["kind"] = NEIGHBOURHOOD_KINDS.get(o["kind"], o["kind"])
    data["start"] = []
    data["replay"] = False
    return data


def legend_rows(data: dict[str, object]) -> list[tuple[str, bool, str]]:
    """The kinds a view's data uses, in the legend's order: (kind, a kind of step?, text). The
    page's legend (view.js) and the drawing's are both these rows."""
    objects: list[dict] = data["objects"]  # type: ignore[assignment,type-arg]
    steps: list[dict] = data["steps"]  # type: ignore[assignment,type-arg]
    used_objects = {o["kind"] for o in objects}
    used_steps = {s["by"] or "robot" for s in steps} | {s["change"] for s in steps if s["change"] in ("adapted", "added")}
    rows = [(kind, False, text) for kind, text in KINDS if kind in used_objects]
    return rows + [(kind, True, text) for kind, text in STEP_KINDS if kind in used_steps]
