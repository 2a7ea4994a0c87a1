"""Issue 44, item 6 (the reference by dish, not only by shared ingredients) and item 2 (the cook
classes usable from SQL). On a hand-made knowledge base with two cakes, a blueberry muffin and a
pancake: a recipe's ``title`` chooses its reference dish before the ingredients do; a title that
is no string is one line naming the file; a reference whose vessel line does not suit the dish
type is refused, with its reason; and ``foonkb derive`` stores the cook classes of
rules/cook_term.facts as tables."""

from __future__ import annotations

import json

import pytest
from adapt_kb import composed_kb
from adapt_kb import foon_unit as _unit
from adapt_kb import kitchen_item as _obj
from foonkb.loader.recipes import Ingredient, Recipe, read_recipe

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.compose import food_roles, motion_classes
from foonkb.adapt.model import cook_terms
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database
from foonkb.runtime.errors import FoonkbError, InputError
from foonkb.runtime.resources import query_text

CAKE_FOON = "//\n" + "\n".join([
    # The muffin: flour, sugar and butter mixed in a bowl, the batter baked in the muffin pan.
    _unit(["O\tbowl\nS\tempty", "O\tflour\nS\tpowder", "O\tsugar\nS\tgranulated", "O\tbutter\nS\tmelted", "O\tspoon"], "mix",
          ["O\tmuffin batter\nS\tmixed\nS\tcontains\t{flour,sugar,butter}\nS\tin\t[bowl]"]),
    _unit(["O\tmuffin batter\nS\tmixed\nS\tcontains\t{flour,sugar,butter}\nS\tin\t[bowl]", "O\tmuffin pan\nS\tempty"], "pour",
          ["O\tmuffin batter\nS\tmixed\nS\tcontains\t{flour,sugar,butter}\nS\tin\t[muffin pan]"]),
    _unit(["O\tmuffin batter\nS\tmixed\nS\tcontains\t{flour,sugar,butter}\nS\tin\t[muffin pan]", "O\toven\nS\ton"], "bake",
          ["O\tblueberry muffin\nS\tbaked\nS\tcontains\t{flour,sugar,butter}\nS\tin\t[muffin pan]"]),
    # The pancake: flour and milk whisked in a bowl, the batter fried in the frying pan.
    _unit(["O\tbowl\nS\tempty", "O\tflour\nS\tpowder", "O\tmilk\nS\tliquid", "O\twhisk"], "whisk",
          ["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour,milk}\nS\tin\t[bowl]"]),
    _unit(["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour,milk}\nS\tin\t[bowl]", "O\tfrying pan\nS\tempty"], "pour",
          ["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour,milk}\nS\tin\t[frying pan]"]),
    _unit(["O\tpancake batter\nS\tmixed\nS\tcontains\t{flour,milk}\nS\tin\t[frying pan]", "O\tstove\nS\ton"], "fry",
          ["O\tpancake\nS\tfried\nS\tcontains\t{flour,milk}\nS\tin\t[frying pan]"]),
    # And moves food into a bowl as it is.
    _unit(["O\tmilk\nS\tliquid", "O\tbowl\nS\tempty"], "pour", ["O\tmilk\nS\tliquid\nS\tin\t[bowl]"]),
    _unit(["O\tsugar\nS\tgranulated", "O\tbowl\nS\tempty"], "pick-and-place", ["O\tsugar\nS\tgranulated\nS\tin\t[bowl]"]),
]) + "\n"


KITCHEN = [
    _obj("bowl", ["empty"]), _obj("flour", ["powder"]), _obj("sugar", ["granulated"]), _obj("butter", ["melted"]),
    _obj("spoon", []), _obj("muffin pan", ["empty"]), _obj("oven", ["on"]), _obj("milk", ["liquid"]), _obj("whisk", []),
    _obj("frying pan", ["empty"]), _obj("stove", ["on"]),
]
MUFFIN = {"label": "blueberry muffin", "states": ["baked"], "ingredients": ["flour", "sugar", "butter"], "container": "muffin pan"}
PANCAKE = {"label": "pancake", "states": ["fried"], "ingredients": ["flour", "milk"], "container": "frying pan"}
# Flour, sugar, butter and milk: three of the muffin's ingredients, two of the pancake's.
LISTED = (Ingredient("flour", None, 1), Ingredient("sugar", None, 2), Ingredient("butter", None, 3), Ingredient("milk", None, 4))


