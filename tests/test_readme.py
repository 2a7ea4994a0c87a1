"""Every command of the README runs: its shell blocks in order, then its Python block.

They run in a scratch folder laid out like a clone (``../shared`` beside it; ``data/``,
``queries/``, ``rules/`` and ``bench/`` linked in), with the names the README uses, so a command that
no longer works fails here. Its ``.venv/bin/`` holds the README's programs (``foonkb``, ``pip``,
``pytest``, ``duckdb``) as links to those of the environment this suite runs in, whichever and
wherever that is: not to a ``.venv`` of the developer's clone, which need not exist. A command whose comment says ``(exit 1)`` must exit 1 (a dish that cannot be
made, a tree that does not replay); every other must exit 0. Two lines are not run as written:
the install steps of the first two commands (``python3 -m venv .venv && .venv/bin/pip install``),
which are what ``.ci/run`` itself runs before this suite (the rest of the first command runs here),
and the test command, which is this suite.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
from conftest import REPO, SHARED, need_shared

pytestmark = pytest.mark.slow

INSTALL = re.compile(r"^python3 -m venv \.venv && \.venv/bin/pip install -q -e (\S+) && ")


def blocks(language: str) -> list[str]:
    text = (REPO / "README.md").read_text(encoding="utf-8")
    return re.findall(rf"^```{language}\n(.*?)^```", text, flags=re.DOTALL | re.MULTILINE)


def shell_commands() -> list[str]:
    commands = []
    for block in blocks("sh"):
        for line in block.replace("\\\n", " ").splitlines():
            if line.strip():
                commands.append(line.strip())
    return commands


def expected_status(command: str) -> int:
    return 1 if "(exit 1)" in command else 0


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    need_shared()
    root = tmp_path_factory.mktemp("readme")
    (root / "shared").symlink_to(SHARED)
    work = root / "clone"
    work.mkdir()
    for name in ("data", "queries", "rules", "bench"):
        (work / name).symlink_to(REPO / name)
    link_environment(work / ".venv" / "bin")
    return work


# The programs the README runs as .venv/bin/NAME.
README_PROGRAMS = ("foonkb", "pip", "pytest", "duckdb")


def link_environment(bin_dir: Path) -> None:
    """``bin_dir/NAME`` for each README program, linked to this interpreter's environment."""
    scripts = Path(sysconfig.get_path("scripts"))
    bin_dir.mkdir(parents=True)
    for name in README_PROGRAMS:
        target = scripts / name
        assert target.exists(), f"{target}: the environment running the tests has no {name}"
        (bin_dir / name).symlink_to(target)


def run_shell(command: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    return subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True, text=True, timeout=600)


def test_the_readme_opens_with_an_install_and_run_and_a_test_command():
    first, second = shell_commands()[:2]
    assert INSTALL.match(first) and "foonkb plan" in first
    assert INSTALL.match(second) and second.endswith(".venv/bin/pytest")
    ci = (REPO / ".ci" / "run").read_text()
    assert ".venv/bin/pip install" in ci and "'.[test]'" in ci and ".venv/bin/pytest" in ci


def test_every_shell_command_of_the_readme_runs(workdir):
    commands = shell_commands()
    assert len(commands) > 20  # the parser found the blocks (each is then run and checked)
    ran = 0
    for command in commands:
        if command.endswith("&& .venv/bin/pytest"):
            continue  # the test command: this suite (.ci/run runs it)
        command = INSTALL.sub("", command)
        if " -f svg " in command and shutil.which("dot") is None:
            done = run_shell(command, workdir)
            assert done.returncode == 1 and "apt-get install graphviz" in done.stderr, (command, done.stderr)
            ran += 1
            continue
        done = run_shell(command, workdir)
        assert done.returncode == expected_status(command), (command, done.returncode, done.stdout[-500:], done.stderr[-800:])
        ran += 1
    assert ran == len(commands) - 1
    # What the commands left, with the names the README uses.
    for made in ("foon.duckdb", "universal.duckdb", "foon111.duckdb", "greek_salad.json", "shared.csv",
                 "report/report.md", "facts/unit.facts", "out/depth.csv", "plans/greek_salad.fewest-units.txt",
                 "greek_salad.html", "pages/index.html", "pages/greek_salad.html", "salad.html", "around.html",
                 "report/trees/index.html", "greek_salad_pddl/domain.pddl", "pddl/greek_salad/problem.pddl"):
        assert (workdir / made).exists(), made


def test_the_python_block_of_the_readme_runs(workdir):
    (code,) = blocks("python")
    done = subprocess.run([sys.executable, "-c", code], cwd=workdir, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = done.stdout.splitlines()
    assert lines[0] == "valid 25"
    assert lines[3].startswith("whipped cream (whipped, creamy) in [mixing bowl] cannot be made")
    assert lines[4].startswith("[(0, 734, 'whipped cream', ['whipped', 'creamy'], [], 'mixing bowl', True), (1, 841, 'greek salad'")
    assert lines[5] == "[('beef stroganoff',), ('breakfast muffin',), ('carrot salad',)]"
    assert len(lines) == 6
