"""One step type: the planner's Step, adapt's AdaptedStep and the view's ViewStep are each a
foonkb.foon.model.TreeStep (the unit it is, its motion, inputs and outputs, in that order) with
what is their own added after it."""

from __future__ import annotations

import dataclasses

from foonkb.adapt.model import AdaptedStep
from foonkb.foon.model import FoonObject, TreeStep
from foonkb.plan.trees import Step
from foonkb.render.view_data import ViewStep, tree_data

SHARED = ["unit_id", "motion", "inputs", "outputs"]
OWN = {
    Step: ["depth", "success_rate", "n_inputs", "by", "input_ids", "output_ids"],
    AdaptedStep: ["change", "changes", "prepares", "enters", "takes"],
    ViewStep: ["success_rate", "by", "change", "changes"],
}


def test_each_step_is_a_tree_step_with_its_own_fields_after_the_shared_ones():
    assert [f.name for f in dataclasses.fields(TreeStep)] == SHARED
    for kind, own in OWN.items():
        assert issubclass(kind, TreeStep), kind
        assert [f.name for f in dataclasses.fields(kind)] == SHARED + own, kind


def test_a_planned_step_and_an_adapted_one_draw_alike():
    egg, bowl, mixed = FoonObject("egg", ("whole",), (), None), FoonObject("bowl", (), (), None), FoonObject("egg", ("beaten",), (), "bowl")
    planned = Step(7, "mix", (egg, bowl), (mixed,), 1, 0.9, 2)
    adapted = AdaptedStep(7, "mix", (egg, bowl), (mixed,), "unchanged")
    drawn = [ViewStep(s.unit_id, s.motion, s.inputs, s.outputs) for s in (planned, adapted)]
    assert drawn[0] == drawn[1]
    assert tree_data(drawn[:1], mixed, None) == tree_data(drawn[1:], mixed, None)
