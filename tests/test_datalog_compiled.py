"""Compiled Datalog programs kept between processes (foonkb.datalog.compiled): a kept program is
the one the parser would make, a changed one is compiled again, and a cache that cannot be trusted
or read is not used."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

import foonkb.datalog.parser
from foonkb.datalog import DatalogError, compile_file
from foonkb.datalog.compiled import KEPT
from foonkb.derive.derive import rules_path

PROGRAM = """
.decl edge(a: number, b: number)
.input edge
.decl path(a: number, b: number)  // {n}
.output path
path(a, b) :- edge(a, b).
path(a, c) :- path(a, b), edge(b, c).
"""


@pytest.fixture
def cache(tmp_path, monkeypatch):
    folder = tmp_path / "cache"
    monkeypatch.setenv("FOONKB_CACHE_DIR", str(folder))
    return folder


@pytest.fixture
def parses(monkeypatch):
    """How many times the parser ran."""
    calls = []
    real = foonkb.datalog.parser.parse_program

    def counting(text, name):  # type: ignore[no-untyped-def]
        calls.append(name)
        return real(text, name)

    monkeypatch.setattr(foonkb.datalog.parser, "parse_program", counting)
    return calls


def test_a_kept_program_is_what_the_parser_makes_and_is_not_parsed_again(cache, parses):
    first = compile_file(rules_path())
    assert len(parses) == 1 and len(list(cache.glob("*.foonkb-datalog"))) == 1
    again = compile_file(rules_path())
    assert len(parses) == 1  # read back, not parsed
    assert again == first and again.strata == first.strata and again.column_types == first.column_types


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_program_kept_by_another_process_is_read_without_loading_the_parser(cache):
    compile_file(rules_path())
    script = (
        "import sys; from foonkb.datalog import compile_file; from foonkb.derive.derive import rules_path; "
        "checked = compile_file(rules_path()); print('lark' in sys.modules, len(checked.strata))"
    )
    shown = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True, env=os.environ.copy())
    assert shown.stdout.split() == ["False", str(len(compile_file(rules_path()).strata))]


def test_a_changed_program_or_another_name_is_compiled_again(cache, parses, tmp_path):
    program = tmp_path / "paths.dl"
    program.write_text(PROGRAM.format(n="one"))
    assert compile_file(program).program.declarations["path"].line == 4
    program.write_text("\n" + PROGRAM.format(n="two"))  # one line lower
    assert compile_file(program).program.declarations["path"].line == 5
    other = tmp_path / "other.dl"
    other.write_text(program.read_text())
    assert compile_file(other).program.path == str(other)  # errors would name this file
    assert len(parses) == 3


def test_an_unreadable_kept_program_is_compiled_again(cache, parses):
    compile_file(rules_path())
    (kept,) = cache.glob("*.foonkb-datalog")
    kept.write_bytes(b"not a pickle")
    assert compile_file(rules_path()).program.declarations
    assert len(parses) == 2


def test_a_program_with_an_error_is_never_kept(cache, parses, tmp_path):
    program = tmp_path / "bad.dl"
    program.write_text(".decl p(a: number)\np(x) :- q(x).\n")
    for _ in range(2):
        with pytest.raises(DatalogError, match="q"):
            compile_file(program)
    assert len(parses) == 2 and not list(cache.glob("*.foonkb-datalog"))


def test_a_folder_others_may_write_to_is_not_used(cache, parses):
    cache.mkdir(mode=0o777)
    os.chmod(cache, 0o777)  # the umask may have taken bits off
    compile_file(rules_path())
    compile_file(rules_path())
    assert len(parses) == 2 and not list(cache.iterdir())


def test_an_empty_cache_dir_turns_the_cache_off(monkeypatch, parses, tmp_path):
    monkeypatch.setenv("FOONKB_CACHE_DIR", "")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    compile_file(rules_path())
    compile_file(rules_path())
    assert len(parses) == 2 and not (tmp_path / "xdg").exists() and not (tmp_path / "home").exists()


def test_the_folder_is_private_and_keeps_at_most_kept_programs(cache, tmp_path):
    cache.mkdir(mode=0o700)
    theirs = [cache / "notes.pickle", cache / f"{'0' * 64}.pickle", cache / "old.foonkb-datalog"]
    for other in theirs:  # a folder given as the cache may hold other files: never the cache's to drop
        other.write_text("someone else's")
    for n in range(KEPT + 3):
        program = tmp_path / f"p{n}.dl"
        program.write_text(PROGRAM.format(n=n))
        compile_file(program)
    assert len([p for p in cache.glob("*.foonkb-datalog") if p not in theirs]) == KEPT
    assert all(other.read_text() == "someone else's" for other in theirs)
    assert not list(cache.glob(".compiling-*"))  # every write was renamed into place
    assert cache.stat().st_mode & 0o777 == 0o700
