"""Issue 44, round 1 of a cook's reading: the dish's named ingredient is never swapped for a
sibling or a vaguer kind, and what no knife cuts is a listing error, not a cut ingredient arriving
whole (rules/cook.dl: rejected_substitute, no_knife, listed_uncut)."""

from __future__ import annotations

import pytest
from test_adapt_measures import NOT_FOOD, tree

from foonkb.adapt.measures import measure_trees, report_lines, summarise
from foonkb.adapt.model import IN_TREE
from foonkb.foon.model import FoonObject as O


def _salad(listed_state: str, label: str, standing: O) -> object:
    """A salad listing `label` in `listed_state`, stood for by `standing`, tossed with a tomato."""
    tomato = O("tomato", ("chopped",))
    salad = O("salad", ("mixed",), (standing.label, "tomato"), "bowl")
    return tree("salad", [(label, listed_state, standing, IN_TREE), ("tomato", "chopped", tomato, IN_TREE)], [
        ("toss", [standing, tomato, O("bowl")], [salad]),
    ], salad)


@pytest.mark.slow  # the embedded engine over three trees: over 0.7 s
def test_food_no_knife_cuts_is_a_listing_error_not_a_whole_cut():
    water = _salad("chopped", "water", O("water"))  # a liquid by its food role
    oil = _salad("halved", "vegetable oil", O("vegetable oil"))  # oil, by its last word: cook_term `no knife`
    melted = _salad("cubed", "butter", O("butter", ("melted",)))  # butter goes in poured
    whole = _salad("chopped", "cucumber", O("cucumber", ("whole",)))  # a cut to make: still counted
    measures = measure_trees([water, oil, melted, whole], NOT_FOOD)
    assert [m.whole for m in measures] == [(), (), (), ((0, "cucumber"),)]
    assert [m.uncut_listed for m in measures] == [("water",), ("vegetable oil",), ("butter",), ()]
    s = summarise(measures)
    assert (s.whole, s.whole_ingredients, s.uncut_listed, s.uncut_listed_ingredients) == (1, 1, 3, 3)
    (line,) = [x for x in report_lines(measures) if x.startswith("listed cut but")]
    assert line == ("listed cut but no knife cuts them (a liquid, a powder, or poured; left out of the line above): "
                    "3 of 4 (75.0%), 3 ingredients: water 1, vegetable oil 1, butter 1")
