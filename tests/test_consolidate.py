"""`foonkb consolidate`: one tree from several candidates (issue 43, item 2).

Hand-made candidates over a tiny knowledge base where only their merge replays; provenance in
every output format; bad input in one line naming the file; and, on the 18 recipes of
../shared/foon/llm-trees against the universal FOON, the figures docs/llm-trees.md states.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import FOON, REPO, SHARED, need_shared
from tiny_kb import foon_object as _object

import foonkb
from foonkb.runtime.errors import FoonkbError

# slice a whole tomato; put the slices in a bowl; mix them with salt into a salad; pour it onto a plate.
FOON_TEXT = """//
O\ttomato
S\twhole
O\tknife
M\tslice
O\ttomato
S\tsliced
O\tknife
//
O\tbowl
O\ttomato
S\tsliced
M\tpick-and-place
O\tbowl
S\tcontains\t{tomato}
O\ttomato
S\tsliced
S\tin\t[bowl]
//
O\ttomato
S\tsliced
S\tin\t[bowl]
O\tsalt
S\tgranulated
M\tmix
O\tsalad
S\tcontains\t{tomato,salt}
S\tin\t[bowl]
//
O\tsalad
S\tcontains\t{tomato,salt}
S\tin\t[bowl]
O\tplate
M\tpour
O\tsalad
S\tcontains\t{tomato,salt}
S\tin\t[plate]
//
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "knife"}, {"label": "bowl"},
           {"label": "salt", "states": ["granulated"]}, {"label": "plate"}]




SLICE = {"input_nodes": [_object("tomatoes", ["whole"]), _object("knife")], "motion_node": "slice",
         "output_nodes": [_object("tomatoes", ["sliced"]), _object("knife")]}
PLACE = {"input_nodes": [_object("bowl", ["empty"]), _object("tomatoes", ["sliced"])], "motion_node": "pick-and-place",
         "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomatoes", ["sliced"], [], "bowl")]}
MIX = {"input_nodes": [_object("tomato", ["sliced"], [], "bowl"), _object("salt", ["granulated"])], "motion_node": "mix",
       "output_nodes": [_object("salad", [], ["tomato", "salt"], "bowl")]}
POUR = {"input_nodes": [_object("salad", [], ["tomato", "salt"], "bowl"), _object("plate")], "motion_node": "pour",
        "output_nodes": [_object("salad", [], ["tomato", "salt"], "plate")]}
SERVE = {"input_nodes": [_object("salad", [], ["tomato", "salt"], "bowl")], "motion_node": "serve",
         "output_nodes": [_object("salad", [], ["tomato", "salt"], "bowl")]}
# Candidate 1 pours a salad it never mixed; candidate 2 mixes it, then serves it (a motion the
# knowledge base does not know); candidate 3 only slices, as candidate 1 does.
CANDIDATES = [[SLICE, PLACE, POUR], [MIX, SERVE], [SLICE]]
RECIPE = {"id": "r", "type": "salad", "ingredients": [{"object": "tomato", "state": "sliced"}, {"object": "salt", "state": None}]}


@pytest.fixture(scope="module")
def tiny(tmp_path_factory) -> Path:  # type: ignore[no-untyped-def]
    folder = tmp_path_factory.mktemp("tiny")
    (folder / "foon.txt").write_text(FOON_TEXT, encoding="utf-8")
    (folder / "kitchen.json").write_text(json.dumps(KITCHEN), encoding="utf-8")
    (folder / "utensils.txt").write_text("knife\nbowl\nplate\n", encoding="utf-8")
    return folder


@pytest.fixture(scope="module")
def kb(tiny):  # type: ignore[no-untyped-def]
    knowledge = foonkb.connect(tiny / "tiny.duckdb")
    knowledge.load(tiny)
    yield knowledge
    knowledge.close()


@pytest.fixture
def db(tiny, tmp_path) -> Path:  # type: ignore[no-untyped-def]
    from foonkb.loader import Sidecars, load

    path = tmp_path / "kb.duckdb"
    load([tiny / "foon.txt"], path, sidecars=Sidecars(kitchen=tiny / "kitchen.json", utensils=tiny / "utensils.txt"))
    return path


