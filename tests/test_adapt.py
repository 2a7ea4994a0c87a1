"""foonkb adapt on a hand-made knowledge base: each way a recipe ingredient can be had (in the
tree, a plural, a substitute, an unknown state, added with its steps, missing), dropping, bad
input, and the adapted tree learnt by `load --append` and planned like any other goal."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from foonkb.loader.recipes import Recipe, read_recipe

import foonkb
from foonkb.adapt.adapt import Adapter
from foonkb.adapt.model import ADDED, IN_TREE, MISSING, SUBSTITUTE
from foonkb.foon.model import FoonObject, UnitOccurrence
from foonkb.plan.planner import Planner
from foonkb.plan.replay import kitchen_from_database, read_tree, replay

FOON_TEXT = """//
O	bowl
S	empty
O	egg
S	whole
M	crack
O	bowl
S	contains	{egg}
O	egg
S	cracked
S	in	[bowl]
//
O	bowl
S	contains	{egg}
O	egg
S	cracked
S	in	[bowl]
O	fork
M	mix
O	omelette mixture
S	mixed
S	contains	{egg}
S	in	[bowl]
//
O	omelette mixture
S	mixed
S	contains	{egg}
S	in	[bowl]
O	salt
S	granulated
S	in	[shaker]
M	sprinkle
O	omelette mixture
S	mixed
S	contains	{egg,salt}
S	in	[bowl]
//
O	omelette mixture
S	mixed
S	contains	{egg,salt}
S	in	[bowl]
O	pan
S	hot
M	cook
O	omelette
S	cooked
S	contains	{egg,salt}
S	in	[pan]
//
O	pan
S	cold
O	stove
M	heat
O	pan
S	hot
//
O	tomato
S	whole
O	knife
M	chop
O	tomato
S	chopped
//
O	cheese
S	block
O	grater
M	grate
O	cheese
S	grated
//
O	truffle
S	whole
O	knife
M	shave
O	truffle
S	shaved
//
O	tomato
S	chopped
O	blender
M	blend
O	tomato sauce
S	blended
//
O	vanilla wafer
S	whole
M	crush
O	vanilla wafer
S	crushed
//
O	pine nut
S	whole
O	pan
S	hot
M	toast
O	pine nut
S	toasted
//
O	sea salt
S	coarse
S	in	[jar]
O	knife
M	crush
O	sea salt
S	granulated
//
O	tomato
S	chopped
M	pick-and-place
O	tomato
S	chopped
S	in	[salad bowl]
//
"""

KITCHEN = [
    {"label": "bowl", "states": ["empty"], "ingredients": [], "container": None},
    {"label": "egg", "states": ["whole"], "ingredients": [], "container": None},
    {"label": "fork", "states": [], "ingredients": [], "container": None},
    {"label": "salt", "states": ["granulated"], "ingredients": [], "container": "shaker"},
    {"label": "pan", "states": ["cold"], "ingredients": [], "container": None},
    {"label": "stove", "states": [], "ingredients": [], "container": None},
    {"label": "tomato", "states": ["whole"], "ingredients": [], "container": None},
    {"label": "knife", "states": [], "ingredients": [], "container": None},
    {"label": "cheese", "states": ["block"], "ingredients": [], "container": None},
    {"label": "grater", "states": [], "ingredients": [], "container": None},
    {"label": "blender", "states": [], "ingredients": [], "container": None},
    {"label": "vanilla wafer", "states": ["whole"], "ingredients": [], "container": None},
    {"label": "pine nut", "states": ["whole"], "ingredients": [], "container": None},
    {"label": "sea salt", "states": ["coarse"], "ingredients": [], "container": "jar"},
]
OMELETTE = {"label": "omelette", "states": ["cooked"], "ingredients": ["egg", "salt"], "container": "pan"}
SOUFFLE = {"label": "souffle", "states": ["baked"], "ingredients": ["egg"], "container": "pan"}  # no unit makes it


@pytest.fixture(scope="module")
def kitchen_folder(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("omelette")
    (folder / "omelette.txt").write_text(FOON_TEXT)
    (folder / "kitchen.json").write_text(json.dumps(KITCHEN))
    (folder / "utensils.txt").write_text("bowl\nfork\nshaker\npan\nstove\nknife\ngrater\nblender\n")
    (folder / "recipe_category.json").write_text(json.dumps({"omelette,omelet,egg": [OMELETTE], "souffle": [SOUFFLE]}))
    (folder / "default_ingredients.txt").write_text("butter\n")
    (folder / "default_ingredient_mapping.json").write_text(
        json.dumps({"hen egg,raw": {"object": "egg", "state": "whole"}})
    )
    return folder


@pytest.fixture(scope="module")
def kb_path(kitchen_folder, tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("kb") / "omelette.duckdb"
    with foonkb.connect(path) as kb:
        kb.load(kitchen_folder)
        kb.derive()
    return path


@pytest.fixture(scope="module")
def adapter(kb_path):
    import duckdb

    con = duckdb.connect(str(kb_path), read_only=True)
    planner = Planner(con)
    yield Adapter(con, planner, kitchen_from_database(con), design="edit")
    con.close()


@pytest.fixture(scope="module")
def kitchen_only(adapter):
    """An adapter that never assumes the cook brings anything (``adapt --kitchen-only``)."""
    return Adapter(adapter.con, adapter.planner, adapter.kitchen, cook_brings=False, design="edit")


def recipe(*ingredients: tuple[str, str | None], kind: str = "omelette") -> Recipe:
    from foonkb.loader.recipes import Ingredient

    return Recipe("r", kind, tuple(Ingredient(o, s, n) for n, (o, s) in enumerate(ingredients, 1)), "r.json")


def hows(adaptation) -> dict[str, tuple[str, str | None, bool]]:
    return {m.ingredient.object: (m.how, m.match, m.state_listed) for m in adaptation.mappings}


def test_exact_ingredients_keep_the_dishs_tree_unchanged(adapter):
    result = adapter.adapt(recipe(("egg", "cracked"), ("salt", "granulated")))
    assert result.dish is not None and result.dish.dish.label == "omelette" and result.dish.matched == 2
    assert hows(result) == {"egg": (IN_TREE, "exact", True), "salt": (IN_TREE, "exact", True)}
    assert [s.change for s in result.steps] == ["unchanged"] * 5 and result.dropped == ()
    assert result.replays and result.covers and result.covers_as_listed
    assert result.goal is not None and result.goal.ingredients == ("egg", "salt")


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_plural_matches_and_an_added_ingredient_comes_in_the_listed_state_when_cheap(adapter):
    # A chopped tomato is one step from the kitchen's, with nothing but the tomato: it is chopped.
    result = adapter.adapt(recipe(("eggs", "cracked"), ("tomatoes", "chopped")))
    assert hows(result) == {"eggs": (IN_TREE, "plural", True), "tomatoes": (ADDED, "plural", True)}
    tomato = next(m for m in result.mappings if m.ingredient.object == "tomatoes")
    assert (tomato.form, tomato.note) == ("made in 1 steps", "added, with the 1 step(s) that make it")
    # salt is not listed and not a default ingredient: dropped, and the sprinkle step with it.
    assert result.dropped == ("salt",)
    # The chopped tomato goes into the bowl the mixing works in as the FOON moves tomato: its only
    # such unit picks and places it (into a salad bowl).
    assert [s.motion for s in result.steps] == ["chop", "crack", "heat", "pick-and-place", "mix", "cook"]
    assert [s.change for s in result.steps] == ["added", "unchanged", "unchanged", "added", "adapted", "adapted"]
    assert result.steps[3].changes == (
        ("puts tomato (chopped) into [bowl], as 1 unit(s) of the FOON pick-and-place tomato into a container "
        "(unit 12: into [salad bowl])"),
    )
    assert (result.steps[3].inputs, result.steps[3].outputs) == (
        (FoonObject("tomato", ("chopped",)),), (FoonObject("tomato", ("chopped",), (), "bowl"),)
    )
    assert "added tomato (chopped) in [bowl]" in result.steps[4].changes
    assert result.goal is not None and result.goal.ingredients == ("egg", "tomato")
    assert result.replays and result.covers and result.covers_as_listed


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_kitchens_own_object_stands_in_when_the_listed_state_is_not_cheap(adapter):
    # Nothing makes a pureed tomato; and with no step allowed, not even a chopped one: the
    # kitchen's whole tomato is added as it is (the recipe's state is a preference).
    for state, bound in (("pureed", 4), ("chopped", 0)):
        bounded = Adapter(adapter.con, adapter.planner, adapter.kitchen, max_added_steps=bound, design="edit")
        result = bounded.adapt(recipe(("egg", "cracked"), ("tomato", state)))
        tomato = next(m for m in result.mappings if m.ingredient.object == "tomato")
        assert (tomato.how, tomato.state_listed, tomato.form) == (ADDED, False, "kitchen")
        assert tomato.object is not None and tomato.object.describe() == "tomato (whole)"
        assert "chop" not in [s.motion for s in result.steps] and result.replays and result.covers


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_an_ingredient_the_kitchen_lacks_is_made_only_from_the_recipes_own_food(adapter, kitchen_only):
    # tomato sauce is made from chopped tomato: another food unless the recipe lists tomato.
    # The kitchen alone cannot have it: it is missing, or the cook brings it as listed.
    alone = kitchen_only.adapt(recipe(("egg", "cracked"), ("tomato sauce", "blended")))
    sauce = next(m for m in alone.mappings if m.ingredient.object == "tomato sauce")
    assert (sauce.how, sauce.note) == (MISSING, "making tomato sauce (blended) takes other food: tomato")
    assert not any(o.label.startswith("tomato") for s in alone.steps for o in s.inputs + s.outputs)
    brought = adapter.adapt(recipe(("egg", "cracked"), ("tomato sauce", "blended")))
    sauce = next(m for m in brought.mappings if m.ingredient.object == "tomato sauce")
    assert (sauce.how, sauce.match, sauce.form) == (ADDED, "brought", "brought by the cook")
    assert sauce.note == "the cook brings tomato sauce (blended); making tomato sauce (blended) takes other food: tomato"
    assert sauce.reason == "tomato sauce: as the FOON knows tomato sauce"
    assert [o.describe() for o in brought.brought] == ["tomato sauce (blended)"]
    assert not any(o.label == "tomato" for s in brought.steps for o in s.inputs + s.outputs)
    assert brought.replays and brought.covers
    listed = adapter.adapt(recipe(("egg", "cracked"), ("tomato", "whole"), ("tomato sauce", "blended")))
    sauce = next(m for m in listed.mappings if m.ingredient.object == "tomato sauce")
    assert (sauce.how, sauce.form, sauce.note) == (ADDED, "made in 2 steps", "added, with the 2 step(s) that make it")
    # (the whole tomato goes in as it is: the FOON moves only chopped tomato into a bowl)
    assert [s.motion for s in listed.steps if s.change == "added"] == ["chop", "blend"]
    assert listed.replays and listed.covers


def test_an_ingredient_needing_more_steps_than_the_bound_is_missing(adapter):
    bounded = Adapter(adapter.con, adapter.planner, adapter.kitchen, max_added_steps=1, cook_brings=False, design="edit")
    result = bounded.adapt(recipe(("egg", "cracked"), ("tomato", "whole"), ("tomato sauce", "blended")))
    sauce = next(m for m in result.mappings if m.ingredient.object == "tomato sauce")
    # (a tree is at least as long as its object is deep: a deeper one is not even planned)
    assert (sauce.how, sauce.note) == (MISSING, "tomato sauce (blended) takes at least 2 steps (more than 1)")


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_substitute_is_the_same_kind_of_food_with_its_reason(adapter):
    # The kitchen's cheese is a vaguer kind than cheddar cheese (issue 44: a cook reads "cheese" as
    # any cheese): refused, said so, and the cook brings the cheddar, grated as the FOON grates cheese.
    # (Before, `cheese for cheddar cheese: cheddar cheese is a kind of cheese` stood in.)
    result = adapter.adapt(recipe(("egg", "cracked"), ("salt", "granulated"), ("cheddar cheese", "grated")))
    cheddar = next(m for m in result.mappings if m.ingredient.object == "cheddar cheese")
    assert (cheddar.how, cheddar.match, cheddar.state_listed) == ("added", "brought", True)
    assert cheddar.object is not None and cheddar.object.describe() == "cheddar cheese (grated)"
    assert cheddar.reason == "cheddar cheese handled as cheese: both kinds of cheese in WordNet"
    assert ("a cook rejects cheese (block) for cheddar cheese: a vaguer kind (the listed food is a kind of it) "
            "(rules/cook.dl)") in cheddar.note
    assert [s.motion for s in result.steps if s.change == "added"] == ["grate"]
    assert result.replays and result.covers and not result.covers_as_listed
    assert "a vaguer kind (the listed food is a kind of it)" in result.text()
    assert result.to_json()["ingredients"][2]["reason"] == cheddar.reason


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_label_only_spelled_alike_is_no_substitute(adapter, kitchen_only):
    # vanilla wafer is a cookie, not vanilla: the old string measures took it.
    result = kitchen_only.adapt(recipe(("egg", "cracked"), ("vanilla", "liquid")))
    vanilla = next(m for m in result.mappings if m.ingredient.object == "vanilla")
    assert (vanilla.how, vanilla.note) == (MISSING, "no object of the knowledge base is it or the same kind of food")
    assert not any("vanilla" in o.label for s in result.steps for o in s.inputs + s.outputs)
    # The cook brings vanilla itself, handled as WordNet's nearest food the FOON has: salt.
    brought = adapter.adapt(recipe(("egg", "cracked"), ("vanilla", "liquid")))
    vanilla = next(m for m in brought.mappings if m.ingredient.object == "vanilla")
    assert (vanilla.how, vanilla.object) == (ADDED, FoonObject("vanilla", ("liquid",)))
    assert vanilla.reason == "vanilla handled as salt: both kinds of flavorer in WordNet"
    assert not any(o.label == "vanilla wafer" for s in brought.steps for o in s.inputs + s.outputs)


def test_an_unknown_state_takes_the_closest_the_foon_has(adapter):
    result = adapter.adapt(recipe(("egg", "cracked"), ("salt", "granulated"), ("tomato", "pureed")))
    assert hows(result)["tomato"] == (ADDED, "exact", False)
    assert result.replays and result.covers and not result.covers_as_listed


def test_an_ingredient_nothing_makes_is_reported_missing_never_assumed(kitchen_only):
    result = kitchen_only.adapt(recipe(("egg", "cracked"), ("truffle", "shaved"), ("saffron", "dried")))
    by_label = {m.ingredient.object: m for m in result.mappings}
    assert by_label["truffle"].how == MISSING and by_label["truffle"].note == (
        "the kitchen cannot make truffle (shaved) (not reachable); the kitchen cannot make truffle (whole) (not reachable)"
    )
    assert by_label["saffron"].how == MISSING and by_label["saffron"].note == (
        "no object of the knowledge base is it or the same kind of food"
    )
    assert not any(o.label in ("truffle", "saffron") for s in result.steps for o in s.inputs + s.outputs)
    assert result.replays and not result.covers
    assert [m.ingredient.object for m in result.missing] == ["truffle", "saffron"]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_an_unknown_ingredient_is_brought_by_the_cook_and_prepared_as_its_nearest_kind(adapter, kitchen_only):
    """Eggplant is no label of the FOON; WordNet's nearest food the FOON has is tomato (both
    solanaceous vegetables): the cook brings eggplant as the kitchen holds tomato, and the FOON's
    chopping of a tomato is cloned for it (rules/analogy.dl), its provenance in the step."""
    result = adapter.adapt(recipe(("egg", "cracked"), ("eggplant", "chopped")))
    eggplant = next(m for m in result.mappings if m.ingredient.object == "eggplant")
    assert (eggplant.how, eggplant.match, eggplant.state_listed, eggplant.form) == (
        ADDED, "brought", True, "brought by the cook, made in 1 step(s)"
    )
    assert eggplant.object == FoonObject("eggplant", ("chopped",))
    assert eggplant.reason == "eggplant handled as tomato: both kinds of solanaceous vegetable in WordNet"
    assert eggplant.note == "the cook brings eggplant (whole); made in 1 step(s) as the FOON makes tomato"
    assert result.brought == (FoonObject("eggplant", ("whole",)),)
    (cloned,) = [s for s in result.steps if s.change == "added"]
    assert (cloned.unit_id, cloned.motion, cloned.changes) == (5, "chop", ("cloned from unit 5: eggplant in the place of tomato (by analogy)",))
    assert [o.describe() for o in cloned.inputs + cloned.outputs] == ["eggplant (whole)", "knife", "eggplant (chopped)"]
    assert result.replays and result.covers and not result.missing
    assert result.goal is not None and result.goal.ingredients == ("egg", "eggplant")
    # The tree assumes what the cook brings: from the kitchen alone it does not replay.
    occurrences = [UnitOccurrence(s.inputs, s.motion, s.outputs, "r.json", n) for n, s in enumerate(result.steps, 1)]
    alone = replay(occurrences, adapter.kitchen, result.goal)
    assert not alone.ok and alone.failure is not None and alone.failure.motion == "chop"
    assert "# the cook brings (listed, and not to be had from the kitchen): eggplant (whole)" in result.text()
    assert result.to_json()["brought"] == [{"object_id": None, "label": "eggplant", "states": ["whole"], "ingredients": [], "container": None}]
    # Without a state the cook brings it as the kitchen holds tomato; --kitchen-only: missing.
    whole = adapter.adapt(recipe(("egg", "cracked"), ("eggplant", None)))
    assert [o.describe() for o in whole.brought] == ["eggplant (whole)"] and not [s for s in whole.steps if s.change == "added"]
    assert hows(kitchen_only.adapt(recipe(("egg", "cracked"), ("eggplant", "chopped"))))["eggplant"] == (MISSING, None, False)


def test_a_foon_ingredient_the_kitchen_lacks_is_brought_raw_and_prepared_by_the_foons_own_unit(adapter):
    # No unit makes a whole truffle and the kitchen has none: the cook brings one, the FOON shaves it.
    result = adapter.adapt(recipe(("egg", "cracked"), ("truffle", "shaved")))
    truffle = next(m for m in result.mappings if m.ingredient.object == "truffle")
    assert (truffle.how, truffle.object, truffle.reason) == (
        ADDED, FoonObject("truffle", ("shaved",)), "truffle: as the FOON knows truffle"
    )
    assert result.brought == (FoonObject("truffle", ("whole",)),)
    assert [(s.unit_id, s.motion, s.changes) for s in result.steps if s.change == "added"] == [
        (7, "shave", ("unit 7 of the FOON, for what the cook brings",))
    ]
    assert result.replays and result.covers


def test_what_nothing_tells_how_to_handle_is_missing_even_when_the_cook_brings(adapter):
    result = adapter.adapt(recipe(("egg", "cracked"), ("quinoa", "cooked")))
    assert [m.note for m in result.missing] == [
        (
            "no object of the knowledge base is it or the same kind of food; neither the FOON nor a near kind "
            "of food in WordNet says how to handle it: not assumed brought"
        )
    ]
    assert result.brought == () and result.replays and not result.covers


def test_a_fixed_mapping_of_the_knowledge_base_names_the_foons_ingredient(adapter):
    result = adapter.adapt(recipe(("hen egg", "raw"), ("salt", "granulated")))
    assert hows(result)["hen egg"] == (IN_TREE, "fixed", True)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_mutated_rewrite_is_caught_by_the_replay(adapter, monkeypatch):
    """The verdict is the validator's: a rewrite that forgets to make an added ingredient (its
    steps left out) gives a tree that does not replay, and the verdict says so."""
    from foonkb.adapt import adapt

    real = adapt.rewrite
    monkeypatch.setattr(adapt, "rewrite", lambda steps, goal, prepared, *rest: real(steps, goal, [], *rest))
    result = adapter.adapt(recipe(("egg", "cracked"), ("tomato", "whole"), ("tomato sauce", "blended")))
    assert not result.replays and result.replay is not None and result.replay.failure is not None


# ---- the command -----------------------------------------------------------------------------


def write_recipe(folder: Path, name: str, data: object) -> Path:
    path = folder / name
    path.write_text(json.dumps(data, indent=2))
    return path


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_adapt_writes_a_tree_that_load_append_learns_and_plan_then_plans(run, kb_path, tmp_path):
    import shutil

    db = tmp_path / "kb.duckdb"
    shutil.copy(kb_path, db)
    path = write_recipe(
        tmp_path,
        "tomato-omelette.json",
        {"id": "t1", "type": "omelet", "ingredients": [{"object": "egg", "state": "cracked"}, {"object": "tomato", "state": "chopped"}]},
    )
    tree = tmp_path / "t1.txt"
    result = run("adapt", path, "--db", db, "-o", tree)
    assert result.exit_code == 0, result.output
    assert "replays, covers" in result.output
    steps, _ = read_tree(tree)
    con = foonkb.connect(db, read_only=True)
    assert replay(steps, kitchen_from_database(con.con)).ok
    con.close()
    # Learnt: appended, derived again, and planned as a goal of its own.
    assert run("load", "--append", tree, "--db", db).exit_code == 0
    assert run("derive", "--db", db).exit_code == 0
    # The composed dish, named by the recipe's type: omelet is a type rules/cook_term.facts says
    # must be cooked, so the chopped tomato joins the egg before the heat, in the pan. The egg
    # cracked into the bowl is taken in by the tomato's step there, never poured into its own bowl
    # (tests/test_adapt_cooking_process.py): 6 units, 7 before.
    goal = json.dumps({"label": "omelet", "states": ["cooked"], "ingredients": ["egg", "tomato"], "container": "pan"})
    planned = run("plan", goal, "--db", db, "-s", "fewest-units")
    assert planned.exit_code == 0, planned.output
    assert "6 units" in planned.output and "replays from the kitchen" in planned.output
    assert "M\tchop" in planned.stdout


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_json_output_explains_the_choice_the_mapping_and_the_verdict(run, kb_path, tmp_path):
    path = write_recipe(tmp_path, "r.json", {"id": "r2", "type": "egg", "ingredients": [{"object": "Eggs", "state": "cracked"}]})
    result = run("adapt", path, "--db", kb_path, "-f", "json")
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert data["dish"]["matches"] == [{"ingredient": "eggs", "dish_ingredient": "egg", "kind": "plural", "score": 1.0}]
    # The default design composes the tree of the recipe's own food: the egg is added, and the
    # reference's salt never enters, so nothing is dropped (--design edit: in tree, salt dropped).
    assert data["ingredients"][0]["how"] == ADDED and data["dropped"] == []
    assert data["verdict"] == {
        "replays": True, "covers": True, "covers_as_listed": True, "level": 3, "level_asked": 1, "missing": [],
        "not_reaching_the_dish": [], "first_failing_step": None,
    }
    assert [s["change"] for s in data["steps"]] == ["added"] * 3
    edited = json.loads(run("adapt", path, "--db", kb_path, "-f", "json", "--design", "edit").stdout)
    assert edited["ingredients"][0]["how"] == IN_TREE and edited["dropped"] == ["salt"]
    assert [s["change"] for s in edited["steps"]][-1] == "adapted"


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_folder_writes_one_file_per_recipe_and_the_summary(run, kb_path, tmp_path):
    recipes = tmp_path / "recipes"
    recipes.mkdir()
    write_recipe(recipes, "a.json", {"id": "a", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]})
    write_recipe(recipes, "b.json", {"id": "b", "type": "omelette", "ingredients": [{"object": "quinoa", "state": "cooked"}]})
    out = tmp_path / "out"
    result = run("adapt", recipes, "--db", kb_path, "-o", out)
    # Quinoa, b's only ingredient, cannot be had: the composed design makes no tree of nothing
    # (b.txt says so), and the exit status is 1 (--design edit: the reference's tree, exit 0).
    assert result.exit_code == 1, result.output
    assert sorted(p.name for p in out.iterdir()) == ["a.txt", "b.txt", "recipes.csv", "summary.csv"]
    assert "# verdict: no tree" in (out / "b.txt").read_text()
    import duckdb

    rows = duckdb.sql(f"select type, recipes, trees, replaying, covering from read_csv('{out / 'summary.csv'}')").fetchall()
    assert rows == [("omelette", 2, 1, 1, 1), ("all", 2, 1, 1, 1)]
    assert run("adapt", recipes, "--db", kb_path, "-o", tmp_path / "edited", "--design", "edit").exit_code == 0
    rows = duckdb.sql(f"select type, recipes, trees, replaying, covering from read_csv('{tmp_path / 'edited' / 'summary.csv'}')").fetchall()
    assert rows == [("omelette", 2, 2, 2, 1), ("all", 2, 2, 2, 1)]


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_recipe_ids_that_meet_as_file_names_get_files_of_their_own(run, kb_path, tmp_path):
    """Issue 22: ids x, x and x-2 wrote x.txt, x-2.txt and x-2.txt again: a tree lost, exit 0."""
    recipes = tmp_path / "recipes"
    recipes.mkdir()
    # (two recipes that share an id, not one read twice: their ingredients differ)
    for name, recipe_id, state in (("one.json", "x", "cracked"), ("two.json", "x", "whole"), ("three.json", "x-2", "cracked")):
        write_recipe(recipes, name, {"id": recipe_id, "type": "omelette", "ingredients": [{"object": "egg", "state": state}]})
    out = tmp_path / "out"
    result = run("adapt", recipes, "--db", kb_path, "-o", out)
    assert result.exit_code == 0, result.output
    trees = sorted(p.name for p in out.iterdir() if p.suffix == ".txt")
    assert len(trees) == 3 and "x-2.txt" in trees and "x.txt" in trees


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"id": "x", "type": "omelette"}, 'recipe has no "ingredients" list'),
        ({"id": "x", "type": "pizza", "ingredients": [{"object": "egg", "state": "cracked"}]}, "type 'pizza' names no dish category"),
        ({"id": "x", "type": "omelette", "ingredients": []}, "recipe lists no ingredients"),
        ({"id": "x", "type": "omelette", "ingredients": ["egg"]}, 'an ingredient must be an object with an "object" label'),
        ([1, 2], "a recipe must be a JSON object"),
    ],
)
def test_bad_recipes_are_one_line_each(run, kb_path, tmp_path, data, message):
    path = write_recipe(tmp_path, "bad.json", data)
    result = run("adapt", path, "--db", kb_path)
    assert result.exit_code == 1
    assert result.output.count("\n") == 1 and result.output.startswith(f"foonkb: {path}")
    assert message in result.output


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_type_no_category_names_is_an_error_at_the_recipes_line(run, kb_path, tmp_path):
    path = tmp_path / "pizza.json"
    path.write_text('\n{"id": "x", "type": "pizza",\n "ingredients": [{"object": "egg", "state": "cracked"}]}\n')
    result = run("adapt", path, "--db", kb_path)
    assert result.exit_code == 1 and result.output.startswith(f"foonkb: {path}:2: type 'pizza' names no dish category")


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_json_trees_are_not_written_into_a_recipe_folder(run, kb_path, tmp_path):
    """The next run over the folder would read them as recipes (issue 22)."""
    recipes = tmp_path / "recipes"
    recipes.mkdir()
    write_recipe(recipes, "a.json", {"id": "a", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]})
    for output in (recipes, recipes / "out"):
        result = run("adapt", recipes, "--db", kb_path, "-f", "json", "-o", output)
        assert result.exit_code == 1 and "inside the recipe folder" in result.output
    assert sorted(p.name for p in recipes.iterdir()) == ["a.json"]
    assert run("adapt", recipes, "--db", kb_path, "-f", "json", "-o", tmp_path / "trees").exit_code == 0
    assert run("adapt", recipes, "--db", kb_path, "-o", recipes / "txt").exit_code == 0  # FOON text is never read as a recipe


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_knowledge_base_without_dish_categories_is_told_how_to_get_them(run, sample_db, tmp_path):
    import shutil

    from foonkb.derive.derive import derive

    db = tmp_path / "sample.duckdb"
    shutil.copy(sample_db, db)
    derive(db)
    path = write_recipe(tmp_path, "r.json", {"id": "x", "type": "salad", "ingredients": [{"object": "lettuce", "state": "chopped"}]})
    result = run("adapt", path, "--db", db)
    assert result.exit_code == 1 and "no dish categories" in result.output and "--dishes" in result.output


def test_read_recipe_keeps_an_unnamed_ingredient_as_listed(tmp_path):
    path = write_recipe(tmp_path, "r.json", {"id": "x", "type": "omelette", "ingredients": [{"object": "", "state": "halved"}]})
    assert read_recipe(path).ingredients[0].object == ""


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_an_ingredient_listed_without_a_name_is_not_counted_as_covered(kb_path, tmp_path):
    """Issue 22: it was left out and the recipe still said it covers every listed ingredient."""
    listed = [{"object": "egg", "state": "cracked"}, {"object": "salt", "state": None}]
    path = write_recipe(tmp_path, "named.json", {"id": "n", "type": "omelette", "ingredients": listed})
    unnamed = write_recipe(tmp_path, "unnamed.json", {"id": "u", "type": "omelette", "ingredients": listed + [{"object": "", "state": None}]})
    with foonkb.connect(kb_path, read_only=True) as kb:
        (named,) = kb.adapt(path)
        (with_unnamed,) = kb.adapt(unnamed)
    assert named.covers and named.replays
    assert [m.how for m in with_unnamed.mappings][-1] == "unnamed"
    assert with_unnamed.replays and not with_unnamed.covers


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_api_adapts_like_the_command(kb_path, tmp_path):
    path = write_recipe(tmp_path, "r.json", {"id": "r", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]})
    with foonkb.connect(kb_path, read_only=True) as kb:
        (adaptation,) = kb.adapt(path)
        (edited,) = kb.adapt(path, design="edit")
    # The default design never takes the reference's salt in; the edit design drops it.
    assert adaptation.replays and adaptation.dish.dish.label == "omelette" and adaptation.dropped == ()
    assert adaptation.design == "skeleton" and edited.design == "edit" and edited.dropped == ("salt",)


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_report_gets_a_section_on_adapted_recipes(run, kb_path, tmp_path):
    pytest.importorskip("matplotlib", reason="the report's plots need matplotlib (pip install 'foonkb[report]')")
    recipes = tmp_path / "recipes"
    recipes.mkdir()
    write_recipe(recipes, "a.json", {"id": "a", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]})
    write_recipe(recipes, "b.json", {"id": "b", "type": "omelette", "ingredients": [{"object": "quinoa", "state": "cooked"}]})
    out = tmp_path / "report"
    result = run("report", "--db", kb_path, "-o", out, "--recipes", recipes)
    assert result.exit_code == 0, result.output
    text = (out / "report.md").read_text()
    section = text[text.index("## Adapted recipes"):]
    # The default design: no tree for b, whose only ingredient (quinoa) cannot be had.
    assert "| omelette |       2 |     1 |         1 |        1 |" in section
    assert (out / "adapted_recipes.png").stat().st_size > 0


# ---- issue 21: folder runs, dish types, duplicates, the lexicon ---------------------------------


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_bad_recipe_in_a_folder_is_reported_and_the_others_are_written(run, kb_path, tmp_path):
    recipes = tmp_path / "recipes"
    recipes.mkdir()
    write_recipe(recipes, "a.json", {"id": "a", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]})
    write_recipe(recipes, "b.json", {"id": "b", "type": "stir-fry", "ingredients": [{"object": "egg", "state": "cracked"}]})
    (recipes / "c.json").write_text("{")
    out = tmp_path / "out"
    result = run("adapt", recipes, "--db", kb_path, "-o", out)
    assert result.exit_code == 1
    assert f"foonkb: {recipes / 'b.json'}:1: type 'stir-fry' names no dish category" in result.output
    assert f"foonkb: {recipes / 'c.json'}" in result.output and "2 recipe file(s) left out" in result.output
    assert sorted(p.name for p in out.iterdir()) == ["a.txt", "recipes.csv", "summary.csv"]


def test_a_type_is_matched_whatever_its_case_dashes_and_underscores(adapter):
    # The category key says "omelette"; a recipe may write it OMELETTE, or omel-ette with _ or -.
    for written in ("OMELETTE", "Omelette"):
        result = adapter.adapt(recipe(("egg", "cracked"), kind=written))
        assert result.dish is not None and result.dish.dish.label == "omelette"
    from foonkb.adapt.adapt import type_text

    assert type_text("Stir-Fry") == type_text("stir_fry") == "stir fry"


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_same_recipe_in_two_files_is_adapted_once(run, kb_path, tmp_path):
    recipes = tmp_path / "recipes"
    (recipes / "x").mkdir(parents=True)
    data = {"id": "a", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]}
    write_recipe(recipes, "a.json", data)
    write_recipe(recipes / "x", "a.json", data)
    write_recipe(recipes / "x", "b.json", {**data, "ingredients": [{"object": "egg", "state": "whole"}]})  # same id, another recipe
    out = tmp_path / "out"
    assert run("adapt", recipes, "--db", kb_path, "-o", out).exit_code == 0
    import duckdb

    assert duckdb.sql(f"select recipes from read_csv('{out / 'summary.csv'}') where type = 'all'").fetchall() == [(2,)]


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_lexicon_is_stored_for_sql_and_read_back_by_adapt(run, kb_path, tmp_path):
    import shutil

    db = tmp_path / "kb.duckdb"
    shutil.copy(kb_path, db)
    result = run("lexicon", "--db", db)
    assert result.exit_code == 0, result.output
    assert "lexicon_synsets    82115" in result.output and "lexicon_hypernyms  84427" in result.output
    rows = run("sql", "select s.name from lexicon_lemmas l join lexicon_hypernyms h using (synset_id) "
               "join lexicon_synsets s on s.synset_id = h.hypernym_id where l.lemma = 'honey' and l.sense = 1",
               "--db", db, "--format", "csv")
    assert rows.output.splitlines() == ["name", "sweetening"]
    with foonkb.connect(db, read_only=True) as kb:
        from foonkb.adapt.lexicon import stored

        assert stored(kb.con)
        (adapted,) = kb.adapt(write_recipe(tmp_path, "r.json", {"id": "r", "type": "omelette", "ingredients": [
            {"object": "egg", "state": "cracked"}, {"object": "cheddar cheese", "state": "grated"}]}))
        # (the kitchen's cheese, a vaguer kind, is refused: the cook brings cheddar cheese, issue 44)
        assert adapted.mappings[1].reason == "cheddar cheese handled as cheese: both kinds of cheese in WordNet"


def test_the_bound_on_added_steps_is_a_whole_number_of_steps(run, kb_path, tmp_path):
    path = write_recipe(tmp_path, "r.json", {"id": "r", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]})
    with foonkb.connect(kb_path, read_only=True) as kb:
        for wrong in (-1, 1.5, True):
            with pytest.raises(foonkb.FoonkbError, match="max_added_steps: give a whole number"):
                kb.adapt(path, max_added_steps=wrong)
    result = run("adapt", path, "--db", kb_path, "--max-added-steps", "-1")
    assert result.exit_code == 2 and "--max-added-steps" in result.output


@pytest.mark.parametrize(
    ("middle", "where"),
    [("cook and stir", "cook and stir"), ("beat", "beat"), ("cook", "pour")],  # no mixing word: the first step
)
def test_an_added_ingredient_goes_into_a_mixing_step_else_the_first_of_the_dishs_line(middle, where):
    from foonkb.adapt.adapt import rewrite
    from foonkb.foon.model import FoonObject as O
    from foonkb.plan.planner import Step

    bowl, egg, pan = O("bowl", ("empty",)), O("egg", ("cracked",)), O("pan", ("hot",))
    mixture = O("bowl", (), ("egg",))
    cooked = O("omelette", ("cooked",), ("egg",), "pan")
    sliced = O("omelette", ("sliced",), ("egg",), "plate")
    steps = [
        Step(1, "pour", (bowl, egg), (mixture,), 1, None, 2),
        Step(2, middle, (mixture, pan), (cooked,), 2, None, 2),
        Step(3, "slice", (cooked, O("knife")), (sliced,), 3, None, 2),
    ]
    milk = O("milk", ("liquid",))
    adapted, goal = rewrite(steps, sliced, [], [milk], [], frozenset({"bowl", "pan", "knife", "plate"}))
    (anchor,) = [s for s in adapted if f"added {milk.describe()}" in s.changes]
    assert anchor.motion == where and "milk" in goal.ingredients  # never poured on at the slicing


def test_the_dishs_line_follows_food_baked_into_another_in_its_vessel():
    """Cake batter in the tray is baked into apple cake in the tray, and the cake lists the egg
    mixture's butter and sugar rather than the egg mixture: no input holds all it holds, nor is it
    by name. Its line still goes back through the batter, so an added ingredient goes into the
    batter's mixing, not onto the tray at the baking (as before: baking soda into a baked cake)."""
    from foonkb.adapt.adapt import rewrite
    from foonkb.foon.model import FoonObject as O
    from foonkb.plan.planner import Step

    utensils = frozenset({"bowl", "baking tray", "oven", "spoon"})
    bowl = O("bowl", (), ("egg mixture", "flour"))
    batter = O("cake batter", (), ("egg mixture", "flour"), "bowl")
    in_tray = O("cake batter", (), ("egg mixture", "flour"), "baking tray")
    cake = O("apple cake", ("baked",), ("butter", "sugar", "flour"), "baking tray")
    steps = [
        Step(1, "mix", (bowl, O("spoon")), (batter,), 1, None, 2),
        Step(2, "pour", (batter, O("baking tray", ("empty",))), (in_tray,), 2, None, 2),
        Step(3, "bake", (O("oven", ("on",)), in_tray), (cake,), 3, None, 2),
    ]
    soda = O("baking soda", ("powder",))
    adapted, goal = rewrite(steps, cake, [], [soda], [], utensils)
    (anchor,) = [s for s in adapted if f"added {soda.describe()}" in s.changes]
    assert anchor.motion == "mix"
    assert "baking soda" in goal.ingredients  # carried on through the pour and the baking
    # Only when no input carries the output so: the oven in the tray is no food of it.
    from foonkb.adapt.model import carried_inputs

    assert carried_inputs(cake, steps[2].inputs, utensils) == [in_tray]
    assert carried_inputs(in_tray, steps[1].inputs, utensils) == [batter]  # holds all it holds: as before


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_command_says_what_the_cook_brings_and_kitchen_only_turns_it_off(run, kb_path, tmp_path):
    path = write_recipe(
        tmp_path, "r.json",
        {"id": "r", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}, {"object": "eggplant", "state": "chopped"}]},
    )
    brought = run("adapt", path, "--db", kb_path)
    assert brought.exit_code == 0, brought.output
    assert "  the cook brings (the tree assumes the kitchen and these): eggplant (whole)" in brought.stderr
    assert "# the cook brings (listed, and not to be had from the kitchen): eggplant (whole)" in brought.stdout
    assert "O\teggplant" in brought.stdout
    alone = run("adapt", path, "--db", kb_path, "--kitchen-only", "-f", "json")
    assert alone.exit_code == 0, alone.output
    data = json.loads(alone.stdout)
    assert data["brought"] == [] and data["verdict"]["missing"] == ["eggplant (chopped)"]
    with foonkb.connect(kb_path, read_only=True) as kb:
        (api,) = kb.adapt(path, cook_brings=False)
    assert api.brought == () and [m.ingredient.object for m in api.missing] == ["eggplant"]


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_coverage_is_judged_at_foons_levels_of_detail(adapter):
    """Level 3: every ingredient as itself in the listed state; 2: the listed state, a substitute
    of its kind allowed; 1: its label or kind in any state. The verdict names the level reached;
    a tree covers only at or above the level asked (adapt --level)."""
    exact = adapter.adapt(recipe(("egg", "cracked"), ("salt", "granulated")))
    # (a nut had as the kitchen's whole pine nut, a kind of nut; cheddar cheese had as the kitchen's
    # cheese was the example before issue 44, where a vaguer kind stopped standing in)
    kind = adapter.adapt(recipe(("egg", "cracked"), ("salt", "granulated"), ("nut", "whole")))
    state = adapter.adapt(recipe(("egg", "cracked"), ("salt", "granulated"), ("tomato", "pureed")))
    assert [a.detail for a in (exact, kind, state)] == [3, 2, 1]
    assert kind.verdict == "replays, covers at level 2 (the label and states)"
    strict = Adapter(adapter.con, adapter.planner, adapter.kitchen, level=3, design="edit")
    judged = [strict.adapt(a.recipe) for a in (exact, kind, state)]
    assert [a.covers for a in judged] == [True, False, False]
    assert judged[1].verdict == "replays, does not cover at level 3 (covers at level 2)"
    assert judged[1].steps == kind.steps  # the level judges the tree; it does not change it
    assert Adapter(adapter.con, adapter.planner, adapter.kitchen, level=2, design="edit").adapt(state.recipe).covers is False
    with pytest.raises(foonkb.FoonkbError, match="level: one of 1, 2, 3"):
        Adapter(adapter.con, adapter.planner, adapter.kitchen, level=4, design="edit")


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_command_takes_the_level_asked(run, kb_path, tmp_path):
    path = write_recipe(
        tmp_path, "r.json",
        {"id": "r", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}, {"object": "tomato", "state": "pureed"}]},
    )
    loose = json.loads(run("adapt", path, "--db", kb_path, "-f", "json").stdout)["verdict"]
    strict = json.loads(run("adapt", path, "--db", kb_path, "-f", "json", "--level", "2").stdout)["verdict"]
    assert (loose["covers"], loose["level"], loose["level_asked"]) == (True, 1, 1)
    assert (strict["covers"], strict["level"], strict["level_asked"]) == (False, 1, 2)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_type_whose_dishes_the_kitchen_cannot_make_takes_the_nearest_dish_of_any_type(adapter):
    result = adapter.adapt(recipe(("egg", "cracked"), ("salt", "granulated"), kind="souffle"))
    assert result.dish is not None and result.dish.other_type and result.dish.dish.label == "omelette"
    assert result.replays and result.covers
    assert "# (the kitchen can make no dish of type souffle: the dish of any type matching the most ingredients)" in result.text()
    assert result.to_json()["dish"]["other_type"] is True
    same = adapter.adapt(recipe(("egg", "cracked"), ("salt", "granulated")))
    assert same.dish is not None and not same.dish.other_type


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_validate_replays_an_adapted_tree_with_what_the_cook_brings(run, kb_path, tmp_path):
    path = write_recipe(
        tmp_path, "r.json",
        {"id": "r", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}, {"object": "eggplant", "state": "chopped"}]},
    )
    tree, answer = tmp_path / "tree.txt", tmp_path / "answer.json"
    assert run("adapt", path, "--db", kb_path, "-o", tree).exit_code == 0
    assert run("adapt", path, "--db", kb_path, "-f", "json", "-o", answer).exit_code == 0
    alone = run("validate", tree, "--db", kb_path)
    # The composed tree (the default design): the egg cracked, the eggplant chopped and put into
    # the bowl, which takes in the egg cracked there, mixed, moved to the pan and cooked (--design
    # edit: 5 steps, chop first; 7 before the cracked egg stopped being poured into its own bowl).
    assert alone.exit_code == 1 and "step 2 of 6 (chop) cannot run" in alone.output and "eggplant (whole)" in alone.output
    brought = run("validate", tree, "--db", kb_path, "--bring", answer)
    assert brought.exit_code == 0 and "all 6 steps run in order from the kitchen" in brought.output
    objects = tmp_path / "objects.json"
    objects.write_text(json.dumps([{"label": "eggplant", "states": ["whole"]}]))
    assert run("validate", tree, "--db", kb_path, "--bring", objects).exit_code == 0
    bad = tmp_path / "bad.json"
    bad.write_text('{\n  "brought": [\n    {"states": []}\n  ]\n}\n')
    refused = run("validate", tree, "--db", kb_path, "--bring", bad)
    assert refused.exit_code != 0 and f"{bad}:3:" in refused.output and "Traceback" not in refused.output


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_word_wordnet_knows_no_food_by_takes_a_label_it_is_the_last_word_of(adapter):
    """'nut' is a plant's part to WordNet, with no food sense: a pine nut is a kind of nut (English
    names the kind last). vanilla has a food sense of its own, so vanilla wafer never stands for it."""
    result = adapter.adapt(recipe(("egg", "cracked"), ("nut", "toasted")))
    nut = next(m for m in result.mappings if m.ingredient.object == "nut")
    assert (nut.how, nut.match, nut.state_listed) == (SUBSTITUTE, "kind", True)
    assert nut.object == FoonObject("pine nut", ("toasted",))
    assert nut.reason == "pine nut for nut: pine nut is a kind of nut (the last word of its name; WordNet knows no food sense of nut)"
    assert [s.motion for s in result.steps if s.change == "added"] == ["heat", "toast"]  # a hot pan first
    assert result.replays and result.covers


