"""The tables `check` and `consolidate` leave on the connection carry comments, as the other
derived tables do (tests/test_table_comments.py), and `check_defects` says which object id it
holds: `tree_object_id` is the check's own, `object_id` the knowledge base's (issue 43)."""

from __future__ import annotations

import json

import pytest
from tiny_kb import foon_object as _object
from tiny_kb import loaded_kb

FOON_TEXT = """//
O\ttomato
S\twhole
O\tknife
M\tslice
O\ttomato
S\tsliced
O\tknife
//
"""
KITCHEN = [{"label": "tomato", "states": ["whole"]}, {"label": "knife"}]




@pytest.fixture(scope="module")
def kb(tmp_path_factory):  # type: ignore[no-untyped-def]
    with loaded_kb(tmp_path_factory.mktemp("schema"), FOON_TEXT, KITCHEN, utensils=('knife',)) as knowledge:
        yield knowledge


@pytest.fixture(scope="module")
def checked(kb, tmp_path_factory):  # type: ignore[no-untyped-def]
    folder = tmp_path_factory.mktemp("tree")
    # the slice uses the knife and a sliced tomato nothing made; then mashes it (a motion no unit does)
    tree = [
        {"input_nodes": [_object("tomato", ["sliced"]), _object("knife")], "motion_node": "slice",
         "output_nodes": [_object("tomato", ["sliced"]), _object("knife")]},
        {"input_nodes": [_object("tomato", ["whole"])], "motion_node": "mash", "output_nodes": [_object("tomato", ["whole"])]},
    ]
    (folder / "tree.json").write_text(json.dumps(tree), encoding="utf-8")
    (folder / "recipe.json").write_text(json.dumps({"id": "r", "type": "salad", "ingredients": [{"object": "tomato"}]}))
    kb.consolidate(folder / "recipe.json", folder / "tree.json")  # leaves its tables, and check's on its tree
    return folder / "tree.json", folder / "recipe.json"


def test_every_check_and_consolidate_table_and_column_has_a_comment(kb, checked) -> None:
    tables = dict(kb.sql(
        "select table_name, comment from duckdb_tables() "
        "where table_name like 'check\\_%' escape '\\' or table_name like 'consolidate\\_%' escape '\\'"
    ).fetchall())
    assert set(tables) == {
        "check_trees", "check_steps", "check_inputs", "check_outputs", "check_objects", "check_object_states",
        "check_object_ingredients", "check_listed", "check_kitchen", "check_kitchen_forms", "check_kb_transition",
        "check_step_change", "check_used_unmade", "check_not_brought", "check_unseen_change", "check_unknown_motion",
        "check_never_reaches", "check_from_nothing", "check_kb_becomes", "check_unknown_state", "check_kb_states", "check_defects", "check_kb_motion", "consolidate_merges", "consolidate_names", "consolidate_states",
    }
    assert [t for t, c in tables.items() if not c] == []
    texts = list(tables.values())
    assert len(set(texts)) == len(texts)  # no two share one
    columns = kb.sql(
        "select table_name, column_name, comment from duckdb_columns() where not internal "
        "and (table_name like 'check\\_%' escape '\\' or table_name like 'consolidate\\_%' escape '\\')"
    ).fetchall()
    assert len(columns) == 81
    assert [(t, c) for t, c, note in columns if not note] == []
    assert tables["check_defects"].startswith("One row per defect `foonkb check` found in a tree")
    assert tables["check_used_unmade"].startswith("used_unmade(unit_id, object_id): the step needs the object")
    assert tables["check_kb_transition"].endswith("(foonkb check: on the knowledge base's units)")


def test_check_defects_names_the_tree_local_id_and_the_kbs(kb, checked) -> None:
    tree, recipe = checked
    result = kb.check(tree, recipe=recipe)  # its tables replace the consolidation's check's
    assert [d.rule for d in result.defects] == ["used-unmade", "unknown-motion"]
    notes = dict(kb.sql("select column_name, comment from duckdb_columns() where table_name = 'check_defects'").fetchall())
    assert list(notes) == ["tree", "step", "line", "motion", "rule", "tree_object_id", "object_id", "detail"]
    assert "tree-local" not in notes["object_id"] and "-> objects.object_id" in notes["object_id"]
    assert "not objects.object_id" in notes["tree_object_id"]
    # tomato (sliced) is an object of the knowledge base: the join on object_id finds it
    rows = kb.sql(
        "select d.rule, x.text, o.label from check_defects d join check_objects x on x.object_id = d.tree_object_id "
        "left join objects o on o.object_id = d.object_id"
    ).fetchall()
    assert rows == [("used-unmade", "tomato (sliced)", "tomato")]
    (kb_id,) = kb.sql("select object_id from check_defects where rule = 'used-unmade'").fetchall()[0]
    assert kb.sql(
        "select o.object_id from objects o join object_states s using (object_id) where o.label = 'tomato' and s.state = 'sliced'"
    ).fetchall() == [(kb_id,)]
    assert kb.sql("select detail from check_defects where rule = 'used-unmade'").fetchall() == [("listed",)]