@pytest.fixture(scope="module")
def cake_kb(tmp_path_factory):
    with composed_kb(tmp_path_factory.mktemp("cakes"), CAKE_FOON, KITCHEN, ['bowl', 'spoon', 'muffin pan', 'oven', 'whisk', 'frying pan', 'stove'],
                     {"cake": [MUFFIN, PANCAKE], "flapjack": [PANCAKE]}) as kb:
        yield kb


def _adapt(kb, title: str | None, design: str = "skeleton"):
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design=design)
    return adapter.adapt(Recipe("r", "cake", LISTED, "r.json", None, title))


@pytest.mark.slow  # loads and derives a knowledge base
@pytest.mark.parametrize("design", ["skeleton", "edit"])
def test_the_title_chooses_the_reference_before_the_ingredients(cake_kb, design):
    untitled = _adapt(cake_kb, None, design)
    assert untitled.dish.dish.label == "blueberry muffin" and untitled.dish.matched == 3
    assert untitled.dish.title_match is None
    titled = _adapt(cake_kb, "Pancakes", design)
    assert titled.dish.dish.label == "pancake" and titled.dish.matched == 2
    assert titled.dish.title_match == "plural"
    assert titled.replays and titled.covers
    header = titled.header_lines()[1]
    assert header.endswith(f"(object {titled.dish.object_id}; the title 'Pancakes' names it (plural))")
    data = titled.to_json()
    assert data["title"] == "Pancakes" and data["dish"]["title_match"] == "plural"
    # The same last word, the kind English names last: "Lemon muffins" names the blueberry muffin (head).
    lemon = _adapt(cake_kb, "Lemon muffins", design)
    assert (lemon.dish.dish.label, lemon.dish.title_match) == ("blueberry muffin", "head")
    # A title naming no dish leaves the ingredients to choose, as without one.
    assert _adapt(cake_kb, "Sunday treat", design).dish.dish.label == "blueberry muffin"
    # A word of the title is enough: the muffin's label is whole words of it.
    assert _adapt(cake_kb, "Mum's blueberry muffins", design).dish.title_match == "word"
    # A title ending with another category's name makes its dishes candidates, ranked first.
    flapjack = _adapt(cake_kb, "Mum's flapjacks", design)
    assert (flapjack.dish.dish.label, flapjack.dish.title_match) == ("pancake", "dish type")
    assert flapjack.header_lines()[1].endswith("the title \"Mum's flapjacks\" names its category (dish type))")


@pytest.mark.slow  # loads and derives a knowledge base
def test_the_title_matches_as_labels_are_matched(cake_kb):
    cake_kb.con.execute(query_text("adapt/setup.sql"))
    rows = cake_kb.con.execute(
        "select title_match(t, l) from (values ('Pancakes', 'pancake'), ('pancake', 'Pancake'), ('Pancakes', 'pancake batter'),"
        " ('Spinach and cheese omelettes', 'omelette'), ('Banana smoothie', 'smoothie'), ('Pancakes', 'crepe'),"
        " (null, 'pancake'), ('', 'pancake'), ('Bread pudding', 'banana pudding'), ('Egg fried rice', 'garlic rice')) v(t, l)"
    ).fetchall()
    assert [r[0] for r in rows] == ["plural", "exact", "word", "word", "word", None, None, None, "head", "head"]


def test_a_title_is_read_and_its_spaces_made_one(tmp_path):
    path = tmp_path / "pancakes.json"
    path.write_text(json.dumps({"id": "p", "type": "cake", "title": " Fluffy\n pancakes ", "ingredients": [{"object": "flour"}]}))
    assert read_recipe(path).title == "Fluffy pancakes"
    path.write_text(json.dumps({"id": "p", "type": "cake", "ingredients": [{"object": "flour"}]}))
    assert read_recipe(path).title is None


# A list or object is named at its own line; a number or true/false at the recipe's (JSON scalars carry none).
@pytest.mark.parametrize(("title", "line"), [(3, 1), (["pancakes"], 2), ({"name": "pancakes"}, 2), (True, 1)])
def test_a_title_that_is_no_string_is_one_line_naming_the_file(tmp_path, title, line):
    path = tmp_path / "bad.json"
    path.write_text('{"id": "p", "type": "cake",\n "title": ' + json.dumps(title) + ',\n "ingredients": [{"object": "flour"}]}')
    with pytest.raises(InputError) as raised:
        read_recipe(path)
    assert str(raised.value) == f"{path}:{line}: \"title\" must be a string (the dish's name, such as \"Pancakes\") or null"