def test_a_food_nothing_of_the_foon_is_near_is_brought_as_listed(adapter):
    # Cumin is food to WordNet (an edible seed), and no label of this FOON is near it: the cook
    # brings it as listed, mixed in like any addition; nothing is cloned for it.
    result = adapter.adapt(recipe(("egg", "cracked"), ("cumin", "ground")))
    cumin = next(m for m in result.mappings if m.ingredient.object == "cumin")
    assert (cumin.how, cumin.match, cumin.object) == (ADDED, "brought", FoonObject("cumin", ("ground",)))
    assert cumin.reason == "cumin: a food to WordNet (a kind of edible seed), and nothing of the FOON near it"
    assert result.brought == (FoonObject("cumin", ("ground",)),)
    assert not [s for s in result.steps if s.change == "added"]
    assert result.replays and result.covers


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_another_kind_in_the_tree_stands_in_only_when_the_ingredient_itself_cannot_be_had(adapter):
    """The tree sprinkles salt; the recipe lists sea salt, which the kitchen has (coarse, and one
    crush from granulated): the sea salt itself goes in and the tree's salt, unlisted, is dropped.
    Without a step allowed the kitchen's own coarse sea salt goes in, never the tree's salt."""
    result = adapter.adapt(recipe(("egg", "cracked"), ("sea salt", "granulated")))
    sea = next(m for m in result.mappings if m.ingredient.object == "sea salt")
    assert (sea.how, sea.match, sea.state_listed, sea.form) == (ADDED, "exact", True, "made in 1 steps")
    assert sea.object is not None and sea.object.describe() == "sea salt (granulated)"
    assert result.dropped == ("salt",)
    assert [s.motion for s in result.steps] == ["crush", "crack", "heat", "mix", "cook"]
    assert result.goal is not None and result.goal.ingredients == ("egg", "sea salt")
    assert result.replays and result.covers and result.covers_as_listed
    bounded = Adapter(adapter.con, adapter.planner, adapter.kitchen, max_added_steps=0, design="edit")
    for state in ("granulated", "flaked"):  # flaked: a state nothing has, of salt or sea salt
        other = bounded.adapt(recipe(("egg", "cracked"), ("sea salt", state)))
        sea = next(m for m in other.mappings if m.ingredient.object == "sea salt")
        assert (sea.how, sea.match, sea.form) == (ADDED, "exact", "kitchen")
        assert sea.object is not None and sea.object.describe() == "sea salt (coarse) in [jar]"
        assert not any(o.label == "salt" for s in other.steps for o in s.inputs + s.outputs)
        assert other.replays and other.covers


