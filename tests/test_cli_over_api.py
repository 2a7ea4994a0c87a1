"""The CLI as a layer over the API (issue 42, item 2): plan's --success and --human-rate are click
parameter types with the API's one-line errors; one side-file record, one validate; each command
module reaches the stages through :class:`foonkb.api.KnowledgeBase` and the API's helpers only."""

from __future__ import annotations

from fractions import Fraction

import pytest

from foonkb.cli import main
from foonkb.cli.common import Probability


def option(command: str, name: str):  # type: ignore[no-untyped-def]
    (found,) = [p for p in main.commands[command].params if name in getattr(p, "opts", ())]
    return found


def test_success_and_human_rate_are_probability_types():
    assert isinstance(option("plan", "--success").type, Probability)
    assert isinstance(option("plan", "--human-rate").type, Probability)
    success = option("plan", "--success").type
    assert success.convert("0.9", None, None) == Fraction(9, 10)
    assert success.convert("1/3", None, None) == Fraction(1, 3)
    assert option("plan", "--human-rate").type.convert("0", None, None) == 0


@pytest.mark.parametrize(("args", "message"), [
    (["--success", "abc"], "the success threshold (--success): 'abc' is not a number"),
    (["--success", "0"], "the success threshold (--success): give a probability above 0 and at most 1, not 0"),
    (["--success", "1.5"], "the success threshold (--success): give a probability above 0 and at most 1, not 1.5"),
    (["--human-rate", "2"], "the human's rate (--human-rate): give a probability from 0 to 1, not 2"),
    (["--human-rate", "x"], "the human's rate (--human-rate): 'x' is not a number"),
])
def test_a_bad_probability_is_refused_as_the_options_are_read(run, tmp_path, args, message):
    # Read with the options, before the command opens anything: the knowledge base is not there.
    done = run("plan", "tea", "--db", tmp_path / "absent.duckdb", "-s", "with-human", *args)
    assert (done.exit_code, done.stdout, done.stderr) == (1, "", f"foonkb: {message}\n")
    assert list(tmp_path.iterdir()) == []