def _write(tmp_path: Path, name: str, data: object) -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(data, indent=1), encoding="utf-8")
    return path


def _files(tmp_path: Path) -> tuple[Path, list[Path]]:
    recipe = _write(tmp_path, "recipe.json", RECIPE)
    return recipe, [_write(tmp_path, f"c{n}.json", c) for n, c in enumerate(CANDIDATES, start=1)]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_only_the_merge_of_two_candidates_replays(kb, tmp_path) -> None:
    recipe, candidates = _files(tmp_path)
    for path in candidates[:2]:  # neither replays, nor passes check, as written
        assert not kb.validate(path).ok
        assert not kb.check(path, recipe).ok
    result = kb.consolidate(recipe, *candidates)
    assert result.passes and result.replays and result.backbone == 1
    assert [(s.motion, s.source) for s in result.steps] == [
        ("slice", "candidates 1, 3"), ("pick-and-place", "candidate 1"), ("mix", "candidate 2"), ("pour", "candidate 1"),
    ]
    assert result.goal.describe() == "salad containing {tomato, salt} in [plate]"
    assert not result.repairs
    assert result.order == (3, 0)  # candidate 1's three steps, in its order
    merges = {(m.label, m.name, m.reason) for m in result.merges if m.label != m.name}
    assert merges == {("tomatoes", "tomato", "spelling"), ("bowl (empty)", "bowl", "empty")}
    assert kb.sql("select label, name, reason from consolidate_merges where reason <> 'exact' order by label").fetchall() == [
        ("bowl (empty)", "bowl", "empty"), ("tomatoes", "tomato", "spelling"),
    ]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_candidate_alone_is_repaired_and_says_so(kb, tmp_path) -> None:
    recipe, candidates = _files(tmp_path)
    result = kb.consolidate(recipe, candidates[1])  # mixes, then a motion the knowledge base does not know
    assert result.passes
    assert [(s.motion, s.source) for s in result.steps] == [("mix", "candidate 1")]
    assert [r.text() for r in result.repairs] == [
        ("step 1: takes tomato (sliced) for tomato (sliced) in [bowl]: no step makes the latter, and the cook brings "
         "a listed food only raw, as the recipe lists it, in no container"),  # not already in the bowl
        "drops step 2 of candidate 1 (serve): the knowledge base knows no motion 'serve'",
    ]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_state_glued_to_a_listed_name_and_an_unlisted_food_dropped(kb, tmp_path) -> None:
    recipe, _ = _files(tmp_path)
    basil = {"input_nodes": [_object("tomato", ["sliced"], [], "bowl"), _object("granulatedsalt"), _object("basil", ["sliced"])],
             "motion_node": "mix", "output_nodes": [_object("salad", [], ["tomato", "salt", "basil"], "bowl")]}
    result = kb.consolidate(recipe, _write(tmp_path, "basil.json", [basil]))
    assert result.passes and result.unlisted_foods == []
    assert [(m.label, m.name, m.state, m.reason) for m in result.merges if m.label != m.name] == [
        ("granulatedsalt", "salt", "granulated", "state"),
    ]
    assert [r.text() for r in result.repairs] == [
        ("step 1: takes tomato (sliced) for tomato (sliced) in [bowl]: no step makes the latter, and the cook brings "
         "a listed food only raw, as the recipe lists it, in no container"),  # not already in the bowl
        "step 1: drops the input basil (sliced): no step makes it, the kitchen does not hold it and the recipe does not list it",
        ("step 1: drops basil from salad containing {tomato, salt, basil} in [bowl]: "
        "no input of the step brings it and the recipe does not list it"),
    ]
    assert result.goal.describe() == "salad containing {tomato, salt} in [bowl]"
    assert result.to_json()["dropped"] == ["basil"]
    # salt, not listed now, is not fetched from the kitchen (granulated) for the ground salt written
    only_tomato = _write(tmp_path, "tomato.json", {"id": "t", "type": "salad", "ingredients": [{"object": "tomato", "state": "sliced"}]})
    salted = {"input_nodes": [_object("tomato", ["sliced"], [], "bowl"), _object("salt", ["ground"])], "motion_node": "mix",
              "output_nodes": [_object("salad", [], ["tomato", "salt"], "bowl")]}
    result = kb.consolidate(only_tomato, _write(tmp_path, "salted.json", [salted]))
    assert result.passes and result.unlisted_foods == []
    assert result.goal.describe() == "salad containing {tomato} in [bowl]"