@pytest.mark.slow  # loads and derives a knowledge base
def test_the_api_says_a_bad_title_in_one_line_and_adapts_nothing(cake_kb, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"id": "p", "type": "cake", "title": 3, "ingredients": [{"object": "flour"}]}')
    with pytest.raises(FoonkbError) as raised:
        cake_kb.adapt(path)
    assert str(raised.value) == f"{path}:1: \"title\" must be a string (the dish's name, such as \"Pancakes\") or null"


# ---- the cook's classes as tables (issue 44, item 2) ---------------------------------------------


@pytest.mark.slow  # loads and derives a knowledge base
def test_derive_stores_the_cook_classes_as_the_facts_give_them(cake_kb):
    con = cake_kb.con
    assert sorted(con.execute("select kind, term, class from cook_term").fetchall()) == sorted(cook_terms())
    motions = [m for (m,) in con.execute("select distinct motion from units order by motion").fetchall()]
    assert motions == ["bake", "fry", "mix", "pick-and-place", "pour", "whisk"]
    assert sorted(con.execute("select motion, class from motion_class").fetchall()) == sorted(
        (m, c) for m in motions for c in motion_classes(m)
    )
    assert sorted(con.execute("select motion, class from motion_class").fetchall()) == [
        ("bake", "heating"), ("fry", "frying"), ("fry", "heating"), ("mix", "mixing"), ("pick-and-place", "placing"),
        ("pick-and-place", "transfer"), ("pour", "pouring"), ("pour", "transfer"), ("whisk", "mixing"),
    ]
    labels = [x for (x,) in con.execute(
        "select label from objects union select ingredient from object_ingredients order by 1"
    ).fetchall()]
    assert sorted(con.execute("select label, role from food_role").fetchall()) == sorted(
        (x, r) for x in labels for r in food_roles(x)
    )
    assert con.execute("select label from food_role where role = 'must cook' order by label").fetchall() == [("flour",)]
    assert con.execute("select label, role from food_role where role <> 'must cook' order by 1, 2").fetchall() == [
        ("butter", "fat"), ("milk", "finish"), ("milk", "liquid"),  # finish: in a soup after the simmer
    ]
    assert con.execute("select place, class from place_class order by 1, 2").fetchall() == [
        ("bowl", "vessel"), ("frying pan", "frying vessel"), ("frying pan", "stove vessel"), ("frying pan", "vessel"),
        ("muffin pan", "oven vessel"), ("muffin pan", "vessel"),
        ("stove", "non-vessel"),
    ]
    # Each is commented, its columns too, and listed in derivation: a load drops them with the rest.
    comments = dict(con.execute("select table_name, comment from duckdb_tables() where schema_name = 'main'").fetchall())
    for table in ("cook_term", "motion_class", "food_role", "place_class"):
        assert comments[table].startswith("One row per ") and comments[table].endswith("(foonkb derive)")
        assert con.execute(
            "select count(*) from duckdb_columns() where table_name = $t and comment is null", {"t": table}
        ).fetchall() == [(0,)]
    assert {r for (r,) in con.execute("select relation from derivation").fetchall()} >= {
        "cook_term", "motion_class", "food_role", "place_class"
    }


# ---- references refused by their vessel line (issue 44, item 6) -----------------------------------

