"""A JSON integer longer than Python converts (4,300 digits) is one line with FILE:LINE (issue 45, 5).

json raised a bare ValueError for it ("Exceeds the limit (4300 digits) for integer string
conversion"), a traceback in every command that read JSON. Every JSON text foonkb reads now goes
through foonkb.foon.json_form.decode_json, which turns it into a JSONDecodeError at its line."""

from __future__ import annotations

import json
import shutil

import pytest
from conftest import DATA
from test_adapt import kb_path, kitchen_folder, write_recipe  # noqa: F401 (fixtures)

from foonkb.foon.json_form import LongIntegerError, decode_json

BIG = "1" * 5000
TOO_LONG = "an integer of 5000 digits (at most 4300 are read)"


def test_decode_json_names_the_line_of_the_long_integer_not_of_digits_in_a_string():
    text = '{"a": "' + "2" * 5000 + '",\n "b": [1.5, -' + BIG + "]}"
    with pytest.raises(LongIntegerError) as raised:
        decode_json(text)
    assert (raised.value.lineno, raised.value.msg) == (2, TOO_LONG)
    assert decode_json('{"n": ' + "1" * 4300 + "}") == {"n": int("1" * 4300)}  # at the limit: read
    assert decode_json("[1." + BIG + "]")[0] == pytest.approx(1.111111)  # a fraction is a float: read


@pytest.fixture
def data(tmp_path):
    folder = tmp_path / "data"
    shutil.copytree(DATA, folder)
    return folder


def one_line(result, where: str) -> None:
    assert result.exit_code == 1
    assert result.output.splitlines()[-1] == f"foonkb: {where}: invalid JSON: {TOO_LONG}"
    assert "Traceback" not in result.output


@pytest.mark.slow  # three loads: over 0.7 s
def test_load_of_a_kitchen_goals_and_subgraph_with_a_long_integer(run, data, tmp_path):
    kitchen = tmp_path / "kitchen.json"
    kitchen.write_text((data / "kitchen.json").read_text().replace('"container": null', f'"container": {BIG}', 1))
    line = next(n for n, text in enumerate(kitchen.read_text().splitlines(), 1) if BIG in text)
    one_line(run("load", data, "--db", tmp_path / "a.duckdb", "--kitchen", kitchen), f"{kitchen}:{line}")
    goals = tmp_path / "goals.json"
    goals.write_text((data / "goal_nodes.json").read_text().replace('"ingredients": []', f'"ingredients": [{BIG}]', 1))
    one_line(run("load", data, "--db", tmp_path / "b.duckdb", "--goals", goals), f"{goals}:7")
    salad = data / "recipes" / "salad.json"
    salad.write_text(salad.read_text().replace('"motion_node"', f'"n": {BIG}, "motion_node"', 1))
    line = next(n for n, text in enumerate(salad.read_text().splitlines(), 1) if BIG in text)
    one_line(run("load", data, "--db", tmp_path / "c.duckdb"), f"{salad}:{line}")
    assert not list(tmp_path.glob("*.duckdb"))  # nothing created


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_plan_validate_and_sql_param_with_a_long_integer(run, sample_derived_db, tmp_path):
    for goal in (f'{{"object_id": {BIG}}}', f'{{"label": "tea", "container": {BIG}}}'):
        result = run("plan", goal, "--db", sample_derived_db)
        assert result.exit_code == 1
        assert result.output == f"foonkb: goal: invalid JSON object: {TOO_LONG}\n"
    tree = json.loads(run("plan", "tea", "-f", "json", "--db", sample_derived_db).stdout)
    tree["steps"][0]["unit_id"] = 0
    text = json.dumps(tree, indent=2).replace('"unit_id": 0', f'"unit_id": {BIG}', 1)
    path = tmp_path / "tree.json"
    path.write_text(text)
    line = next(n for n, row in enumerate(text.splitlines(), 1) if BIG in row)
    one_line(run("validate", path, "--db", sample_derived_db), f"{path}:{line}")
    clean = tmp_path / "clean.json"
    clean.write_text(json.dumps(tree))
    result = run("validate", clean, "--db", sample_derived_db, "--goal", f'{{"label": "tea", "states": [{BIG}]}}')
    assert result.exit_code == 1 and result.output == f"foonkb: --goal: invalid JSON object: {TOO_LONG}\n"
    result = run("sql", "select $n as n", "--param", f"n={BIG}", "--db", sample_derived_db)
    assert result.exit_code == 1
    assert result.output == f"foonkb: --param n: {TOO_LONG}\n"


@pytest.mark.slow  # over 0.7 s here
def test_an_adapt_folder_reports_the_file_and_adapts_the_others(run, kb_path, tmp_path):  # noqa: F811
    recipes = tmp_path / "recipes"
    recipes.mkdir()
    write_recipe(recipes, "a.json", {"id": "a", "type": "omelette", "ingredients": [{"object": "egg", "state": "cracked"}]})
    (recipes / "b.json").write_text(f'{{"id": "b", "type": "omelette",\n "ingredients": [{{"object": "egg", "state": {BIG}}}]}}\n')
    out = tmp_path / "out"
    result = run("adapt", recipes, "--db", kb_path, "-o", out)
    assert result.exit_code == 1
    assert f"foonkb: {recipes / 'b.json'}:2: invalid JSON: {TOO_LONG}" in result.output
    assert "1 recipe file(s) left out" in result.output and "Traceback" not in result.output
    assert sorted(p.name for p in out.iterdir()) == ["a.txt", "recipes.csv", "summary.csv"]
    single = run("adapt", recipes / "b.json", "--db", kb_path)
    one_line(single, f"{recipes / 'b.json'}:2")


def test_the_api_says_so_for_a_goal_given_as_a_dict(sample_derived_db):
    """json.dumps of a dict goal raised the same bare ValueError."""
    import foonkb
    from foonkb.runtime.errors import FoonkbError

    with foonkb.connect(sample_derived_db, read_only=True) as kb:
        for goal in ({"object_id": 10**5000}, {"label": "tea", "container": 10**5000}):
            with pytest.raises(FoonkbError, match=r"^plan: goal: an integer of over 4300 digits \(at most 4300 are read\)$"):
                kb.plan(goal)
        with pytest.raises(FoonkbError, match="^goal: invalid JSON object: an integer of 5000 digits"):
            kb.plan('{"object_id": ' + BIG + "}")