@pytest.fixture(scope="module")
def derived(tiny, tmp_path_factory):  # type: ignore[no-untyped-def]
    """The same knowledge base, derived: the planner can bridge a gap with its units."""
    knowledge = foonkb.connect(tmp_path_factory.mktemp("derived") / "derived.duckdb")
    knowledge.load(tiny)
    knowledge.derive()
    yield knowledge
    knowledge.close()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_gap_no_candidate_covers_is_bridged_with_the_foons_units(kb, derived, tmp_path) -> None:
    recipe, _ = _files(tmp_path)
    # the bowl already holding the tomato: no candidate makes it, and it is no food the cook brings
    mix = {"input_nodes": [_object("bowl", [], ["tomato"]), _object("salt", ["granulated"])],
           "motion_node": "mix", "output_nodes": [_object("salad", [], ["tomato", "salt"], "bowl")]}
    path = _write(tmp_path, "mix.json", [mix])
    result = derived.consolidate(recipe, path)
    assert result.passes and result.from_foon == 2 and result.from_candidates == 1
    assert [(s.motion, s.source) for s in result.steps] == [
        ("slice", "FOON unit 0"), ("pick-and-place", "FOON unit 1"), ("mix", "candidate 1"),
    ]
    data = result.to_json()
    assert [s["unit_id"] for s in data["steps"]] == [0, 1, None]
    assert "# FOON unit 1 (bridged from the FOON: it makes bowl containing {tomato})" in result.text()
    # bounded: the FOON's tree of 2 steps is not taken under a bound of 1, nor without the derivation
    bounded = derived.consolidate(recipe, path, max_bridge_steps=1)
    assert bounded.from_foon == 0 and any("bowl containing {tomato}" in r.what for r in bounded.repairs)
    with pytest.raises(FoonkbError, match="max_bridge_steps"):
        derived.consolidate(recipe, path, max_bridge_steps=-1)
    # without the derivation there is no planner: the gap is repaired instead, and said so
    plain = kb.consolidate(recipe, path)
    assert plain.from_foon == 0
    assert any("bowl containing {tomato}" in r.what for r in plain.repairs)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_provenance_in_every_output_format(kb, tmp_path) -> None:
    recipe, candidates = _files(tmp_path)
    result = kb.consolidate(recipe, *candidates)
    text = result.written("foon")
    assert [line for line in text.splitlines() if line.startswith("# candidate") and ":" not in line.split()[2]] == [
        "# candidates 1, 3", "# candidate 1",
        "# candidate 2 (inserted from candidate 2, step 1: it makes salad containing {tomato, salt} in [bowl])",
        "# candidate 1",
    ]
    assert "# merge tomatoes -> tomato: the same spelling apart from spaces and plurals" in text
    data = json.loads(result.written("json"))
    for key in ("steps", "ingredients", "brought", "goal", "type", "kitchen", "merges", "repairs", "candidates"):
        assert key in data
    assert [s["source"] for s in data["steps"]] == ["candidates 1, 3", "candidate 1", "candidate 2", "candidate 1"]
    assert data["steps"][2]["candidate_step"] == {"candidate": 2, "step": 1}
    assert data["steps"][0]["agreement"] == [{"candidate": 1, "step": 1}, {"candidate": 3, "step": 1}]
    assert {"input_nodes", "motion_node", "output_nodes"} <= set(data["steps"][0])
    assert [i["stands_for_it"]["label"] for i in data["ingredients"]] == ["tomato", "salt"]
    assert data["optimal"] is True and data["proof"] == "proven optimal" and "consolidate_optimal.lp" in data["method"]
    # every key adapt -f json has (foonkb/adapt/adapt.py's Adaptation.to_json), and each ingredient's
    adapt_keys = {"recipe", "type", "path", "strategy", "dish", "goal", "ingredients", "dropped", "kept", "brought",
                  "reference_steps", "steps", "verdict", "problem"}
    assert adapt_keys <= set(data)
    assert {"object", "state", "how", "match", "score", "state_listed", "stands_for_it", "note", "reason", "form"} <= set(data["ingredients"][0])
    assert [(i["object"], i["how"], i["match"], i["state_listed"]) for i in data["ingredients"]] == [
        ("tomato", "in tree", "spelling", True), ("salt", "in tree", "exact", True),
    ]
    assert data["reference_steps"] == 3 and data["dropped"] == [] and data["problem"] == ""
    assert sorted(o["label"] for o in data["kitchen"]) == ["bowl", "knife", "plate", "salt", "tomato"]
    page = result.written("html")
    assert "candidate 2" in page and "candidates 1, 3" in page


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_command_writes_the_tree_and_exits_0(db, tmp_path, run) -> None:
    recipe, candidates = _files(tmp_path)
    out = tmp_path / "tree.json"
    result = run("consolidate", recipe, *candidates, "--db", db, "-f", "json", "-o", out)
    assert result.exit_code == 0, result.output
    assert result.stderr.splitlines()[0] == "recipe r: replays, passes check, 4 of 4 steps from the candidates"
    assert json.loads(out.read_text())["verdict"]["passes_check"] is True
    # the tree written replays from the kitchen and what the cook brings, by validate itself
    done = run("validate", out, "--db", db, "--bring", out)
    assert done.exit_code == 0 and done.output.splitlines()[-1] == "replays"


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(
    ("content", "message"),
    [
        ('{"a": 1}', 'a task tree must be a list of units or an object with "steps"'),
        ('[{"input_nodes": [{"label": "x", "liquid": "water"}], "motion_node": "cut", "output_nodes": []}]',
         "unknown object field(s): liquid"),
    ],
)
def test_a_candidate_that_is_not_foon_json_is_one_line_naming_the_file(kb, db, tmp_path, run, content, message) -> None:
    recipe, candidates = _files(tmp_path)
    bad = tmp_path / "bad.json"
    bad.write_text(content, encoding="utf-8")
    out = tmp_path / "out.txt"
    result = run("consolidate", recipe, candidates[0], bad, "--db", db, "-o", out)
    assert result.exit_code == 1 and result.stdout == "" and not out.exists()
    (line,) = result.stderr.splitlines()
    assert line.startswith(f"foonkb: {bad}") and line.endswith(message)
    with pytest.raises(FoonkbError, match=r"^" + str(bad)):
        kb.consolidate(recipe, bad)


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(
    ("recipe", "message"),
    [
        ({"id": "r", "type": "salad", "ingredients": []}, "4: recipe lists no ingredients: there is nothing to consolidate"),
        ({"id": "r", "type": "salad"}, '1: recipe has no "ingredients" list'),
    ],
)
def test_a_recipe_without_ingredients_is_one_line_naming_the_file(db, tmp_path, run, recipe, message) -> None:
    _, candidates = _files(tmp_path)
    path = _write(tmp_path, "empty.json", recipe)
    result = run("consolidate", path, *candidates, "--db", db)
    assert result.exit_code == 1
    assert result.stderr.splitlines() == [f"foonkb: {path}:{message}"]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_no_candidate_is_one_line_naming_the_recipe(kb, db, tmp_path, run) -> None:
    recipe, _ = _files(tmp_path)
    result = run("consolidate", recipe, "--db", db)
    assert result.exit_code == 1
    assert result.stderr.splitlines() == [f"foonkb: {recipe}: no candidate tree given: there is nothing to consolidate"]
    with pytest.raises(FoonkbError, match="no candidate tree given"):
        kb.consolidate(recipe)


