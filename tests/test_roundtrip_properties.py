"""Property test: any name either is refused at load (file and line) or survives every round trip.

A tiny FOON is written as a JSON subgraph with arbitrary names (any Unicode, punctuation, the
characters FOON text uses as delimiters). Either the load refuses it, exactly when a name holds
what FOON text cannot carry, or the names come back unchanged through the knowledge base, the
.facts files the Datalog engine reads, the planned tree in FOON text and JSON, and the
independent replay of those files.
"""

from __future__ import annotations

import json
import unicodedata

import duckdb
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from foonkb.datalog.facts_io import read_fact_rows as read_facts
from foonkb.runtime.errors import InputError

# Any character, and often one of those FOON text uses as delimiters or separators.
characters = st.one_of(st.characters(exclude_categories=("Cs",)), st.sampled_from(list(",{}[]\t\n\r#/* \u2028\x85")))
names = st.text(characters, min_size=1, max_size=6).filter(
    lambda text: text.strip().lower() != ""
)


# Unicode's Bidi_Control characters, written out: refused in every name (issue 45).
BIDI = set("\u061c\u200e\u200f\u202a\u202b\u202c\u202d\u202e\u2066\u2067\u2068\u2069")


def normalised(text: str) -> str:
    return text.strip().lower()


def refused(label: str, state: str, ingredient: str, container: str, motion: str) -> bool:
    """What the reference for identity and FOON text allows, written out independently."""
    def bad(text: str, delimiters: str) -> bool:
        return any(unicodedata.category(c) in ("Cc", "Zl", "Zp") or c in BIDI or c in delimiters for c in normalised(text))

    text = normalised(state)
    unclosed = text.count("{") > text.count("}") or text.count("[") > text.count("]")
    return (
        bad(label, "") or bad(label + " done", "") or bad(motion, "") or bad(state, "") or unclosed
        or bad(ingredient, ",") or bad(container, "")
    )


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(names, names, names, names, names)
@example("egg", "a{b", "salt", "bowl", "mix")  # a state the text form would read as unterminated
@example("egg", "under [pan]", "a}b{", "[pan]", "pour*")  # delimiters that do read back as written
def test_names_survive_load_facts_plan_and_validate_or_are_refused(run, tmp_path_factory, label, state, ingredient, container, motion):
    folder = tmp_path_factory.mktemp("roundtrip")
    start = {"label": label, "states": [state], "ingredients": [ingredient], "container": container}
    made = {"label": label + " done", "states": ["ready"], "ingredients": [], "container": None}
    (folder / "recipe.json").write_text(json.dumps([{"input_nodes": [start], "motion_node": motion, "output_nodes": [made]}]))
    (folder / "kitchen.json").write_text(json.dumps([start]))
    (folder / "goal_nodes.json").write_text(json.dumps([made]))
    db = folder / "kb.duckdb"
    result = run("load", folder, "--db", db)
    if refused(label, state, ingredient, container, motion) or normalised(motion).rstrip("*").strip() == "":
        assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
        assert result.output.startswith(f"foonkb: {folder}/"), result.output
        assert not db.exists()
        return
    assert result.exit_code == 0, result.output
    # The knowledge base holds the names as normalised.
    con = duckdb.connect(str(db), read_only=True)
    labels = {row[0] for row in con.execute("select label from objects").fetchall()}
    con.close()
    assert labels == {normalised(label), normalised(label + " done")}
    # The .facts files read back into the engine give the same names.
    assert run("facts", "--db", db, "--out", folder / "facts").exit_code == 0
    objects = read_facts(folder / "facts" / "object.facts", ["number", "symbol", "symbol"])
    assert {row[1] for row in objects} == labels
    assert {row[2] for row in objects} == {normalised(container), ""}
    ingredients = read_facts(folder / "facts" / "object_ingredient.facts", ["number", "number", "symbol"])
    assert [row[2] for row in ingredients] == [normalised(ingredient)]
    # The planned tree, written as FOON text and as JSON, replays under the independent check.
    assert run("derive", "--db", db).exit_code == 0
    goal = json.dumps(made)
    for output_format, name in (("foon", "tree.txt"), ("json", "tree.json")):
        planned = run("plan", goal, "--db", db, "-f", output_format, "-o", folder / name)
        assert planned.exit_code == 0, planned.output
        checked = run("validate", folder / name, "--db", db, "--goal", goal)
        assert checked.exit_code == 0 and checked.output.endswith("replays\n"), (name, checked.output)


def test_the_reference_refuses_what_the_loader_refuses():
    """The independent rule above agrees with the loader on the delimiters it names."""
    from foonkb.foon.model import check_name

    for what, text in (("ingredient", "a,b"), ("state", "a{b"), ("state", "x [y"), ("label", "a\tb"), ("motion", "a\u2028")):
        try:
            check_name(text, what, "f", 1)
        except InputError:
            continue
        raise AssertionError(f"{what} {text!r} was accepted")