@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_a_match_under_its_own_name_is_an_object_of_that_name(adapter, kitchen_only):
    """An ingredient said to be had under its own name (exact, plural) is an object of that
    name: the tree's other kind in another state (salt, for sea salt flaked) is a substitute
    when it stands in, never reported as the ingredient itself."""
    for who in (adapter, kitchen_only):
        for listed in (("sea salt", "flaked"), ("sea salt", "granulated"), ("cheddar cheese", "grated"), ("tomatoes", "chopped")):
            result = who.adapt(recipe(("egg", "cracked"), listed))
            for m in result.mappings:
                if m.match in ("exact", "plural") and m.object is not None:
                    name, label = m.ingredient.object, m.object.label
                    assert name in (label, label + "s", label + "es"), (listed, m)



@pytest.mark.parametrize("board_in_kitchen", [True, False])
def test_a_step_the_drops_leave_with_no_food_goes_unless_the_kitchen_lacks_what_it_makes(board_in_kitchen):
    """Garlic bread without its garlic: the step that moved the garlic off the board into the
    processor bowl moves nothing (an empty bowl, an empty board); it goes when the kitchen has
    the empty board the bread is then put on, and stays when only that step gives it."""
    from foonkb.adapt.adapt import rewrite
    from foonkb.foon.model import FoonObject as O
    from foonkb.plan.planner import Step

    utensils = frozenset({"cutting board", "processor bowl", "knife", "tray"})
    garlic = O("garlic", ("chopped",), (), "cutting board")
    empty_bowl, empty_board = O("processor bowl", ("empty",)), O("cutting board", ("empty",))
    bowl_of_garlic = O("processor bowl", (), ("garlic",))
    bread = O("bread", ("whole",))
    on_board = O("bread", ("whole",), (), "cutting board")
    dish = O("garlic bread", ("baked",), ("bread", "garlic"), "tray")
    steps = [
        Step(1, "pick-and-place", (empty_bowl, garlic), (bowl_of_garlic, empty_board), 1, None, 2),
        Step(2, "pick-and-place", (empty_board, bread), (on_board,), 2, None, 2),
        Step(3, "pour", (bowl_of_garlic, on_board), (dish,), 3, None, 2),
    ]
    kitchen = {empty_bowl.key, garlic.key, bread.key} | ({empty_board.key} if board_in_kitchen else set())
    adapted, goal = rewrite(steps, dish, [], [], ["garlic"], utensils, kitchen=kitchen, not_food=utensils)
    assert goal.ingredients == ("bread",)
    motions = [(s.unit_id, [o.describe() for o in s.inputs]) for s in adapted]
    if board_in_kitchen:
        assert [u for u, _ in motions] == [2, 3]
    else:  # the board comes only from the first step: it stays, though it moves no food now
        assert motions[0] == (1, ["processor bowl (empty)"]) and [u for u, _ in motions] == [1, 2, 3]
    # Without the kitchen (the default), every step that makes something needed stays, as before.
    kept, _ = rewrite(steps, dish, [], [], ["garlic"], utensils)
    assert [s.unit_id for s in kept] == [1, 2, 3]


