"""Bad input: one line `FILE:LINE: what is wrong`, non-zero exit, no traceback, database unchanged."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest
from conftest import DATA
from hypothesis import given, settings
from hypothesis import strategies as st

GOOD = "//\nO\tonion\nS\twhole\nO\tknife\nM\tchop\nO\tonion\nS\tchopped\n//\n"

BAD_TEXT = {
    "unknown tag": ("//\nO\tonion\nX\twhat\nM\tchop\nO\tonion\n//\n", 3, "unknown line tag 'X'"),
    "no motion": ("//\nO\tonion\nS\twhole\nO\tknife\n//\n", 2, "block has no motion"),
    "two motions": ("//\nO\tonion\nM\tchop\nO\tonion\nM\tcut\nO\tonion\n//\n", 5, "second motion in one block"),
    "S before O": ("//\nS\twhole\nO\tonion\nM\tchop\nO\tonion\n//\n", 2, "S line before any O line"),
    "S right after M": ("//\nO\tonion\nM\tchop\nS\tchopped\n//\n", 4, "S line before any O line after the motion"),
    "empty label": ("//\nO\t \nM\tchop\nO\tonion\n//\n", 2, "empty object label"),
    "unterminated brace": ("//\nO\tbowl\nS\tcontains\t{onion,salt\nM\tmix\nO\tbowl\n//\n", 3, "unterminated '{'"),
    "unterminated bracket": ("//\nO\tonion\nS\tin\t[bowl\nM\tchop\nO\tonion\n//\n", 3, "unterminated '['"),
    "no text after tag": ("//\nO\nM\tchop\nO\tonion\n//\n", 2, "O line has no text after its tag"),
}


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture
def loaded_db(tmp_path, run):
    good = tmp_path / "good.txt"
    good.write_text(GOOD)
    db = tmp_path / "kb.duckdb"
    result = run("load", good, "--db", db)
    assert result.exit_code == 0, result.output
    return db


def assert_one_line_error(result, expected: str) -> None:
    """``expected`` is ``PLACE: words``: the line names PLACE first, then contains the words."""
    assert result.exit_code == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    place, _, words = expected.rpartition(": ")
    if place:
        assert lines[0].startswith(f"foonkb: {place}: "), lines[0]
    assert words in lines[0]
    assert "Traceback" not in result.output + result.stderr


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("case", sorted(BAD_TEXT))
def test_bad_foon_text(case, tmp_path, run, loaded_db):
    text, line, message = BAD_TEXT[case]
    bad = tmp_path / "bad.txt"
    bad.write_text(text)
    before = digest(loaded_db)
    result = run("load", bad, "--db", loaded_db)
    assert_one_line_error(result, f"{bad}:{line}: {message}")
    assert digest(loaded_db) == before


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_non_utf8_file(tmp_path, run, loaded_db):
    bad = tmp_path / "latin1.txt"
    bad.write_bytes(GOOD.encode() + "O\tcr\xe8me\n".encode("latin-1"))
    before = digest(loaded_db)
    assert_one_line_error(run("load", bad, "--db", loaded_db), f"{bad}:9: not UTF-8")
    assert digest(loaded_db) == before


def test_missing_file(tmp_path, run, loaded_db):
    before = digest(loaded_db)
    assert_one_line_error(run("load", tmp_path / "nope.txt", "--db", loaded_db), f"{tmp_path / 'nope.txt'}: no such file")
    assert digest(loaded_db) == before


def test_bad_file_never_creates_a_database(tmp_path, run):
    bad = tmp_path / "bad.txt"
    bad.write_text(BAD_TEXT["no motion"][0])
    db = tmp_path / "new.duckdb"
    assert run("load", bad, "--db", db).exit_code == 1
    assert not db.exists()


BAD_JSON = {
    "subgraph not a list": ('{"input_nodes": []}', 1, "a JSON subgraph must be a list"),
    "unit lacks motion": ('[\n  {"input_nodes": [], "output_nodes": []}\n]', 2, "lacks motion_node"),
    "object not a dict": ('[\n {"input_nodes": [\n  "onion"\n ], "motion_node": "chop", "output_nodes": []}\n]', 2, "expected an object"),
    "label not a string": ('[\n {"input_nodes": [\n  {"label": 3}\n ], "motion_node": "chop", "output_nodes": []}\n]', 3, "no \"label\" string"),
    "states not strings": ('[{"input_nodes": [],\n "motion_node": "chop",\n "output_nodes": [{"label": "a", "states": [1]}]}]', 3, "\"states\" must be a list of strings"),
    "syntax": ('[\n {"input_nodes": [,]}\n]', 2, "invalid JSON"),
}


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("case", sorted(BAD_JSON))
def test_bad_json_subgraph(case, tmp_path, run, loaded_db):
    text, line, message = BAD_JSON[case]
    bad = tmp_path / "bad.json"
    bad.write_text(text)
    before = digest(loaded_db)
    assert_one_line_error(run("load", bad, "--db", loaded_db), f"{bad}:{line}: {message}")
    assert digest(loaded_db) == before


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("option", ["--kitchen", "--goals"])
@pytest.mark.parametrize(
    "text,line,message",
    [
        ('{"label": "knife"}', 1, "file must be a JSON list of objects"),
        ('[\n  {"label": "knife"},\n  "spoon"\n]', 1, "expected an object with a label"),
        ('[\n  {"label": "knife"},\n  {"states": []}\n]', 3, "no \"label\" string"),
        # an error inside an item names the line of the value at fault, not the item's
        ('[\n  {"label": "knife",\n   "states":\n     [1]}\n]', 4, "\"states\" must be a list of strings"),
        ('[\n  {"label": "knife"},\n]', 3, "invalid JSON"),
    ],
)
def test_bad_kitchen_or_goals(option, text, line, message, tmp_path, run, loaded_db):
    bad = tmp_path / "side.json"
    bad.write_text(text)
    good = tmp_path / "good.txt"
    before = digest(loaded_db)
    assert_one_line_error(run("load", good, "--db", loaded_db, option, bad), f"{bad}:{line}: {message}")
    assert digest(loaded_db) == before


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_bad_motion_rate(tmp_path, run, loaded_db):
    rates = tmp_path / "motion.txt"
    rates.write_text("chop\t0.1\npour\tfast\n")
    assert_one_line_error(
        run("load", tmp_path / "good.txt", "--db", loaded_db, "--motions", rates), f"{rates}:2: success rate 'fast'"
    )


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_skip_bad_blocks_records_what_it_skipped(tmp_path, run):
    mixed = tmp_path / "mixed.txt"
    mixed.write_text(GOOD + BAD_TEXT["no motion"][0].removeprefix("//\n") + GOOD.removeprefix("//\n"))
    db = tmp_path / "kb.duckdb"
    result = run("load", mixed, "--db", db, "--skip-bad-blocks")
    assert result.exit_code == 0
    assert f"{mixed}:9: block has no motion" in result.stderr
    import duckdb

    con = duckdb.connect(str(db), read_only=True)
    assert con.execute("select line, message from load_warnings").fetchall() == [(9, "block has no motion (M line)")]
    assert con.execute("select count(*) from unit_sources").fetchall() == [(2,)]


def test_stats_on_missing_database(tmp_path, run):
    assert_one_line_error(run("stats", "--db", tmp_path / "none.duckdb"), "no such database")


def test_sample_kitchen_is_valid_json_list():
    data = json.loads((DATA / "kitchen.json").read_text())
    assert isinstance(data, list) and all("label" in item for item in data)


BAD_LOOKUP_TABLES = {
    "categories not an object": ("recipe_category.json", "[1]", 1, "a dish category file must be a JSON object"),
    "category not a list": ("recipe_category.json", '{\n"salad":\n {"label": "salad"}}', 3, "category 'salad' must be a list of dish objects"),
    "category of no type": ("recipe_category.json", '{",": []}', 1, "category ',' names no dish type"),
    "dish without label": ("recipe_category.json", '{"salad": [\n{"states": []}]}', 2, 'object has no "label" string'),
    "mapping not an object": ("default_ingredient_mapping.json", '"x"', 1, "an ingredient mapping file must be a JSON object"),
    "mapping key": ("default_ingredient_mapping.json", '{"bean": {"object": "green bean"}}', 1, "key 'bean' must be 'object,state'"),
    "mapping target": ("default_ingredient_mapping.json", '{"bean,bean":\n{"state": "whole"}}', 2, "must be an object with an \"object\" label"),
}


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("case", sorted(BAD_LOOKUP_TABLES))
def test_bad_lookup_tables_of_adapt_are_one_line_and_change_nothing(case, tmp_path, run, loaded_db):
    """The lookup tables a folder load stores for `foonkb adapt` are input like any other: one
    line FILE:LINE, exit 1, the knowledge base as it was."""
    name, text, line, words = BAD_LOOKUP_TABLES[case]
    folder = tmp_path / "foon"
    folder.mkdir()
    (folder / "tea.txt").write_text((DATA / "recipes" / "tea.txt").read_text())
    (folder / name).write_text(text)
    before = digest(loaded_db)
    assert_one_line_error(run("load", folder, "--db", loaded_db), f"{folder / name}:{line}: {words}")
    assert digest(loaded_db) == before


_ITEM = st.fixed_dictionaries(
    {"label": st.sampled_from(["knife", "Bowl", " onion "])},
    optional={"states": st.lists(st.sampled_from(["whole", "chopped"]), max_size=2), "container": st.sampled_from(["bowl", None])},
)
_BLANKS = st.text(alphabet=" \t\n\r", max_size=4)


@settings(max_examples=200, deadline=None)
@given(items=st.lists(st.tuples(_BLANKS, _ITEM, _BLANKS), max_size=6), end=_BLANKS, indent=st.booleans())
def test_each_kitchen_item_is_read_with_the_line_it_starts_on(items, end, indent, tmp_path_factory):
    """A kitchen or goals file read by json's C scanner item by item: each object with the line its
    ``{`` is on, however the list is spaced (the lines a load stores and warns with)."""
    from foonkb.foon.json_form import read_object_list

    text, lines = "[", []
    for n, (before, item, after) in enumerate(items):
        text += ("," if n else "") + before
        lines.append(text.count("\n") + 1)
        text += json.dumps(item, indent=1 if indent else None) + after
    text += "]" + end
    path = tmp_path_factory.mktemp("kitchen") / "kitchen.json"
    path.write_text(text, newline="")
    read = read_object_list(path, "kitchen")
    assert [line for _, line in read] == lines
    assert [obj.label for obj, _ in read] == [item["label"].strip().lower() for _, item, _ in items]
