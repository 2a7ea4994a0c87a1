"""Bad FOON input at load: names FOON text cannot carry, starred motions, extra fields, a motion
rated twice, skipped blocks counted apart from notes; refused at file and line.

From the hostile rounds of issues 11 and 22: each test failed on the code before its fix.
"""

from __future__ import annotations

import json

import pytest
from conftest import DATA, FOON, kitchen_folder

# ---- 5. text that would not survive its own round trip ---------------------------------------------

@pytest.mark.parametrize(
    "item, message",
    [
        ({"label": "tea\tbag", "states": [], "ingredients": [], "container": None}, "label 'tea\\tbag' holds U+0009"),
        ({"label": "bowl", "states": ["hot\nwet"], "ingredients": [], "container": None}, "state 'hot\\nwet' holds U+000A"),
        ({"label": "bowl", "states": [], "ingredients": ["salt, pepper"], "container": None}, "ingredient 'salt, pepper' holds ','"),
        ({"label": "bowl", "states": ["under [pan"], "ingredients": [], "container": None}, "state 'under [pan' has an unclosed '['"),
        ({"label": "egg", "states": [], "ingredients": [], "container": "pa\x0bn"}, "container 'pa\\x0bn' holds U+000B"),
        ({"label": "egg\u2028white", "states": [], "ingredients": [], "container": None}, "holds U+2028"),
    ],
)
def test_names_foon_text_cannot_carry_are_refused_at_load_with_file_and_line(run, tmp_path, item, message):
    water = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    folder = kitchen_folder(tmp_path, kitchen=[water, item])
    db = tmp_path / "kb.duckdb"
    result = run("load", folder, "--db", db)
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {folder / 'kitchen.json'}:3: ") and message in result.output, result.output
    assert not db.exists()


# ---- 8. round trips ---------------------------------------------------------------------------------

@pytest.mark.parametrize("written", ["mix**", "mix * *"])
def test_a_motion_that_ends_with_a_star_after_its_star_is_refused_at_file_and_line(run, tmp_path, written):
    (tmp_path / "FOON.txt").write_text(f"//\nO\twater\nS\tcold\nM\t{written}\nO\twater\nS\thot\n//\n")
    result = run("load", tmp_path / "FOON.txt", "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {tmp_path / 'FOON.txt'}:4: motion ") and "ends with '*'" in result.output
    assert not (tmp_path / "kb.duckdb").exists()
    node = {"label": "water", "states": ["cold"], "ingredients": [], "container": None}
    (tmp_path / "unit.json").write_text(json.dumps([{"input_nodes": [node], "motion_node": written, "output_nodes": [node]}]))
    result = run("load", tmp_path / "unit.json", "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and "ends with '*'" in result.output and not (tmp_path / "kb.duckdb").exists()


# ---- 7. outputs -----------------------------------------------------------------------------------------

@pytest.mark.slow
def test_stats_counts_skipped_blocks_and_notes_apart(run, universal_db, tmp_path):
    lines = dict(line.rsplit(None, 1) for line in run("stats", "--db", universal_db).output.splitlines())
    assert (lines["blocks skipped"], lines["load notes"]) == ("0", "142")
    db = tmp_path / "f111.duckdb"
    assert run("load", FOON / "foon-111", "--db", db, "--skip-bad-blocks").exit_code == 0
    lines = dict(line.rsplit(None, 1) for line in run("stats", "--db", db).output.splitlines())
    assert (lines["blocks skipped"], lines["load notes"]) == ("1", "5")


def test_a_motion_rated_twice_with_two_rates_is_an_error_at_the_second_line(run, tmp_path):
    motions = tmp_path / "motion.txt"
    motions.write_text("mix\t0.5\nstir\t0.3\nmix\t0.5\nMix \t0.9\n")
    result = run("load", DATA, "--db", tmp_path / "kb.duckdb", "--motions", motions)
    assert result.exit_code == 1
    assert result.output == f"foonkb: {motions}:4: motion 'mix' is rated 0.9 here and 0.5 at line 1\n"
    assert not (tmp_path / "kb.duckdb").exists()


# ---- 5. big programs --------------------------------------------------------------------------------

@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize(
    "line, message",
    [
        ("O\tonion\tchopped", "O line has 'chopped' after its label"),
        ("O12\tonion\t1\t8\t9", "O line has '9' after its label"),
        ("S\tin\t[bowl]\thot", "S line has 3 fields after its tag, the third 'hot'"),
    ],
)
def test_extra_fields_on_object_and_state_lines_are_refused_at_file_and_line(run, tmp_path, line, message):
    # Whichever parser reads the file (the SQL one takes plain ASCII, Python the rest), a field
    # neither reads is refused, not dropped; the lab's `O<id> label flag number` still loads.
    for suffix in ("", " caf\u00e9"):  # plain ASCII and not
        (tmp_path / "FOON.txt").write_text(f"//\nO\tknife{suffix}\n{line}\nM\tcut\nO\tonion\nS\tchopped\n//\n")
        result = run("load", tmp_path / "FOON.txt", "--db", tmp_path / "kb.duckdb")
        assert result.exit_code == 1 and result.output.count("\n") == 1, result.output
        assert result.output.startswith(f"foonkb: {tmp_path / 'FOON.txt'}:3: {message}")
        assert not (tmp_path / "kb.duckdb").exists()
    (tmp_path / "lab.txt").write_text("//\nO189\tfudge\t1\t8\nS2\tin\t[pan]\t\nM1\tcut\t0:01\t0:02\nO189\tfudge\t0\t8\nS3\tsliced\n//\n")
    assert run("load", tmp_path / "lab.txt", "--db", tmp_path / "kb.duckdb").exit_code == 0