NOODLE_FOON = "//\n" + "\n".join([
    # Plain noodles: boiled in the pot, then put on a plate with salt, cheese and broth (no mixing step:
    # the food is gathered on the plate, where it is served).
    _unit(["O\tnoodle\nS\tuncooked\nS\tin\t[pot]", "O\tstove\nS\ton"], "boil", ["O\tnoodle\nS\tcooked\nS\tin\t[pot]"]),
    _unit(["O\tnoodle\nS\tcooked\nS\tin\t[pot]", "O\tsalt\nS\tgranulated", "O\tcheese\nS\tgrated", "O\tbroth\nS\tliquid",
           "O\tplate\nS\tempty"], "pour",
          ["O\tnoodle\nS\tcooked\nS\tcontains\t{noodle,salt,cheese,broth}\nS\tin\t[plate]"]),
    # A noodle bake: mixed in a bowl, baked in a baking dish (no stove vessel).
    _unit(["O\tbowl\nS\tempty", "O\tnoodle\nS\tcooked\nS\tin\t[pot]", "O\tcheese\nS\tgrated", "O\tbroth\nS\tliquid", "O\tspoon"],
          "mix", ["O\tnoodle mix\nS\tmixed\nS\tcontains\t{noodle,cheese,broth}\nS\tin\t[bowl]"]),
    _unit(["O\tnoodle mix\nS\tmixed\nS\tcontains\t{noodle,cheese,broth}\nS\tin\t[bowl]", "O\tbaking dish\nS\tempty"], "pour",
          ["O\tnoodle mix\nS\tmixed\nS\tcontains\t{noodle,cheese,broth}\nS\tin\t[baking dish]"]),
    _unit(["O\tnoodle mix\nS\tmixed\nS\tcontains\t{noodle,cheese,broth}\nS\tin\t[baking dish]", "O\toven\nS\ton"], "bake",
          ["O\tnoodle bake\nS\tbaked\nS\tcontains\t{noodle,cheese,broth}\nS\tin\t[baking dish]"]),
    # A noodle soup: stirred and cooked in the pot.
    _unit(["O\tpot\nS\tempty", "O\tnoodle\nS\tuncooked", "O\tbroth\nS\tliquid", "O\tspoon"], "stir",
          ["O\tnoodle soup\nS\tmixed\nS\tcontains\t{noodle,broth}\nS\tin\t[pot]"]),
    _unit(["O\tnoodle soup\nS\tmixed\nS\tcontains\t{noodle,broth}\nS\tin\t[pot]", "O\tstove\nS\ton"], "cook",
          ["O\tnoodle soup\nS\tcooked\nS\tcontains\t{noodle,broth}\nS\tin\t[pot]"]),
    # And moves food into a pot as it is.
    _unit(["O\tsalt\nS\tgranulated", "O\tpot\nS\tempty"], "sprinkle", ["O\tsalt\nS\tgranulated\nS\tin\t[pot]"]),
    _unit(["O\tcheese\nS\tgrated", "O\tpot\nS\tempty"], "pick-and-place", ["O\tcheese\nS\tgrated\nS\tin\t[pot]"]),
    _unit(["O\tbroth\nS\tliquid", "O\tpot\nS\tempty"], "pour", ["O\tbroth\nS\tliquid\nS\tin\t[pot]"]),
]) + "\n"
NOODLE_KITCHEN = [
    _obj("noodle", ["uncooked"], "pot"), _obj("noodle", ["uncooked"]), _obj("stove", ["on"]), _obj("salt", ["granulated"]),
    _obj("cheese", ["grated"]), _obj("broth", ["liquid"]), _obj("plate", ["empty"]), _obj("bowl", ["empty"]),
    _obj("spoon", []), _obj("baking dish", ["empty"]), _obj("oven", ["on"]), _obj("pot", ["empty"]),
]
PLAIN = {"label": "noodle", "states": ["cooked"], "ingredients": ["noodle", "salt", "cheese", "broth"], "container": "plate"}
BAKE = {"label": "noodle bake", "states": ["baked"], "ingredients": ["noodle", "cheese", "broth"], "container": "baking dish"}
SOUP = {"label": "noodle soup", "states": ["cooked"], "ingredients": ["noodle", "broth"], "container": "pot"}
NOODLES = (Ingredient("noodle", "uncooked", 1), Ingredient("salt", None, 2), Ingredient("cheese", "grated", 3),
           Ingredient("broth", None, 4))


@pytest.fixture(scope="module")
def noodle_kb(tmp_path_factory):
    with composed_kb(tmp_path_factory.mktemp("noodles"), NOODLE_FOON, NOODLE_KITCHEN, ['stove', 'plate', 'bowl', 'spoon', 'baking dish', 'oven', 'pot'],
                     {"noodle": [PLAIN, BAKE, SOUP]}) as kb:
        yield kb


def _noodles(kb, title: str | None = None, design: str = "skeleton"):
    adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con), design=design)
    return adapter.adapt(Recipe("n", "noodle", NOODLES, "n.json", None, title))


PLAIN_REFUSED = (
    "noodle (cooked) containing {noodle, salt, cheese, broth} in [plate] (object {}): gathers the food in [plate], where "
    "food is served, not cooked (place plate serving), and a noodle dish must be cooked"
)
BAKE_REFUSED = (
    "noodle bake (baked) containing {noodle, cheese, broth} in [baking dish] (object {}): heats the food in [baking dish], "
    "and a noodle dish is cooked in a stove vessel (cooked in noodle)"
)


def _ids(kb) -> dict[str, int]:
    return dict(kb.con.execute("select o.label, d.object_id from dishes d join objects o using (object_id)").fetchall())