@pytest.mark.parametrize("in_kitchen", [True, False])
def test_no_step_puts_an_addition_where_the_kitchen_already_has_it(in_kitchen):
    """Milk is poured into the mixing bowl as the FOON pours it, unless the kitchen already holds
    milk in a bowl: that milk goes in as it is, with no transfer step."""
    from foonkb.adapt.adapt import rewrite
    from foonkb.adapt.model import Transfer
    from foonkb.foon.model import FoonObject as O
    from foonkb.plan.planner import Step

    utensils = frozenset({"bowl", "pan"})
    egg, empty = O("egg", ("cracked",)), O("bowl", ("empty",))
    batter = O("batter", ("mixed",), ("egg",), "bowl")
    cake = O("cake", ("baked",), ("egg",), "pan")
    steps = [
        Step(1, "mix", (empty, egg), (batter,), 1, None, 2),
        Step(2, "bake", (batter, O("pan")), (cake,), 2, None, 2),
    ]
    milk = O("milk", ("liquid",), (), "carton")
    in_bowl = O("milk", ("liquid",), (), "bowl")
    pour = {("milk", ("liquid",)): Transfer("pour", 3, 77, "cup")}
    kitchen = {egg.key, empty.key, milk.key} | ({in_bowl.key} if in_kitchen else set())
    adapted, goal = rewrite(steps, cake, [], [milk], [], utensils, transfers=pour, kitchen=kitchen)
    assert "milk" in goal.ingredients
    (mix,) = [s for s in adapted if s.unit_id == 1]
    assert in_bowl in mix.inputs and f"added {in_bowl.describe()}" in mix.changes
    moves = [s for s in adapted if s.change == "added"]
    if in_kitchen:
        assert moves == []
    else:
        assert [(s.unit_id, s.motion, s.inputs, s.outputs) for s in moves] == [(77, "pour", (milk,), (in_bowl,))]


