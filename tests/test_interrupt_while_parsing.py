"""A Ctrl-C while click parses a command's options, before the command's own handling begins,
ends the command as any Ctrl-C does (one line, exit 130), not as click's "Aborted!" with exit 1."""

from __future__ import annotations

import subprocess
import sys

import click
import pytest


def test_a_ctrl_c_while_a_command_is_parsed_is_an_interrupt(run, monkeypatch):
    import foonkb.runtime.database

    monkeypatch.setattr(foonkb.runtime.database, "commit_count", lambda: 0)  # earlier tests' commits, in-process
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


# A stand-in for the moment the signal comes: while click is being imported, before the CLI's
# own handling exists. It raises Ctrl-C's KeyboardInterrupt, or sends the process a real SIGTERM.
IMPORTING_CLICK = """
import os, signal, sys
SIGNAL = sys.argv[1]
class Interrupting:
    @staticmethod
    def find_spec(name, path=None, target=None):
        if name == "click":
            if SIGNAL == "SIGTERM":
                os.kill(os.getpid(), signal.SIGTERM)
            raise KeyboardInterrupt
        return None
sys.meta_path.insert(0, Interrupting)
sys.argv[1:] = ["stats", "--db", "nowhere.duckdb"]
from foonkb.launch import main
main()
"""


@pytest.mark.parametrize(("name", "status", "what"), [("SIGINT", 130, "interrupted (Ctrl-C)"), ("SIGTERM", 143, "stopped (SIGTERM)")])
def test_a_signal_while_the_command_is_imported_is_one_line(name, status, what):
    done = subprocess.run([sys.executable, "-c", IMPORTING_CLICK, name], capture_output=True, text=True, timeout=60, check=False)
    assert (done.returncode, done.stderr) == (status, f"foonkb: {what}; nothing was committed\n")


def test_the_command_is_the_launcher():
    from importlib.metadata import entry_points

    (script,) = [e for e in entry_points(group="console_scripts") if e.name == "foonkb"]
    assert script.value == "foonkb.launch:main"


# A Ctrl-C that comes while DuckDB's native module starts: the launcher holds it until that module
# is whole, since DuckDB left half registered aborted the process at the clean-up's next import
# ("Critical nanobind error"). The Ctrl-C then surfaces as the import ends, and importing DuckDB
# again (as the clean-up does) finds the native module whole.
CTRL_C_IN_DUCKDB_IMPORT = """
import os, signal, sys
from foonkb.launch import ImportedWithSignalsHeld
class CtrlCAsTheNativeModuleLoads:
    @staticmethod
    def find_spec(name, path=None, target=None):
        if name == "_duckdb":
            os.kill(os.getpid(), signal.SIGINT)
        return None
if sys.argv[1] == "held":
    sys.meta_path.insert(0, ImportedWithSignalsHeld(frozenset({"duckdb"})))
sys.meta_path.insert(0, CtrlCAsTheNativeModuleLoads)
try:
    import duckdb
except KeyboardInterrupt:
    print("native module loaded when the Ctrl-C came:", "_duckdb" in sys.modules)
sys.meta_path.pop(0)
import duckdb
print(duckdb.connect().sql("select 42").fetchall())
"""


@pytest.mark.slow  # over 0.7 s here (setup and call)
def test_a_ctrl_c_as_duckdb_is_imported_waits_for_its_native_module():
    def run(mode: str) -> str:
        done = subprocess.run([sys.executable, "-c", CTRL_C_IN_DUCKDB_IMPORT, mode], capture_output=True, text=True, timeout=60, check=True)
        return done.stdout

    assert (run("held"), run("unheld")) == (
        "native module loaded when the Ctrl-C came: True\n[(42,)]\n",
        "native module loaded when the Ctrl-C came: False\n[(42,)]\n",
    )
