"""`foonkb check`: every defect of a task tree, by the rules of rules/check.dl (issue 43, item 1).

Each defect kind on a hand-made candidate over a tiny knowledge base; bad input in one line; and,
on the 68 language-model candidates of ../shared/foon/llm-trees against the universal FOON, the
figures docs/llm-trees.md states and a comparison with an independent replay written here.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest
from conftest import FOON, REPO, SHARED, need_shared
from tiny_kb import foon_object as _object

import foonkb
from foonkb.runtime.errors import FoonkbError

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
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "knife"}, {"label": "bowl"}]




# A candidate with no defect: the tomato sliced, then put into the bowl.
CLEAN = [
    {
        "input_nodes": [_object("tomato", ["whole"]), _object("knife")],
        "motion_node": "slice",
        "output_nodes": [_object("tomato", ["sliced"]), _object("knife")],
    },
    {
        "input_nodes": [_object("bowl"), _object("tomato", ["sliced"])],
        "motion_node": "pick-and-place",
        "output_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", ["sliced"], [], "bowl")],
    },
]


@pytest.fixture(scope="module")
def tiny(tmp_path_factory) -> Path:  # type: ignore[no-untyped-def]
    """A knowledge base of two units (slice a whole tomato, put the slices in a bowl), its kitchen
    a whole tomato, a knife and a bowl."""
    folder = tmp_path_factory.mktemp("tiny")
    (folder / "foon.txt").write_text(FOON_TEXT, encoding="utf-8")
    (folder / "kitchen.json").write_text(json.dumps(KITCHEN), encoding="utf-8")
    (folder / "utensils.txt").write_text("knife\nbowl\n", encoding="utf-8")
    return folder


@pytest.fixture(scope="module")
def kb(tiny):  # type: ignore[no-untyped-def]
    knowledge = foonkb.connect(tiny / "tiny.duckdb")
    knowledge.load(tiny)
    yield knowledge
    knowledge.close()


@pytest.fixture
def db(tiny, tmp_path) -> Path:  # type: ignore[no-untyped-def]
    """The same knowledge base in a file of its own, for the command (the module's stays open)."""
    from foonkb.loader import load

    path = tmp_path / "kb.duckdb"
    load([tiny / "foon.txt"], path, sidecars=_sidecars(tiny))
    return path


def _sidecars(folder: Path):  # type: ignore[no-untyped-def]
    from foonkb.loader import Sidecars

    return Sidecars(kitchen=folder / "kitchen.json", utensils=folder / "utensils.txt")


def _write(tmp_path: Path, name: str, data: object) -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(data, indent=1), encoding="utf-8")
    return path


def _recipe(tmp_path: Path, *labels: str) -> Path:
    return _write(tmp_path, "recipe.json", {"id": "r", "type": "salad", "ingredients": [{"object": x, "state": "whole"} for x in labels]})