# ---- the 18 recipes of llm-trees, against the universal FOON -------------------------------------

LLM = FOON / "llm-trees"


@pytest.mark.slow
def test_on_a_kb_not_derived_nothing_is_bridged(universal_db) -> None:
    import duckdb

    from foonkb.llm.consolidate import Consolidator, folder_jobs

    need_shared()
    jobs, _ = folder_jobs(LLM / "trees", FOON / "recipe1m")
    con = duckdb.connect(str(universal_db), read_only=True)
    try:
        results = Consolidator(con).consolidate_many(jobs, skip_unreadable=True)
    finally:
        con.close()
    passing = [r for r in results if r.passes]
    assert len(passing) == 17 and sum(r.from_foon for r in results) == 0
    assert (sum(len(r.steps) for r in passing), sum(len(r.repairs) for r in passing)) == (108, 223)
    assert sum(len(r.lost) for r in passing) == 0


@pytest.mark.slow
def test_the_18_recipes_as_docs_llm_trees_states(universal_derived_db) -> None:
    import duckdb
    from conftest import need_shared

    from foonkb.llm.consolidate import Consolidator, folder_jobs

    need_shared()
    jobs, missing = folder_jobs(LLM / "trees", FOON / "recipe1m")
    assert len(jobs) == 18 and not missing
    con = duckdb.connect(str(universal_derived_db), read_only=True)
    try:
        results = Consolidator(con).consolidate_many(jobs, skip_unreadable=True)
    finally:
        con.close()
    passing = [r for r in results if r.passes]
    assert len(passing) == 17
    (failing,) = [r for r in results if not r.passes]
    assert failing.recipe.id == "1c134d8bda" and not failing.steps and len(failing.refused) == 2
    assert sum(len(r.lost) for r in passing) == 0
    assert sum(r.candidates_passing for r in results) == 0
    assert round(min(r.share_from_candidates for r in passing), 2) == 0.75  # 9 of 12 steps
    assert (sum(len(r.steps) for r in passing), sum(r.from_candidates for r in passing)) == (126, 117)
    assert {r.recipe.id: r.from_foon for r in passing if r.from_foon} == {
        "00a9331933": 3, "02598df179": 1, "033ad64d65": 1, "08f04b3cb4": 1, "19d03d9e2b": 1, "2645678af9": 1,
        "346fbbbeb1": 1}
    assert (sum(r.order[0] for r in passing), sum(r.order[1] for r in passing)) == (337, 6)
    assert (sum(r.out_of_order_before for r in passing), sum(r.out_of_order for r in passing)) == (45, 33)
    smoothie = next(r for r in passing if r.recipe.id == "00a9331933")
    # the cook brings only raw listed foods: the banana is peeled and sliced by the FOON's units
    assert [o.describe() for o in smoothie.brought] == ["yogurt (creamy)", "blueberry (berries)", "mango (halved)"]
    assert [(s.source, s.outputs[0].describe()) for s in smoothie.steps if s.unit_id is not None] == [
        ("FOON unit 340", "banana (peeled, whole)"), ("FOON unit 341", "cutting board containing {banana}"),
        ("FOON unit 342", "banana (sliced) in [cutting board]"),
    ]
    lowest = min(passing, key=lambda r: r.share_from_candidates)
    assert (lowest.recipe.id, lowest.from_candidates, len(lowest.steps)) == ("00a9331933", 9, 12)
    salad = next(r for r in passing if r.recipe.id == "033ad64d65")
    (bridge,) = [s for s in salad.steps if s.unit_id is not None]
    assert (bridge.source, bridge.outputs[0].describe()) == ("FOON unit 1296", "bowl containing {salt}")
    assert sum(len(r.repairs) for r in passing) == 212
    assert sum("only raw" in x.why for r in passing for x in r.repairs) == 50
    assert sum(s.change == "repaired" for r in passing for s in r.steps) == 71
    assert sum(r.dropped for r in passing) == 47
    # rules/consolidate_optimal.lp proves all 17 best; 5 differ from the greedy tree
    assert sum(r.optimal for r in results) == 17 and {r.proof for r in passing} == {"proven optimal"}
    assert (sum(x.what.startswith("chooses ") for r in passing for x in r.repairs),
            sum(x.what.startswith("leaves out step") for r in passing for x in r.repairs)) == (10, 3)
    drops = [x.why for r in passing for x in r.repairs if x.step is None]
    assert (sum("knows no motion" in w for w in drops), sum("never seen" in w for w in drops),
            sum("nothing it takes in" in w for w in drops), sum("it repeats step" in w for w in drops),
            sum("it changes nothing" in w for w in drops)) == (5, 28, 2, 5, 7)
    brought = [o for r in passing for o in r.brought]
    assert (len(brought), sum(o.container is not None for o in brought), sum(bool(o.states) for o in brought)) == (65, 0, 65)
    assert {r.recipe.id: r.unlisted_foods for r in passing if r.unlisted_foods} == {}
    # the smoothie served into the glass candidate 1 pours it into, which the universal kitchen lacks
    assert smoothie.goal.describe() == "glass containing {banana, yogurt, blueberry, milk, mango}"
    served = [(r.recipe.id, x.why) for r in passing for x in r.repairs if x.what.startswith("serves ")]
    assert [i for i, _ in served] == ["00a9331933", "388ab3ba8c", "38f48cbd66"]  # the last two: the solver's choice
    assert all(w.endswith("the knowledge base's kitchen holds no glass, so the step takes none in") for _, w in served)
    assert sum(r.goal.container == "glass" or r.goal.label == "glass" for r in passing) == 13  # of the 14 drinks
    splits = sorted((m.label, m.name) for r in results for m in r.merges if m.reason == "split")
    assert len(splits) == 8 and ("butterthemixtosauce", "sauce") in splits
    refused = sorted((m.label, m.other) for r in results for m in r.merges if m.reason == "no split")
    assert len(refused) == 10 and ("avocadomilk", "avocado") in refused and sum(o is not None for _, o in refused) == 1
    states = {(m.label, m.name) for r in results for m in r.merges if m.reason in ("known state", "unknown state")}
    assert (len(states), sorted((a, b) for a, b in states if b != "(no state)")) == (47, [
        ("(milkywhite)", "(white)"), ("(roughlychopped)", "(chopped)"), ("(smallpieces)", "(pieces)"),
        ("(sugarpowder)", "(powder)"), ("(thickliquid)", "(thick liquid)"), ("(wholeleaf)", "(leaf)")])
    assert ("watercress", "watercres", "spelling") in {(m.label, m.name, m.reason) for m in salad.merges}


