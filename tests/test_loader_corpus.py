"""The loader on the real FOON corpus: counts, forms, provenance."""

from __future__ import annotations

import json

import duckdb
import pytest
from conftest import FOON, VECTORS, need_shared
from foonkb.loader import read_foon_paths
from oracle.normalise import build_knowledge_base

pytestmark = pytest.mark.slow


def kb_of(*paths, skip_bad_blocks=False):
    need_shared()
    return build_knowledge_base(read_foon_paths(list(paths), skip_bad_blocks=skip_bad_blocks))


def test_universal_counts_after_dedup():
    kb = kb_of(FOON / "universal" / "FOON.txt")
    assert len(kb.units) == 2376
    assert kb.foon_object_count == 4305


def test_universal_2022_counts():
    assert len(kb_of(FOON / "universal-2022" / "FOON.txt").units) == 2344


def test_numbered_form_equals_simple_form():
    simple = kb_of(FOON / "universal" / "FOON.txt")
    numbered = kb_of(FOON / "universal-numbered" / "universal_FOON.txt")
    assert [u.motion for u in numbered.units] == [u.motion for u in simple.units]
    # the numbered file carries a few typos of its own ('highball glas'): nearly all objects agree
    differing = {o.key for o in numbered.objects} ^ {o.key for o in simple.objects}
    assert len(numbered.objects) == 4302 and 0 < len(differing) < 20
    starred = sum(o.starred for o in numbered.occurrences)
    assert starred > 0 and sum(o.starred for o in simple.occurrences) == 0


def test_object_ids_match_the_soufflé_vector_numbering():
    """The chain_universal_foon vector was exported by the paper's numbering; ours must agree."""
    kb = kb_of(FOON / "universal" / "FOON.txt")
    makes = {tuple(map(int, line.split("\t"))) for line in (VECTORS / "chain_universal_foon" / "makes.facts").read_text().splitlines()}
    ours = {(u, o) for u, unit in enumerate(kb.units) for o in unit.outputs}
    assert makes <= ours


def test_all_lab_files_load_and_merge():
    kb = kb_of(FOON / "foon-111", skip_bad_blocks=True)
    assert len(kb.sources) == 111
    skipped = [str(e) for s in kb.sources for e in s.skipped]
    assert skipped == [f"{FOON / 'foon-111' / '0083-pastel-fried_savory_pastry.txt'}:517: block has no motion (M line)"]
    assert all(source.units for source in kb.sources)  # every file contributes units
    # merging shares units: fewer distinct units than blocks read
    assert len(kb.units) < len(kb.occurrences)
    assert any(s.urls for s in kb.sources)  # '# Source:' lines kept
    assert any(o.motion_times for o in kb.occurrences)


def test_lab_file_without_skip_fails_on_the_motionless_block():
    from foonkb.runtime.errors import InputError

    with pytest.raises(InputError, match=r"0083-pastel-fried_savory_pastry.txt:517: block has no motion"):
        kb_of(FOON / "foon-111")


def unit_keys(units):
    return {(u.motion, frozenset(o.key for o in u.inputs), frozenset(o.key for o in u.outputs)) for u in units}


# Where the text and JSON subgraphs really differ, and why:
REALLY_DIFFER = {
    "0032-cheeseburger": "the text file lacks a '//' at line 87, so two blocks run together",
    "0064-goat_cheese_frittata-mahalo": "'S<TAB>off<TAB>' (a trailing TAB): the JSON export dropped the state",
    "0083-pastel-fried_savory_pastry": "a block without motion, which the JSON export merged into the next",
}


def test_subgraph_text_and_json_give_the_same_units():
    need_shared()
    texts = sorted((FOON / "subgraphs" / "txt").glob("*.txt"))
    assert len(texts) == 111
    differ = []
    for text in texts:
        json_file = FOON / "subgraphs" / "json" / f"{text.stem}.json"
        a = read_foon_paths([text], skip_bad_blocks=True)[0].units
        b = read_foon_paths([json_file])[0].units
        if unit_keys(a) != unit_keys(b):
            differ.append(text.stem)
    assert sorted(differ) == sorted(REALLY_DIFFER)


def test_provenance_kept_for_every_occurrence(tmp_path):
    need_shared()
    from foonkb.loader import load

    db = tmp_path / "two.duckdb"
    # the same recipe twice, as text and JSON: every unit has two sources
    name = "0001-whipped_cream"
    load([FOON / "subgraphs" / "txt" / f"{name}.txt", FOON / "subgraphs" / "json" / f"{name}.json"], db)
    con = duckdb.connect(str(db), read_only=True)
    units = con.execute("select count(*) from units").fetchall()[0][0]
    per_unit = con.execute(
        "select min(n), max(n) from (select unit_id, count(distinct source_id) n from unit_sources group by all)"
    ).fetchall()[0]
    assert units > 0 and per_unit == (2, 2)
    lines = con.execute("select count(*) from unit_sources where line > 0").fetchall()[0][0]
    assert lines == 2 * units


def test_kitchen_and_goals_resolve(universal_db):
    con = duckdb.connect(str(universal_db), read_only=True)
    kitchen = con.execute("select count(*), count(*) filter (where in_foon) from kitchen_items").fetchall()[0]
    assert kitchen == (1174, 1173)
    goals = con.execute("select label from goals order by goal_id limit 5").fetchall()
    assert [g[0] for g in goals] == ["whipped cream", "greek salad", "macaroni", "sweet potato", "ice"]
    # the one kitchen item the FOON lacks is kept, flagged, with an object of its own
    missing = con.execute(
        "select o.in_foon from kitchen_items k join objects o using (object_id) where not k.in_foon"
    ).fetchall()
    assert missing == [(False,)]


def test_the_2022_folder_stores_adapts_lookup_tables_and_names_the_files_it_leaves_out(run, tmp_path):
    """universal-2022 holds the lookup tables of approximate retrieval beside its FOON: a folder
    load stores the three adapt reads (every category and dish of recipe_category.json, found by
    identity among the FOON's objects) and names the three it leaves out, instead of failing on
    them as FOON files."""
    need_shared()
    db = tmp_path / "u22.duckdb"
    result = run("load", FOON / "universal-2022", "--db", db)
    assert result.exit_code == 0, result.output
    note = next(line for line in result.output.splitlines() if "foonkb does not need" in line)
    assert note.endswith("default_kitchen_item.json, dish_type.txt, object_state_map.json")
    assert "loaded 2344 units" in result.output
    categories = json.loads((FOON / "universal-2022" / "recipe_category.json").read_text())
    con = duckdb.connect(str(db), read_only=True)
    stored = con.execute(
        "select list(type order by position) from dish_types group by category_id order by category_id"
    ).fetchall()
    assert [tuple(types) for (types,) in stored] == [tuple(key.split(",")) for key in categories]
    dishes = con.execute(
        "select d.category_id, o.label, o.in_foon from dishes d join objects o using (object_id) "
        "order by d.category_id, d.position"
    ).fetchall()
    expected = [(c, dish["label"], True) for c, listed in enumerate(categories.values()) for dish in listed]
    assert dishes == expected and len(expected) == 124
    assert con.execute("select label from default_ingredients order by rowid").fetchall() == [
        ("black pepper",), ("water",), ("butter",)
    ]
    assert con.execute("select object, state, to_object, to_state from ingredient_mapping").fetchall() == [
        ("bean", "bean", "green bean", "whole")
    ]
