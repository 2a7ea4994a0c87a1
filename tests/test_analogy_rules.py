"""rules/analogy.dl on a small example, by both engines: which units of a known sibling are its
own preparations (and are cloned for the unknown ingredient), the forms the cook may bring it
in, and the units with no food at all. The Soufflé case skips, saying so, without the binary."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import ENGINES

from foonkb.datalog import run
from foonkb.resources import rules_dir

# A kitchen with a whole onion, a knife, a bowl holding onion, garlic, salt and a stove.
FACTS = {
    "object": [
        (1, "onion", ""), (2, "knife", ""), (3, "onion", ""), (4, "bowl", ""), (5, "garlic", ""),
        (6, "bowl", ""), (7, "onion", ""), (8, "stove", ""), (9, "stove", ""), (14, "salt", ""), (15, "bowl", ""),
    ],
    "object_ingredient": [(4, 0, "onion"), (6, 0, "onion"), (6, 1, "garlic"), (15, 0, "onion"), (15, 1, "salt")],
    "unit_input": [
        (10, 0, 1), (10, 1, 2),  # chop the onion with the knife: its own preparation
        (11, 0, 3), (11, 1, 5),  # mix chopped onion with garlic: another food, for either
        (12, 0, 8),  # switch the stove on: no food at all
        (13, 0, 7), (13, 1, 14),  # salt a diced onion (7: no unit makes it): salt is a default
    ],
    "unit_output": [(10, 3), (10, 2), (11, 6), (12, 9), (13, 15)],
    "kitchen": [(1,), (2,), (4,), (5,), (8,), (14,)],
    "analogy": [("leek", "onion"), ("chive", "garlic")],
    "not_food": [("knife",), ("bowl",), ("stove",)],
    "default_ingredient": [("salt",)],
}

EXPECTED = {
    "cloned_unit": [("leek", "10", "onion"), ("leek", "13", "onion")],
    "kitchen_form": [("chive", "5", "garlic"), ("leek", "1", "onion"), ("leek", "4", "onion")],
    "raw_form": [("leek", "7", "onion")],
    "food_free_unit": [("12",)],
}


@pytest.mark.parametrize("engine", ENGINES)
def test_the_analogy_rules_give_the_same_rows_on_both_engines(engine, tmp_path: Path):
    facts, out = tmp_path / "facts", tmp_path / "out"
    facts.mkdir()
    for relation, rows in FACTS.items():
        (facts / f"{relation}.facts").write_text("".join("\t".join(map(str, row)) + "\n" for row in rows))
    assert run(str(rules_dir().joinpath("analogy.dl")), facts, out, engine=engine) == engine
    got = {
        relation: sorted(tuple(line.split("\t")) for line in (out / f"{relation}.csv").read_text().splitlines())
        for relation in EXPECTED
    }
    assert got == EXPECTED