@pytest.mark.slow
def test_the_commands_of_docs_llm_trees_consolidate_section_run(tmp_path, run, monkeypatch) -> None:
    import re
    import shlex

    need_shared()
    text = (REPO / "docs" / "llm-trees.md").read_text(encoding="utf-8").split("\n# One tree from the candidates")[1]
    commands = [line for block in re.findall(r"^```sh\n(.*?)^```", text, flags=re.DOTALL | re.MULTILINE) for line in block.splitlines() if line.strip()]
    assert len(commands) == 5
    (tmp_path / "shared").symlink_to(SHARED)
    work = tmp_path / "clone"
    work.mkdir()
    monkeypatch.chdir(work)
    outputs = []
    for command in commands:
        program, *args = shlex.split(command, comments=True)
        assert program == ".venv/bin/foonkb"
        result = run(*args)
        assert result.exit_code == (1 if "(exit 1)" in command else 0), (command, result.output)
        outputs.append(result)
    assert json.loads((work / "salad.json").read_text())["verdict"]["passes_check"] is True
    assert outputs[3].stdout.splitlines()[-1] == "replays"
    rows = [line for line in outputs[4].stdout.splitlines() if line.startswith("| ") and "recipe" not in line and "---" not in line]
    assert len(rows) == 18 and sum(" yes " in row for row in rows) == 17
    assert (work / "consolidated" / "summary.csv").is_file()


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_folder_of_candidates_writes_a_tree_each_and_a_summary(db, tmp_path, run) -> None:
    trees, recipes = tmp_path / "trees", tmp_path / "recipes" / "salad"
    for k, candidate in enumerate(CANDIDATES, start=1):
        (trees / str(k)).mkdir(parents=True)
        _write(trees / str(k), "r.json", candidate)
    (trees / "1" / "lost.json").write_text("[]", encoding="utf-8")  # a tree with no recipe: left out
    recipes.mkdir(parents=True)
    _write(recipes, "r.json", RECIPE)
    out = tmp_path / "out"
    result = run("consolidate", trees, "--recipes", tmp_path / "recipes", "--db", db, "-f", "json", "-o", out)
    assert result.exit_code == 1  # one tree left out
    assert result.stderr.splitlines() == [f"foonkb: {trees / '1' / 'lost.json'}: no recipe lost.json under {tmp_path / 'recipes'} (left out)"]
    assert sorted(p.name for p in out.iterdir()) == ["r.json", "summary.csv"]
    assert [s["source"] for s in json.loads((out / "r.json").read_text())["steps"]] == [
        "candidates 1, 3", "candidate 1", "candidate 2", "candidate 1",
    ]
    assert (out / "summary.csv").read_text().splitlines() == [
        ("recipe,type,candidates,readable,candidates passing check,consolidated passes,steps,from candidates,"
        "from the FOON,added,repairs,lost,proven optimal"),
        "r,salad,3,3,0,yes,4,4,0,0,0,\"\",yes",
    ]
    assert "wrote 2 file(s)" in result.stdout
    refused = run("consolidate", trees, "--db", db)
    assert refused.exit_code == 2 and "--recipes" in refused.stderr


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_check_without_hints_reusing_the_transition_model_finds_the_same_defects(kb, tmp_path) -> None:
    from foonkb.llm.check import check_candidates, read_candidate

    recipe, candidates = _files(tmp_path)
    read = [read_candidate(p, recipe) for p in candidates]
    first = check_candidates(kb.con, read)
    again = check_candidates(kb.con, read, hints=False, same_kb=True)
    assert [[(d.rule, d.step) for d in c.defects] for c in first] == [[(d.rule, d.step) for d in c.defects] for c in again]
    assert any(d.hint for c in first for d in c.defects) and not any(d.hint for c in again for d in c.defects)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_folder_tells_a_recipe_without_ingredients_and_goes_on(db, tmp_path, run) -> None:
    trees, recipes = tmp_path / "trees", tmp_path / "recipes"
    (trees / "1").mkdir(parents=True)
    recipes.mkdir()
    _write(trees / "1", "r.json", [SLICE, PLACE, MIX, POUR])
    _write(trees / "1", "e.json", [SLICE])
    _write(recipes, "r.json", RECIPE)
    empty = _write(recipes, "e.json", {"id": "e", "type": "salad", "ingredients": []})
    out = tmp_path / "out"
    result = run("consolidate", trees, "--recipes", recipes, "--db", db, "-o", out)
    assert result.exit_code == 1
    assert result.stderr.splitlines() == [f"foonkb: {empty}:4: recipe lists no ingredients: there is nothing to consolidate (left out)"]
    assert sorted(p.name for p in out.iterdir()) == ["r.txt", "summary.csv"]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_cheaper_motion_is_preferred_among_candidates_that_agree_as_much(kb, tmp_path) -> None:
    recipe, candidates = _files(tmp_path)
    pour_it = {**MIX, "motion_node": "pour"}  # makes the same salad, by another motion the KB knows
    other = _write(tmp_path, "c4.json", [pour_it, SERVE])
    given = [candidates[0], candidates[1], other]
    assert kb.consolidate(recipe, *given).steps[2].source == "candidate 2"  # equal costs: the first
    costs = _write(tmp_path, "costs.json", {"mix": 0.9, "pour": 0.1, "slice": 0.5, "pick-and-place": 0.2})
    cheaper = kb.consolidate(recipe, *given, motion_cost=costs)
    assert (cheaper.steps[2].motion, cheaper.steps[2].source) == ("pour", "candidate 3")
    bad = _write(tmp_path, "bad-costs.json", ["mix"])
    with pytest.raises(FoonkbError, match=r"bad-costs.json:1: expected an object of motion: cost"):
        kb.consolidate(recipe, *given, motion_cost=bad)


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_step_left_with_nothing_to_take_in_is_dropped_and_no_dish_is_no_tree(kb, tmp_path) -> None:
    recipe, _ = _files(tmp_path)
    odd = [{"input_nodes": [_object("xyz")], "motion_node": "slice", "output_nodes": [_object("abc")]}]
    result = kb.consolidate(recipe, _write(tmp_path, "odd.json", odd))
    assert not result.steps and not result.replays and not result.passes and result.verdict == "no tree"
    assert [r.text() for r in result.repairs] == [
        "step 1: drops the input xyz: no step makes it, the kitchen does not hold it and the recipe does not list it",
        "drops step 1 of candidate 1 (slice): nothing it takes in is at hand",
    ]
    assert result.lost == ["tomato", "salt"]