def _lines(kb, tmp_path: Path, tree: object, *labels: str) -> list[str]:  # type: ignore[no-untyped-def]
    path = _write(tmp_path, "tree.json", tree)
    result = kb.check(path, _recipe(tmp_path, *labels) if labels else None)
    return [line.replace(str(tmp_path) + "/", "") for line in result.lines()]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_clean_candidate_has_no_defect(kb, tmp_path) -> None:
    assert _lines(kb, tmp_path, CLEAN, "tomato") == ["tree.json: 2 step(s), no defect"]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_an_object_nothing_made_nor_the_kitchen_holds(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[1]["input_nodes"].append(_object("onion", ["sliced"]))
    assert _lines(kb, tmp_path, tree, "tomato") == [
        ("tree.json:37: step 2 (pick-and-place): onion (sliced): used, but no earlier step makes it, the kitchen "
        "does not hold it and the recipe does not list it [used-unmade]"),
        "tree.json: 2 step(s), 1 defect(s)",
    ]


@pytest.mark.slow  # three checks, 0.3 s each
def test_the_cook_brings_a_listed_ingredient_in_a_known_state_but_not_unlisted(kb, tmp_path) -> None:
    # (a state no object of the knowledge base is in, such as chopped here, is unknown:
    # tests/test_check_unknown_state.py)
    tree = [{
        "input_nodes": [_object("bowl"), _object("onion", ["whole"])],
        "motion_node": "pick-and-place",
        "output_nodes": [_object("bowl", [], ["onion"]), _object("onion", ["whole"], [], "bowl")],
    }]
    assert _lines(kb, tmp_path, tree, "onion") == ["tree.json: 1 step(s), no defect"]
    assert _lines(kb, tmp_path, tree) == [  # without the recipe nobody brings it
        ("tree.json:2: step 1 (pick-and-place): onion (whole): used, but no earlier step makes it and the "
        "kitchen does not hold it (no recipe given) [used-unmade]"),
        "tree.json: 1 step(s), 1 defect(s)",
    ]
    tree[0]["input_nodes"][1]["ingredients"] = ["salt"]  # a mixture is no ingredient the cook brings
    assert _lines(kb, tmp_path, tree, "onion")[0].startswith(
        "tree.json:2: step 1 (pick-and-place): onion (whole) containing {salt}: used, but"
    )


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_step_uses_what_only_a_later_step_makes(kb, tmp_path) -> None:
    tree = [CLEAN[1], CLEAN[0]]
    lines = _lines(kb, tmp_path, tree)
    assert lines[0] == (
        "tree.json:2: step 1 (pick-and-place): tomato (sliced): used, but no earlier step makes it and the "
        "kitchen does not hold it (no recipe given) [used-unmade]"
    )
    assert lines[-1] == "tree.json: 2 step(s), 1 defect(s)"


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_label_spelled_as_a_known_one_but_for_a_plural_says_did_you_mean(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[1]["input_nodes"].append(_object("tomatoes", ["whole"]))
    assert _lines(kb, tmp_path, tree)[0].endswith("(no recipe given); did you mean tomato? [used-unmade]")


def test_the_utensil_rule_spares_the_utensil_an_ingredient_stands_for(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    step = {
        "input_nodes": [_object("bowl", [], ["tomato"]), _object("tomato", ["sliced"], [], "bowl")],
        "motion_node": "pick-and-place",
        "output_nodes": [_object("tomato", ["sliced"], [], "bowl")],
    }
    # The bowl holding the tomato is stood for by the tomato in the bowl: not needed, so no defect
    # even though no step made that bowl in step 3's place; the tomato in the bowl is made by step 2.
    step["input_nodes"][0] = _object("bowl", [], ["onion"])
    step["input_nodes"].append(_object("onion", [], [], "bowl"))
    tree.append(step)
    lines = _lines(kb, tmp_path, tree)
    assert [line for line in lines if "step 3" in line] == [
        ("tree.json:74: step 3 (pick-and-place): onion in [bowl]: used, but no earlier step makes it and the "
        "kitchen does not hold it (no recipe given) [used-unmade]"),
    ]


def test_an_ingredient_no_input_brought(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[1]["output_nodes"][0] = _object("bowl", [], ["tomato", "vinegar"])
    assert _lines(kb, tmp_path, tree) == [
        ("tree.json:37: step 2 (pick-and-place): bowl containing {tomato, vinegar}: holds vinegar, which no input "
        "of the step brings [not-brought]"),
        "tree.json: 2 step(s), 1 defect(s)",
    ]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_mixture_made_at_the_step_brings_its_name(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[1]["output_nodes"] = [_object("bowl", [], ["salsa"]), _object("salsa", ["mixed"], ["tomato"], "bowl")]
    assert _lines(kb, tmp_path, tree) == ["tree.json: 2 step(s), no defect"]


@pytest.mark.slow  # two checks
def test_a_food_mixture_carries_what_it_held_at_an_earlier_step(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[1]["output_nodes"] = [_object("bowl", [], ["salsa"]), _object("salsa", ["mixed"], ["tomato"], "bowl")]
    tree.append({
        "input_nodes": [_object("bowl", [], ["salsa"]), _object("salsa", ["mixed"], [], "bowl")],
        "motion_node": "pick-and-place",
        "output_nodes": [_object("salsa", ["mixed"], ["tomato"], "plate")],
    })
    # The salsa in the bowl names no ingredient, but at step 2 the salsa held the tomato.
    assert [line for line in _lines(kb, tmp_path, tree) if "not-brought" in line] == []
    tree[1]["output_nodes"][1] = _object("salsa", ["mixed"], [], "bowl")  # now nothing says so
    assert [line for line in _lines(kb, tmp_path, tree) if "not-brought" in line] == [
        ("tree.json:74: step 3 (pick-and-place): salsa (mixed) containing {tomato} in [plate]: holds tomato, "
        "which no input of the step brings [not-brought]"),
    ]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_state_change_the_knowledge_base_never_saw(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[0]["output_nodes"][0] = _object("tomato", ["mashed"])
    tree[1]["input_nodes"][1] = _object("tomato", ["mashed"])
    tree[1]["output_nodes"][1] = _object("tomato", ["mashed"], [], "bowl")
    assert _lines(kb, tmp_path, tree) == [
        ("tree.json:2: step 1 (slice): tomato (mashed): turns tomato from whole into mashed, which no unit of the "
        "knowledge base does to tomato [unseen-state-change]"),
        "tree.json: 2 step(s), 1 defect(s)",
    ]


@pytest.mark.slow  # three checks, 0.3 s each
def test_a_motion_the_knowledge_base_does_not_know(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[0]["motion_node"] = "julienne"
    assert _lines(kb, tmp_path, tree) == [
        "tree.json:2: step 1 (julienne): motion 'julienne': no unit of the knowledge base does it [unknown-motion]",
        "tree.json: 2 step(s), 1 defect(s)",
    ]
    tree[0]["motion_node"] = "Slices"
    assert _lines(kb, tmp_path, tree)[0].endswith("does it; did you mean slice? [unknown-motion]")


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_listed_ingredient_that_never_reaches_the_dish(kb, tmp_path) -> None:
    assert _lines(kb, tmp_path, CLEAN, "tomato", "basil") == [
        "tree.json: the dish: basil: listed in the recipe, never reaches the dish [never-reaches]",
        "tree.json: 2 step(s), 1 defect(s)",
    ]


@pytest.mark.slow  # three checks, 0.3 s each
def test_an_ingredient_reaches_the_dish_through_a_mixture_in_it(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[1]["output_nodes"] = [_object("bowl", [], ["salsa"]), _object("salsa", ["mixed"], ["tomato"], "bowl")]
    tree.append({
        "input_nodes": [_object("bowl", [], ["salsa"]), _object("salsa", ["mixed"], ["tomato"], "bowl")],
        "motion_node": "pick-and-place",
        "output_nodes": [_object("bowl", [], ["salsa"])],
    })
    assert _lines(kb, tmp_path, tree, "tomato") == ["tree.json: 3 step(s), no defect"]
    assert _lines(kb, tmp_path, tree, "tomatoes")[0] == (
        "tree.json: the dish: tomatoes: listed in the recipe, never reaches the dish; did you mean tomato? [never-reaches]"
    )


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_facts_and_defects_are_relations_sql_can_ask_about(kb, tmp_path) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[0]["motion_node"] = "julienne"
    tree[1]["output_nodes"][0] = _object("bowl", [], ["tomato", "vinegar"])
    _lines(kb, tmp_path, tree, "tomato", "basil")
    assert kb.sql("select rule, step, detail from check_defects order by all").fetchall() == [
        ("never-reaches", None, "basil"), ("not-brought", 2, "vinegar"), ("unknown-motion", 1, "julienne"),
    ]
    assert kb.sql("select count(*) from check_steps").fetchall() == [(2,)]
    assert kb.sql("select label from check_listed order by label").fetchall() == [("basil",), ("tomato",)]
    assert kb.sql(
        "select t.label, t.from, t.to from check_kb_transition t order by all"
    ).fetchall() == [("tomato", "whole", "sliced")]


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_the_command_prints_the_defects_and_exits_1(db, tmp_path, run) -> None:
    tree = copy.deepcopy(CLEAN)
    tree[0]["motion_node"] = "julienne"
    path = _write(tmp_path, "tree.json", tree)
    result = run("check", path, "--db", db)
    assert result.exit_code == 1
    assert result.output.splitlines() == [
        f"{path}:2: step 1 (julienne): motion 'julienne': no unit of the knowledge base does it [unknown-motion]",
        f"{path}: 2 step(s), 1 defect(s)",
    ]
    clean = _write(tmp_path, "clean.json", CLEAN)
    result = run("check", clean, "--recipe", _recipe(tmp_path, "tomato"), "--db", db)
    assert (result.exit_code, result.output) == (0, f"{clean}: 2 step(s), no defect\n")


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(
    ("content", "message"),
    [
        ('{"a": 1}', 'a task tree must be a list of units or an object with "steps"'),
        ("[1, 2]", "a functional unit must be a JSON object"),
        ('[{"input_nodes": [], "motion_node": "cut"}]', "functional unit lacks output_nodes"),
        ('[{"input_nodes": [{"label": "x", "liquid": "water"}], "motion_node": "cut", "output_nodes": []}]',
         "unknown object field(s): liquid"),
        ("[]", "holds no functional unit: there is nothing to check"),
        ("[", "invalid JSON: Expecting value"),
    ],
)
def test_a_tree_that_is_not_foon_json_is_one_line_naming_the_file(kb, db, tmp_path, run, content, message) -> None:
    path = tmp_path / "bad.json"
    path.write_text(content, encoding="utf-8")
    result = run("check", path, "--db", db)
    assert result.exit_code == 1 and result.stdout == ""
    (line,) = result.stderr.splitlines()
    assert line.startswith(f"foonkb: {path}") and line.endswith(message)
    with pytest.raises(FoonkbError, match=r"^" + str(path)):
        kb.check(path)


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(
    ("recipe", "message"),
    [
        ({"id": "r", "type": "salad", "ingredients": []}, "4: recipe lists no ingredients: there is nothing to check"),
        ({"id": "r", "type": "salad"}, '1: recipe has no "ingredients" list'),
    ],
)
def test_a_recipe_without_ingredients_is_one_line_naming_the_file(db, tmp_path, run, recipe, message) -> None:
    tree = _write(tmp_path, "tree.json", CLEAN)
    path = _write(tmp_path, "recipe.json", recipe)
    result = run("check", tree, "--recipe", path, "--db", db)
    assert result.exit_code == 1
    assert result.stderr.splitlines() == [f"foonkb: {path}:{message}"]


# ---- the 68 candidates, against the universal FOON --------------------------------------------

LLM = FOON / "llm-trees"
FIELDS = {"label", "states", "ingredients", "container"}


def _recipes() -> dict[str, Path]:
    return {p.stem: p for p in (FOON / "recipe1m").glob("*/*.json")}


def _trees() -> list[Path]:
    return sorted((LLM / "trees").glob("*/*.json"))


@pytest.fixture(scope="module")
def checked(universal_db):  # type: ignore[no-untyped-def]
    """check on every candidate that reads as FOON JSON, in one evaluation; the others' errors."""
    import duckdb

    from foonkb.llm.check import check_candidates, read_candidate

    need_shared()
    recipes = _recipes()
    candidates, refused = [], {}
    for path in _trees():
        try:
            candidates.append(read_candidate(path, recipes[path.stem]))
        except FoonkbError as error:
            refused[str(path)] = str(error)
    con = duckdb.connect(str(universal_db), read_only=True)
    try:
        yield {c.tree: c for c in check_candidates(con, candidates)}, refused, con
    finally:
        con.close()


def test_no_candidate_passes_check_against_the_universal_foon(checked) -> None:
    results, refused, _ = checked
    assert len(results) + len(refused) == 68
    assert sorted(Path(p).relative_to(LLM / "trees").as_posix() + ": " + e.split(": ", 1)[1] for p, e in refused.items()) == [
        "1/1c134d8bda.json: unknown object field(s): blueberry, water",
        "3/1c134d8bda.json: unknown object field(s): liquid",
        "5/08f04b3cb4.json: functional unit lacks input_nodes",
        "5/19d03d9e2b.json: functional unit lacks motion_node, output_nodes",
    ]
    assert sum(r.ok for r in results.values()) == 0
    counts: dict[str, int] = {}
    trees: dict[str, int] = {}
    for result in results.values():
        for rule in {d.rule for d in result.defects}:
            trees[rule] = trees.get(rule, 0) + 1
        for defect in result.defects:
            counts[defect.rule] = counts.get(defect.rule, 0) + 1
    assert counts == {"used-unmade": 546, "unseen-state-change": 128, "not-brought": 56, "never-reaches": 67, "unknown-motion": 27,
                      "from-nothing": 6, "unknown-state": 68}
    assert trees == {"used-unmade": 64, "unseen-state-change": 54, "not-brought": 24, "never-reaches": 36, "unknown-motion": 25,
                     "from-nothing": 5, "unknown-state": 36}
    assert min(len(r.defects) for r in results.values()) == 4
    # 234 of the used-unmade: a listed food the cook does not bring so (processed, or in a container)
    assert sum(d.detail == "listed" for r in results.values() for d in r.defects if d.rule == "used-unmade") == 234
    assert sum(1 for r in results.values() for d in r.defects if d.hint) == 86  # "did you mean"
    unknown = [d.detail for r in results.values() for d in r.defects if d.rule == "unknown-state"]
    assert (len(set(unknown)), unknown.count("ripe")) == (24, 24)


def test_the_issues_example_cherries_halved_used_at_the_first_step(checked) -> None:
    results, _, _ = checked
    result = results[str(LLM / "trees/1/02598df179.json")]
    assert result.lines()[-1] == f"{result.tree}: 9 step(s), 40 defect(s)"
    assert f"{result.tree}:2: step 1 (pick-and-place): cherries (halved) in [bowl]: used, but no earlier step makes it, " \
        "the kitchen does not hold it and the recipe does not list it; did you mean cherry? [used-unmade]" in result.lines()
    vinegar = results[str(LLM / "trees/1/033ad64d65.json")]
    assert vinegar.lines()[-1] == f"{vinegar.tree}: 14 step(s), 34 defect(s)"  # docs/llm-trees.md's example, "in brief"
    assert f"{vinegar.tree}:290: step 8 (mix): butterthemixtosauce (liquid, mixture) containing {{butter, vinegar}} in [bowl]: " \
        "holds vinegar, which no input of the step brings [not-brought]" in vinegar.lines()


def _key(obj: dict) -> tuple:  # type: ignore[type-arg]
    """Identity, as ../shared/docs/reference-semantics.md defines it, from the JSON as written."""
    def name(text: str) -> str:
        return text.strip().lower()

    states = frozenset(name(s) for s in obj.get("states") or [] if name(s))
    ingredients = tuple(sorted(name(i) for i in obj.get("ingredients") or [] if name(i)))
    container = name(obj["container"]) if obj.get("container") else None
    return (name(obj["label"]), states, ingredients, container or None)


def _replay(tree: list, listed: dict[str, set[str]], kitchen: set, utensils: set[str], processed: set[str],  # type: ignore[type-arg]
            kb_states: set[str]) -> set[tuple]:  # type: ignore[type-arg]
    """The independent replay: (rule, step, object key, ingredient) of every used-before-made,
    not-brought and never-reaches defect, in plain Python over the JSON. The cook brings a single
    food the recipe lists (``listed``: label -> the states it lists), in no container, each of its
    states one the recipe lists for it, or one of the knowledge base's ``kb_states`` that is no
    ``processed`` state, or one the kitchen holds the food in. An ingredient is brought when an input is it or holds it, or holds a food mixture that held
    it at an earlier step, or when the step makes a food of that name."""
    forms = {(label, s) for label, states, ingredients, _ in kitchen if not ingredients and label not in utensils for s in states}
    known_states = kb_states | {s for _, held, _, _ in kitchen for s in held}
    defects = set()
    made: set = set()  # type: ignore[type-arg]
    known: dict[str, set[str]] = {}  # what each food mixture held at some earlier step
    for number, unit in enumerate(tree, start=1):
        inputs = [_key(o) for o in unit["input_nodes"]]
        outputs = [_key(o) for o in unit["output_nodes"]]
        for label, states, ingredients, container in inputs:
            key = (label, states, ingredients, container)
            stood_for = label in utensils and len(ingredients) == 1 and any(
                other[0] == ingredients[0] and other[3] == label for other in inputs
            )
            brought = label in listed and not ingredients and container is None and all(
                s in listed[label] or (s not in processed and s in known_states) or (label, s) in forms for s in states)
            if not (stood_for or key in made or key in kitchen or brought):
                defects.add(("used-unmade", number, key, None))
        came = {o[0] for o in inputs} | {x for o in inputs for x in o[2]}
        while True:
            more = {x for m in came for x in known.get(m, ())} - came
            if not more:
                break
            came |= more
        came |= {o[0] for o in outputs}
        for key in outputs:
            for x in key[2]:
                if x not in came:
                    defects.add(("not-brought", number, key, x))
        made |= {o for o in outputs if o[1] or o[2] or o[3]}
        for o in inputs + outputs:
            if o[0] not in utensils:
                known.setdefault(o[0], set()).update(o[2])
    dish = [o for o in (_key(x) for x in tree[-1]["output_nodes"]) if o[1] or o[2] or o[3]]
    reached = {o[0] for o in dish} | {x for o in dish for x in o[2]}
    everything = [_key(o) for unit in tree for o in unit["output_nodes"]]
    grew = True
    while grew:
        more = {x for o in everything if o[0] in reached for x in o[2]} - reached
        reached |= more
        grew = bool(more)
    defects |= {("never-reaches", None, None, x) for x in set(listed) - reached}
    return defects


def test_check_finds_every_defect_an_independent_replay_finds(checked) -> None:
    results, refused, con = checked
    recipes = _recipes()
    processed = {s for (s,) in con.execute("select distinct \"to\" from check_kb_transition where \"from\" <> ''").fetchall()}
    states = {s for (s,) in con.execute("select distinct state from object_states").fetchall()}  # the units' objects
    kitchen = {_key(o) for o in json.loads((FOON / "universal/kitchen.json").read_text(encoding="utf-8"))}
    utensils = {line.strip().lower() for line in (FOON / "universal/utensils.txt").read_text(encoding="utf-8").splitlines() if line.strip()}
    compared = 0
    for path in _trees():
        tree = json.loads(path.read_text(encoding="utf-8"))
        well_formed = all(
            set(unit) == {"input_nodes", "motion_node", "output_nodes"}
            and all(set(o) <= FIELDS for side in ("input_nodes", "output_nodes") for o in unit[side])
            for unit in tree
        )
        assert well_formed == (str(path) not in refused), path
        if not well_formed:
            continue
        listed: dict[str, set[str]] = {}
        for i in json.loads(recipes[path.stem].read_text(encoding="utf-8"))["ingredients"]:
            listed.setdefault(i["object"].strip().lower(), set()).update([i["state"].strip().lower()] if i.get("state") else [])
        independent = _replay(tree, listed, kitchen, utensils, processed, states)
        found = {
            (d.rule, d.step, d.object.key if d.object is not None else None, d.detail if d.rule != "used-unmade" else None)
            for d in results[str(path)].defects
            if d.rule in ("used-unmade", "not-brought", "never-reaches")
        }
        assert independent <= found, (path, sorted(independent - found, key=str))
        assert found == independent, (path, sorted(found - independent, key=str))  # and nothing more
        compared += len(independent)
    assert compared == 546 + 56 + 67


def test_the_transition_model_against_the_labs(checked) -> None:
    _, _, con = checked
    ours = set(con.execute("select label, \"from\", \"to\" from check_kb_transition").fetchall())
    assert (len(ours), len({label for label, _, _ in ours})) == (582, 177)
    pairs = {(a, b) for _, a, b in ours}
    both = {(a, b) for a, b in pairs if a and b}
    assert (len(pairs), len(both)) == (308, 216)
    lab = json.loads((LLM / "physical_state_transitions.json").read_text(encoding="utf-8"))
    lab_pairs = {(s[i], s[i + 1]) for s in lab for i in range(len(s) - 1)}
    assert (len(lab), len(lab_pairs)) == (330, 359)
    assert len(both & lab_pairs) == len(pairs & lab_pairs) == 135
    lab_states = {s for sequence in lab for s in sequence}
    our_states = {s for pair in pairs for s in pair if s}
    assert (len(lab_states), len(our_states), len(lab_states & our_states)) == (140, 122, 114)
    chopped = {label for label, a, b in ours if (a, b) == ("whole", "chopped")}
    assert len(chopped) == 19 and {"carrot", "onion", "strawberry"} <= chopped and "spinach" not in chopped
    assert ("whole", "chopped") in lab_pairs
    # The state changes the 64 candidates' steps make: which each model accepts.
    changes = set(con.execute("select label, \"from\", \"to\" from check_step_change").fetchall())
    assert len(changes) == 83
    assert sum(c in ours for c in changes) == 2
    assert sum((a, b) in lab_pairs for _, a, b in changes) == 15


@pytest.mark.slow  # loads the universal FOON
def test_the_commands_of_docs_llm_trees_run(tmp_path, run, monkeypatch) -> None:
    import re
    import shlex

    need_shared()
    text = (REPO / "docs" / "llm-trees.md").read_text(encoding="utf-8")
    text = text.split("\n# One tree from the candidates")[0]  # consolidate's: tests/test_consolidate.py
    commands = [line for block in re.findall(r"^```sh\n(.*?)^```", text, flags=re.DOTALL | re.MULTILINE) for line in block.splitlines() if line.strip()]
    assert len(commands) == 5  # the last: the example of "check and consolidate in brief"
    (tmp_path / "shared").symlink_to(SHARED)
    work = tmp_path / "clone"
    work.mkdir()
    (work / "rules").symlink_to(REPO / "rules")
    monkeypatch.chdir(work)
    outputs = []
    for command in commands:
        program, *args = shlex.split(command, comments=True)
        assert program == ".venv/bin/foonkb"
        result = run(*args)
        assert result.exit_code == (1 if "(exit 1)" in command else 0), (command, result.output)
        outputs.append(result.stdout)
    assert outputs[1].splitlines()[-1].endswith("02598df179.json: 9 step(s), 40 defect(s)")
    assert "(17 rows)" in outputs[3]
    assert outputs[4].splitlines()[-1].endswith("033ad64d65.json: 14 step(s), 34 defect(s)")


def test_the_planners_own_trees_break_only_where_the_foons_units_do(universal_derived_db, tmp_path) -> None:
    """Every tree the planner makes replays from the kitchen with the knowledge base's own units:
    check finds nothing used unmade, no unseen state change, no unknown motion. What it does find
    is in the FOON's units as written: pulp out of a strainer that no input brought."""
    import duckdb

    from foonkb.llm.check import check_candidates, read_candidate

    kb = foonkb.connect(duckdb.connect(str(universal_derived_db), read_only=True))
    answers = [a for a in kb.plan_many() if a.status == "valid"]
    assert len(answers) == 23
    candidates = []
    for answer in answers:
        path = tmp_path / f"{len(candidates)}.json"
        path.write_text(answer.json_text(), encoding="utf-8")
        candidates.append(read_candidate(path))
    defects = [d for result in check_candidates(kb.con, candidates) for d in result.defects]
    assert {d.rule for d in defects} == {"not-brought"}
    found = {(d.object.describe(), d.detail) for d in defects}
    assert (len(defects), len(found)) == (32, 29)
    assert ("strainer containing {pulp} in [bowl]", "pulp") in found
    assert (("beef stroganoff containing {beef, onion, cognac, beef stock, mushroom, garlic, thyme, sour cream, "
            "mustard, thyme, pasta} in [plate]"), "beef") in found
    kb.con.close()
