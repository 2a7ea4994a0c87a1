"""An explanation's first line says what to add (the sample's lemonade, the universal FOON's
whipped cream), and docs/api.md's steps join is ordered.
"""

from __future__ import annotations

import re

import pytest
from conftest import REPO

import foonkb

# ---- explanations and the examples of docs/api.md and docs/planning.md ----------------------

def test_an_explanations_first_line_says_what_to_add(sample_derived_db):
    with foonkb.connect(sample_derived_db, read_only=True) as kb:
        first = kb.plan("lemonade").explanation[0]
    assert first == (
        "lemonade (mixed) in [pitcher] cannot be made from this kitchen; add juicer to the kitchen to make it "
        "(or the other smallest addition listed below)."
    )


@pytest.mark.slow
def test_whipped_creams_explanation_names_an_addition(universal_derived_db):
    with foonkb.connect(universal_derived_db, read_only=True) as kb:
        first = kb.plan("whipped cream").explanation[0]
    assert first == (
        "whipped cream (whipped, creamy) in [mixing bowl] cannot be made from this kitchen; add mixing bowl containing "
        "{condensed milk, cream cheese, pudding mix} in [mixer] to the kitchen to make it (or any of the 2 other "
        "smallest additions listed below)."
    )


def test_the_api_pages_steps_join_is_ordered(sample_derived_db):
    page = (REPO / "docs" / "api.md").read_text()
    (query,) = re.findall(r'kb\.sql\("(select s\.step, u\.motion from steps s join units u using \(unit_id\)[^"]*)"\)', page)
    with foonkb.connect(sample_derived_db, read_only=True) as kb:
        kb.plan("scrambled eggs").to_relation("steps")
        rows = kb.sql(query).fetchall()
    assert [step for step, _ in rows] == [1, 2, 3]
