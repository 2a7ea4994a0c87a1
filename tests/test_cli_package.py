"""The CLI as a package (issue 42, item 1): a module per command group, none over 500 lines, the
same command group behind the console script, and nothing heavy imported before a command runs."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
FOONKB = Path(sys.executable).parent / "foonkb"


def test_each_module_of_the_cli_is_under_500_lines_and_api_too():
    sizes = {p.name: len(p.read_text(encoding="utf-8").splitlines()) for p in (REPO / "foonkb" / "cli").glob("*.py")}
    assert sorted(sizes) == ["__init__.py", "__main__.py", "adapt.py", "common.py", "derive.py", "explore.py", "llm.py", "load.py", "plan.py"]
    assert max(sizes.values()) < 500 and len((REPO / "foonkb" / "api.py").read_text().splitlines()) < 500
    assert not (REPO / "foonkb" / "cli.py").exists()


def test_the_group_has_every_command_once():
    from foonkb.cli import main

    assert sorted(main.commands) == [
        "adapt", "check", "consolidate", "datalog", "derive", "export", "facts", "lexicon", "load",
        "paper-table", "pddl", "plan", "report", "sql", "stats", "validate", "view",
    ]


def test_importing_the_cli_imports_no_duckdb():
    # launch.py imports the CLI first and DuckDB with signals held later: the options' formats
    # (render/plan_folder.py, adapt/folder.py) must not pull in the planner or DuckDB.
    code = "import sys, foonkb.cli; print(sorted(m for m in ('duckdb', 'foonkb.plan.planner', 'foonkb.adapt.model') if m in sys.modules))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert (done.returncode, done.stdout) == (0, "[]\n"), done.stderr


def test_the_console_script_and_python_m_run_the_group():
    for command in ([str(FOONKB), "--help"], [sys.executable, "-m", "foonkb.cli", "--help"]):
        done = subprocess.run(command, capture_output=True, text=True, timeout=60)
        assert done.returncode == 0 and "foonkb: a FOON knowledge base in DuckDB" in done.stdout, done.stderr
        assert "  validate " in done.stdout and "  paper-table " in done.stdout
