"""A Ctrl-C while click parses a command's options, before the command's own handling begins,
ends the command as any Ctrl-C does (one line, exit 130), not as click's "Aborted!" with exit 1."""

from __future__ import annotations

import click


def test_a_ctrl_c_while_a_command_is_parsed_is_an_interrupt(run, monkeypatch):
    made = click.Command.make_context
    calls = []

    def interrupted(self, *args, **kwargs):  # the group's context first, then the command's
        calls.append(self.name)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return made(self, *args, **kwargs)

    monkeypatch.setattr(click.Command, "make_context", interrupted)
    result = run("stats", "--db", "nowhere.duckdb")
    assert (result.exit_code, result.output.splitlines()[-1:], calls) == (
        130,
        ["foonkb: interrupted (Ctrl-C); nothing was committed"],
        ["main", "stats"],
    )