@pytest.mark.slow  # loads and derives a knowledge base
def test_a_reference_whose_vessel_line_does_not_suit_the_type_is_refused_with_why(noodle_kb):
    ids = _ids(noodle_kb)
    adapted = _noodles(noodle_kb)
    # By the ingredients, the plain noodles (4 matched) and the bake (3) come before the soup (2).
    assert adapted.dish.dish.label == "noodle soup" and adapted.dish.matched == 2
    assert adapted.dish.refused == (
        PLAIN_REFUSED.replace("{}", str(ids["noodle"]), 1), BAKE_REFUSED.replace("{}", str(ids["noodle bake"]), 1),
    )
    assert adapted.replays and adapted.covers
    assert [x["vessel"] for x in adapted.skeleton if x["role"] == "heat"] == ["pot"]
    assert [f"refused as the reference: {why}" for why in adapted.dish.refused] == adapted.header_lines()[2:4]
    assert adapted.to_json()["dish"]["refused"] == list(adapted.dish.refused)
    # The title ranks the bake first; it is refused all the same.
    titled = _noodles(noodle_kb, "Noodle bake")
    assert titled.dish.dish.label == "noodle soup" and titled.dish.refused[0].startswith("noodle bake (baked)")
    # The edit design does not follow the vessel line: it refuses nothing.
    edited = _noodles(noodle_kb, design="edit")
    assert edited.dish.dish.label == "noodle" and edited.dish.refused == ()


@pytest.mark.slow  # loads and derives a knowledge base
def test_every_dish_refused_keeps_the_first_and_says_so(noodle_kb, tmp_path):
    ids = _ids(noodle_kb)
    noodle_kb.con.execute("delete from reachable where object_id = $id", {"id": ids["noodle soup"]})
    try:
        adapted = _noodles(noodle_kb)
    finally:
        noodle_kb.con.execute("insert into reachable values ($id)", {"id": ids["noodle soup"]})
    assert adapted.dish.dish.label == "noodle"
    assert adapted.dish.refused[-1] == f"every dish the kitchen can make is refused: the first, object {ids['noodle']}, is kept"


@pytest.mark.slow  # loads and derives a knowledge base
def test_one_recipe_under_two_titles_is_adapted_under_each(cake_kb, tmp_path):
    listed = [{"object": i.object} for i in LISTED]
    for name, title in (("a.json", "Pancakes"), ("b.json", None), ("c.json", None)):
        (tmp_path / name).write_text(json.dumps({"id": "r", "type": "cake", "title": title, "ingredients": listed}))
    adapted = cake_kb.adapt(tmp_path)
    assert [(a.recipe.title, a.dish.dish.label) for a in adapted] == [("Pancakes", "pancake"), (None, "blueberry muffin")]


# ---- the ten new recipes on the universal FOON 2022 (docs/adapt.md, item 1) -----------------------


@pytest.mark.slow  # loads the universal FOON
def test_the_new_recipes_references_by_title_on_the_universal_foon(tmp_path):
    from conftest import FOON, REPO, need_shared
    from foonkb.loader.recipes import recipe_paths

    need_shared()
    recipes = [read_recipe(p) for p in recipe_paths([REPO / "bench" / "new-recipes"])]
    pudding = tmp_path / "00656fecaf.json"
    given = json.loads((FOON / "recipe1m" / "bread" / "00656fecaf.json").read_text())
    pudding.write_text(json.dumps({**given, "title": "Bread pudding"}))
    with foonkb.connect(tmp_path / "u22.duckdb") as kb:
        kb.load(FOON / "universal-2022")
        kb.derive()
        adapter = Adapter(kb.con, Planner(kb.con), kitchen_from_database(kb.con))
        results = {a.recipe.id: a for a in adapter.adapt_many([*recipes, read_recipe(pudding)])}
    chosen = {r: (a.dish.dish.label, a.dish.title_match) for r, a in results.items()}
    assert chosen == {
        "banana_smoothie": ("smoothie", "word"),
        "chicken_stirfry": ("stir-fried rice", "dish type"),
        "chocolate_cake": ("chocolate cake", "exact"),
        "egg_fried_rice": ("garlic rice", "head"),
        "garlic_bread": ("garlic bread", "exact"),
        "greek_salad": ("greek salad", "exact"),
        "pancakes": ("pancake batter", "word"),
        "spaghetti_bolognese": ("raman", None),
        "spinach_cheese_omelette": ("omelette", "word"),
        "tomato_soup": ("tomato soup", "exact"),
        "00656fecaf": ("buckeye candy", "dish type"),
    }
    assert [why.split(": ", 1)[0] for why in results["spaghetti_bolognese"].dish.refused] == [
        "noodle (cooked) containing {salt, olive oil} in [plate] (object 2019)",
        "egg noodle (uncooked) containing {egg, salt, milk, flour} in [cutting board] (object 326)",
    ]
    assert results["pancakes"].dish.refused[0].startswith("cranberry-walnut pancake containing")
    assert all(a.replays and a.covers for a in results.values())
