"""Issue 44, item 2: motion classes and food roles are data and rules, not Python constants. The
adapter's mixing and the quality measure's heating read rules/cook_term.facts; rules/cook.dl
derives a motion's class from its words and, for cutting, from what its steps do; a food's role
comes by its label or its last word. Both engines evaluate the rules alike (Soufflé's case skips
without the binary). On hand-made trees."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from conftest import ENGINES

from foonkb.adapt import adapt
from foonkb.adapt import model as adapt_model
from foonkb.adapt.model import cook_terms, mixes, motion_words
from foonkb.adapt.quality import heats_without_mixing
from foonkb.datalog import compile_file, run
from foonkb.runtime.resources import rules_dir


@pytest.fixture
def extra_terms(monkeypatch):
    """rules/cook_term.facts with two more rows: muddle mixes, sous-vide heats."""
    rows = cook_terms() + (("motion", "muddle", "mixing"), ("motion", "sous-vide", "heating"))
    motion_words.cache_clear()
    monkeypatch.setattr(adapt_model, "cook_terms", lambda: rows)
    yield
    motion_words.cache_clear()


def test_the_motion_classes_are_the_facts():
    facts = {(t, c) for kind, t, c in cook_terms() if kind == "motion"}
    assert motion_words("mixing") == {t for t, c in facts if c == "mixing"} and "stir" in motion_words("mixing")
    assert motion_words("heating") == {t for t, c in facts if c == "heating"} and "bake" in motion_words("heating")
    assert mixes("cook and stir") and not mixes("slice")
    assert heats_without_mixing("bake") and not heats_without_mixing("cook and stir")


def test_the_adapter_mixes_and_heats_by_the_facts(extra_terms):
    """A motion the facts name mixing (or heating) is one, with no Python list to edit."""
    assert mixes("muddle") and mixes("muddle and pour")
    assert heats_without_mixing("sous-vide") and not heats_without_mixing("sous-vide and muddle")


def test_no_python_list_of_motion_words_is_left():
    from foonkb.adapt import quality

    assert not hasattr(adapt, "MIXING_MOTIONS") and not hasattr(adapt_model, "MIXING_MOTIONS") and not hasattr(quality, "HEATING_WORDS")


# ---- rules/cook.dl's classes, on both engines ---------------------------------------------------

# A julienne of carrot (no word of the facts: cutting by what the step does), a stir of the carrot
# with sweet potato and rice vinegar (a sweet potato is a potato: must cook; a vinegar is a liquid).
OBJECTS = [
    (0, "carrot", ""), (1, "carrot", ""), (2, "knife", ""), (3, "sweet potato", ""), (4, "rice vinegar", ""),
    (5, "salad", "bowl"), (6, "bowl", ""),
]
STATES = [(0, "whole"), (1, "julienned"), (3, "raw")]
FACTS = {
    "tree": [(0, "salad")],
    "step": [(0, 0, "julienne"), (0, 1, "stir")],
    "step_input": [(0, 0, 0), (0, 0, 2), (0, 1, 1), (0, 1, 3), (0, 1, 4), (0, 1, 6)],
    "step_output": [(0, 0, 1), (0, 1, 5)],
    "object": OBJECTS,
    "object_state": STATES,
    "object_ingredient": [(5, "carrot"), (5, "sweet potato"), (5, "rice vinegar")],
    "goal": [(0, 5)],
    "not_food": [("knife",), ("bowl",)],
}


def _inputs() -> dict[str, list[tuple]]:
    texts = sorted({label for _, label, _ in OBJECTS} | {"julienne", "stir"})
    return {
        **FACTS,
        "cook_term": list(cook_terms()),
        "word": [(x, w) for x in texts for w in x.split()],
        "head": [(x, x.split()[-1]) for x in texts],
    }


@pytest.mark.parametrize("engine", ENGINES)
def test_motion_classes_and_food_roles_by_the_rules(engine, tmp_path: Path):
    program = rules_dir().joinpath("cook.dl")
    facts, out = tmp_path / "facts", tmp_path / "out"
    facts.mkdir()
    out.mkdir()
    inputs = _inputs()
    for decl in compile_file(str(program)).program.io("input"):
        with open(facts / f"{decl.relation}.facts", "w", newline="") as f:
            csv.writer(f, delimiter="\t", lineterminator="\n").writerows(inputs.get(decl.relation, []))
    assert run(str(program), facts, out, engine=engine) == engine

    def rows(name: str) -> set[tuple[str, ...]]:
        with open(out / f"{name}.csv", newline="") as f:
            return {tuple(r) for r in csv.reader(f, delimiter="\t")}

    assert rows("motion_class") == {("julienne", "cutting"), ("stir", "mixing")}
    roles = {r for r in rows("food_role") if r[0] in ("carrot", "sweet potato", "rice vinegar")}
    # sweet potato and rice vinegar by the last word; a carrot by its label, a hard vegetable (issue 44)
    assert roles == {("sweet potato", "must cook"), ("rice vinegar", "liquid"), ("carrot", "hard vegetable")}
    # The salad has no heat: the raw sweet potato is served raw.
    assert rows("raw_entry") == {("0", "1", "sweet potato")}


# ---- the vessel a food goes into ---------------------------------------------------------------


def test_an_addition_never_goes_onto_a_non_vessel():
    """The reference tree writes its stir-fry "in [stove]" (a FOON slip: the pan on it is meant).
    The salt added at that stir is handed over as it is, never sprinkled "into [stove]": the stove
    is a non-vessel of rules/cook_term.facts."""
    from foonkb.adapt.adapt import rewrite
    from foonkb.adapt.model import Transfer
    from foonkb.foon.model import FoonObject as O
    from foonkb.plan.planner import Step

    assert ("place", "stove", "non-vessel") in cook_terms()
    fried = O("onion", ("fried",), ("onion", "oil"), "stove")
    stir = Step(1, "stir", (O("onion", ("chopped",)), O("oil", (), (), "pan")), (fried,), 1, None, 2)
    salt = O("salt", ("granulated",))
    steps, goal = rewrite(
        [stir], fried, [], [salt], [], frozenset({"pan", "stove"}),
        transfers={("salt", ("granulated",)): Transfer("sprinkle", 21, 149, "bowl")},
    )
    assert [s.motion for s in steps] == ["stir"]  # no sprinkle into [stove]
    assert salt in steps[0].inputs and "salt" in goal.ingredients
    assert not any(o.container == "stove" and o.label == "salt" for s in steps for o in s.outputs)
