"""What an input file may hold (issue 45): bidirectional controls in a name, an extra field on a
motion.txt line and lines that end in CR alone are refused at FILE:LINE, saying why. Each test
failed before its fix (the names were accepted, the field dropped, the CR file said "holds no
functional unit")."""

from __future__ import annotations

import json

import pytest
from conftest import DATA

BIDI = ["\u061c", "\u200e", "\u200f", "\u202a", "\u202b", "\u202c", "\u202d", "\u202e", "\u2066", "\u2067", "\u2068", "\u2069"]
WHY = "a bidirectional control, which shows a name in another order than it is written"


@pytest.mark.parametrize("char", BIDI)
def test_a_bidirectional_control_in_a_label_of_foon_text_is_refused_at_its_line(run, tmp_path, char):
    path = tmp_path / "FOON.txt"
    path.write_text(f"//\nO\twater\nS\tcold\nM\tfreeze\nO\teci{char}\nS\tfrozen\n//\n", encoding="utf-8")
    result = run("load", path, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1
    assert result.output == f"foonkb: {path}:5: label {('eci' + char)!r} holds U+{ord(char):04X}, {WHY}\n"
    assert not (tmp_path / "kb.duckdb").exists()


@pytest.mark.parametrize(("where", "what"), [("label", "label"), ("states", "state"), ("container", "container")])
def test_a_bidirectional_control_in_a_json_name_is_refused(run, tmp_path, where, what):
    name = "ice\u202e"
    obj = {"label": "ice", "states": ["frozen"], "ingredients": [], "container": None}
    obj[where] = [name] if where == "states" else name
    path = tmp_path / "units.json"
    path.write_text(json.dumps([{"input_nodes": [obj], "motion_node": "mix", "output_nodes": [{"label": "x", "states": []}]}]))
    result = run("load", path, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1 and result.output.count("\n") == 1
    assert result.output.startswith(f"foonkb: {path}:") and f"{what} {name!r} holds U+202E, {WHY}" in result.output
    assert not (tmp_path / "kb.duckdb").exists()


def test_a_bidirectional_control_in_a_motion_is_refused(run, tmp_path):
    path = tmp_path / "FOON.txt"
    path.write_text("//\nO\twater\nM\tfre\u2066eze\nO\tice\n//\n", encoding="utf-8")
    result = run("load", path, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1
    assert result.output == f"foonkb: {path}:3: motion 'fre\\u2066eze' holds U+2066, {WHY}\n"


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_an_extra_field_on_a_motion_line_is_refused_at_its_line(run, tmp_path):
    motions = tmp_path / "motion.txt"
    motions.write_text("mix\t0.5\nstir\t0.3\t0.9\n")
    result = run("load", DATA, "--db", tmp_path / "kb.duckdb", "--motions", motions)
    assert result.exit_code == 1
    assert result.output == f"foonkb: {motions}:2: expected 'motion<TAB>success rate', found 3 fields (extra: '0.9')\n"
    assert not (tmp_path / "kb.duckdb").exists()
    motions.write_text("mix\t0.5\t\nstir\t0.3\n")  # a trailing TAB is no field
    assert run("load", DATA, "--db", tmp_path / "kb.duckdb", "--motions", motions).exit_code == 0


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_file_whose_lines_end_in_cr_alone_says_so(run, tmp_path):
    text = (DATA / "recipes" / "tea.txt").read_text()
    path = tmp_path / "tea.txt"
    path.write_bytes(text.replace("\n", "\r").encode())
    result = run("load", path, "--db", tmp_path / "kb.duckdb")
    assert result.exit_code == 1
    assert result.output == (
        f"foonkb: {path}:1: its lines end in CR alone (old Mac line endings); FOON text ends them with LF "
        "or CRLF (convert it: tr '\\r' '\\n')\n"
    )
    path.write_bytes(text.replace("\n", "\r\n").encode())  # CRLF reads as before
    assert run("load", path, "--db", tmp_path / "kb.duckdb").exit_code == 0


def test_validate_says_so_of_a_tree_whose_lines_end_in_cr_alone(run, sample_db, tmp_path):
    path = tmp_path / "tree.txt"
    path.write_bytes((DATA / "recipes" / "tea.txt").read_text().replace("\n", "\r").encode())
    result = run("validate", path, "--db", sample_db)
    assert result.exit_code == 1
    assert result.output == (
        f"foonkb: {path}:1: its lines end in CR alone (old Mac line endings); FOON text ends them with LF "
        "or CRLF (convert it: tr '\\r' '\\n')\n"
    )


@pytest.mark.slow  # over 0.7 s here (setup and call)
@pytest.mark.parametrize("option", ["--utensils", "--default-ingredients"])
def test_a_bidirectional_control_in_a_label_list_is_refused_at_its_line(run, tmp_path, option):
    labels = tmp_path / "labels.txt"
    labels.write_text("# tools\nknife\nket\u202etle\n", encoding="utf-8")
    result = run("load", DATA, "--db", tmp_path / "kb.duckdb", option, labels)
    assert result.exit_code == 1
    assert result.output == f"foonkb: {labels}:3: label 'ket\\u202etle' holds U+202E, {WHY}\n"
    labels.write_text("knife\r\nkettle\r\n")  # CRLF, as before
    assert run("load", DATA, "--db", tmp_path / "kb.duckdb", option, labels).exit_code == 0