def test_a_step_the_drops_leave_passing_the_pot_through_goes():
    """Soup without its garlic: the step that poured the garlic from a spoon into the pot now gives
    back the pot as it took it in, and an empty spoon: it does nothing to food, so it goes, and
    the pot comes from the step before."""
    from foonkb.adapt.adapt import rewrite
    from foonkb.foon.model import FoonObject as O
    from foonkb.plan.planner import Step

    utensils = frozenset({"pot", "spoon", "ladle", "bowl"})
    onion = O("onion", ("chopped",))
    pot = O("pot", ("hot", "empty"))
    with_onion = O("pot", ("hot",), ("onion",))
    garlic = O("garlic", ("paste",), (), "spoon")
    with_garlic = O("pot", ("hot",), ("onion", "garlic"))
    soup = O("soup", ("cooked",), ("onion", "garlic"), "pot")
    served = O("soup", ("cooked",), ("onion", "garlic"), "bowl")
    steps = [
        Step(1, "pour", (pot, onion), (with_onion,), 1, None, 2),
        Step(2, "pour", (with_onion, garlic), (with_garlic, O("spoon", ("empty",))), 2, None, 2),
        Step(3, "cook", (with_garlic,), (soup,), 3, None, 1),
        Step(4, "ladle", (soup, O("bowl", ("empty",)), O("ladle")), (served,), 4, None, 3),
    ]
    adapted, goal = rewrite(steps, served, [], [], ["garlic"], utensils, not_food=utensils)
    assert goal.ingredients == ("onion",)
    assert [s.unit_id for s in adapted] == [1, 3, 4]
    assert adapted[1].inputs == (with_onion,)  # the pot as the first step left it
