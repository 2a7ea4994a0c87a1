"""rules/analogy.dl on a small example, by both engines: which units of a known sibling are its
own preparations (and are cloned for the unknown ingredient), the forms the cook may bring it
in, and the units with no food at all; and WordNet's tables (foonkb.adapt.lexicon) under a Datalog
program, as under SQL. The Soufflé cases skip, saying so, without the binary."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import ENGINES

from foonkb.datalog import run
from foonkb.runtime.resources import rules_dir

# A kitchen with a whole onion, a knife, a bowl holding onion, garlic, salt and a stove.
FACTS = {
    "object": [
        (1, "onion", ""), (2, "knife", ""), (3, "onion", ""), (4, "bowl", ""), (5, "garlic", ""),
        (6, "bowl", ""), (7, "onion", ""), (8, "stove", ""), (9, "stove", ""), (14, "salt", ""), (15, "bowl", ""),
    ],
    "object_ingredient": [(4, 0, "onion"), (6, 0, "onion"), (6, 1, "garlic"), (15, 0, "onion"), (15, 1, "salt")],
    "unit_input": [
        (10, 0, 1), (10, 1, 2),  # chop the onion with the knife: its own preparation
        (11, 0, 3), (11, 1, 5),  # mix chopped onion with garlic: another food, for either
        (12, 0, 8),  # switch the stove on: no food at all
        (13, 0, 7), (13, 1, 14),  # salt a diced onion (7: no unit makes it): salt is a default
    ],
    "unit_output": [(10, 3), (10, 2), (11, 6), (12, 9), (13, 15)],
    "kitchen": [(1,), (2,), (4,), (5,), (8,), (14,)],
    "analogy": [("leek", "onion"), ("chive", "garlic")],
    "not_food": [("knife",), ("bowl",), ("stove",)],
    "default_ingredient": [("salt",)],
}

EXPECTED = {
    "cloned_unit": [("leek", "10", "onion"), ("leek", "13", "onion")],
    "kitchen_form": [("chive", "5", "garlic"), ("leek", "1", "onion"), ("leek", "4", "onion")],
    "raw_form": [("leek", "7", "onion")],
    "food_free_unit": [("12",)],
}


@pytest.mark.parametrize("engine", ENGINES)
def test_the_analogy_rules_give_the_same_rows_on_both_engines(engine, tmp_path: Path):
    facts, out = tmp_path / "facts", tmp_path / "out"
    facts.mkdir()
    for relation, rows in FACTS.items():
        (facts / f"{relation}.facts").write_text("".join("\t".join(map(str, row)) + "\n" for row in rows))
    assert run(str(rules_dir().joinpath("analogy.dl")), facts, out, engine=engine) == engine
    got = {
        relation: sorted(tuple(line.split("\t")) for line in (out / f"{relation}.csv").read_text().splitlines())
        for relation in EXPECTED
    }
    assert got == EXPECTED


LEXICON_PROGRAM = """
// The is-a ancestors of some words' first senses, over WordNet's nouns as foonkb stores them.
.decl lemma(lemma:symbol, synset:number, sense:number)
.input lemma
.decl hypernym(synset:number, parent:number)
.input hypernym
.decl synset(synset:number, name:symbol)
.input synset
.decl above(synset:number, parent:number)
above(s, p) :- lemma(_, s, 1), hypernym(s, p).
above(s, p) :- above(s, q), hypernym(q, p).
.decl ancestor(lemma:symbol, name:symbol)
ancestor(l, n) :- lemma(l, s, 1), above(s, p), synset(p, n).
.output ancestor
"""


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.slow  # over 0.7 s here: left out of the quick loop (pytest -m 'not slow')
def test_the_lexicon_facts_answer_datalog_as_they_answer_sql(engine, tmp_path: Path):
    """WordNet's tables (foonkb.adapt.lexicon), written out by DuckDB's own COPY, give a Datalog program
    the same is-a ancestors as a recursive query over the tables themselves."""
    import duckdb

    from foonkb.adapt.lexicon import ensure_lexicon

    con = duckdb.connect()
    ensure_lexicon(con)
    words = ["honey", "leek", "mango"]
    facts, out = tmp_path / "facts", tmp_path / "out"
    facts.mkdir()
    copies = {
        "lemma": "select lemma, synset_id, sense from lexicon_lemmas where list_contains($words, lemma)",
        "hypernym": "select synset_id, hypernym_id from lexicon_hypernyms",
        "synset": "select synset_id, name from lexicon_synsets",
    }
    for relation, query in copies.items():
        con.execute(f"create temp table copy_{relation} as {query}", {"words": words} if "$words" in query else None)
        con.execute(f"copy copy_{relation} to '{facts / (relation + '.facts')}' (format csv, delimiter '\t', header false)")
    program = tmp_path / "ancestors.dl"
    program.write_text(LEXICON_PROGRAM)
    assert run(program, facts, out, engine=engine) == engine
    datalog = sorted(tuple(line.split("\t")) for line in (out / "ancestor.csv").read_text().splitlines())
    sql = con.execute(
        """
        with recursive above(synset_id, parent) as (
            select h.synset_id, h.hypernym_id from lexicon_hypernyms h
            join lexicon_lemmas l on l.synset_id = h.synset_id and l.sense = 1 and list_contains($words, l.lemma)
            union
            select a.synset_id, h.hypernym_id from above a join lexicon_hypernyms h on h.synset_id = a.parent
        )
        select distinct l.lemma, s.name from lexicon_lemmas l join above a using (synset_id)
        join lexicon_synsets s on s.synset_id = a.parent
        where l.sense = 1 and list_contains($words, l.lemma)
        order by all
        """,
        {"words": words},
    ).fetchall()
    assert datalog == sql
    assert ("honey", "sweetening") in datalog and ("leek", "alliaceous plant") in datalog and ("mango", "fruit tree") in datalog
