"""Every command of the README and of ``docs/*.md`` runs: their shell blocks in order, page by
page (``PAGES``: the README first, then the reference pages in the order the README once held
them, since a later page's commands use what an earlier one made), then the Python block of
``docs/api.md``.

They run in a scratch folder laid out like a clone (``../shared`` beside it; ``data/``,
``queries/``, ``rules/`` and ``bench/`` linked in), with the names the README uses, so a command that
no longer works fails here. Its ``.venv/bin/`` holds the README's programs (``foonkb``, ``pip``,
``pytest``, ``duckdb``) as links to those of the environment this suite runs in, whichever and
wherever that is: not to a ``.venv`` of the developer's clone, which need not exist. A command whose comment says ``(exit 1)`` must exit 1 (a dish that cannot be
made, a tree that does not replay); every other must exit 0. Two lines are not run as written:
the install steps of the first two commands (``python3 -m venv .venv && .venv/bin/pip install``),
which are what ``.ci/run`` itself runs before this suite (the rest of the first command runs here),
and the test command, which is this suite. The commands of ``docs/corpora.md`` that lay the
corpora out from clones of their repositories are not run either (``NOT_RUN``: they need the
network, and would write ``../shared/foon``); ``tests/test_corpora_layout.py`` runs the layout
script on clones it makes.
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


# The pages whose commands run, in this order, in one scratch clone: the README, then the
# reference pages in the order the README held them before they moved to docs/ (loading makes
# universal.duckdb, derive derives it, plan and adapt use it, ...).
PAGES = ("README.md", "docs/loader.md", "docs/schema.md", "docs/datalog.md", "docs/planning.md", "docs/adapt.md",
         "docs/views.md", "docs/errors.md", "docs/api.md", "docs/benchmarks.md", "docs/corpora.md")

# Pages whose commands other tests run, each in a clone of its own, checking what they print.
RUN_ELSEWHERE = {
    "docs/llm-trees.md": ("test_check.py::test_the_commands_of_docs_llm_trees_run",
                          "test_consolidate.py::test_the_commands_of_docs_llm_trees_consolidate_section_run"),
}

# Commands documented but not run here, and why.
NOT_RUN = {
    "mkdir -p clones": "docs/corpora.md: the folder for the clones below",
    "git clone https://": "docs/corpora.md: needs the network",
    "python3 scripts/lay-out-corpora": "docs/corpora.md: writes ../shared/foon; test_corpora_layout.py runs it",
}


def blocks(language: str, page: str = "README.md") -> list[str]:
    text = (REPO / page).read_text(encoding="utf-8")
    return re.findall(rf"^```{language}\n(.*?)^```", text, flags=re.DOTALL | re.MULTILINE)


def shell_commands(pages: tuple[str, ...] = ("README.md",)) -> list[str]:
    commands = []
    for block in [block for page in pages for block in blocks("sh", page)]:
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


def test_every_page_with_commands_is_run():
    pages = {"README.md"} | {f"docs/{page.name}" for page in (REPO / "docs").glob("*.md")}
    assert sorted(PAGES + tuple(RUN_ELSEWHERE)) == sorted(pages)
    for page, tests in RUN_ELSEWHERE.items():
        for test in tests:
            file, name = test.split("::")
            assert f"def {name}(" in (REPO / "tests" / file).read_text() and page.split("/")[1] in (REPO / "tests" / file).read_text()
    commands = shell_commands(PAGES)
    for start in NOT_RUN:
        assert any(command.startswith(start) for command in commands), start  # each still documented


def test_every_shell_command_of_the_readme_and_docs_runs(workdir):
    commands = shell_commands(PAGES)
    assert len(commands) > 20  # the parser found the blocks (each is then run and checked)
    ran = skipped = 0
    for command in commands:
        if command.endswith("&& .venv/bin/pytest") or command.startswith(tuple(NOT_RUN)):
            skipped += 1
            continue  # the test command: this suite (.ci/run runs it); the corpora's layout
        command = INSTALL.sub("", command)
        if " -f svg " in command and shutil.which("dot") is None:
            done = run_shell(command, workdir)
            assert done.returncode == 1 and "apt-get install graphviz" in done.stderr, (command, done.stderr)
            ran += 1
            continue
        done = run_shell(command, workdir)
        assert done.returncode == expected_status(command), (command, done.returncode, done.stdout[-500:], done.stderr[-800:])
        ran += 1
    assert ran == len(commands) - skipped and skipped == 1 + sum(c.startswith(tuple(NOT_RUN)) for c in commands)
    # What the commands left, with the names the README uses.
    for made in ("foon.duckdb", "universal.duckdb", "foon111.duckdb", "greek_salad.json", "shared.csv",
                 "report/report.md", "facts/unit.facts", "out/depth.csv", "plans/greek_salad.fewest-units.txt",
                 "greek_salad.html", "pages/index.html", "pages/greek_salad.html", "salad.html", "around.html",
                 "report/trees/index.html", "greek_salad_pddl/domain.pddl", "pddl/greek_salad/problem.pddl"):
        assert (workdir / made).exists(), made


def test_the_python_block_of_the_api_page_runs(workdir):
    code = blocks("python", "docs/api.md")[0]  # the folders' block: tests/test_api_folders.py
    done = subprocess.run([sys.executable, "-c", code], cwd=workdir, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = done.stdout.splitlines()
    assert lines[0] == "valid 25"
    assert lines[3].startswith("whipped cream (whipped, creamy) in [mixing bowl] cannot be made")
    assert lines[4].startswith("[(0, 734, 'whipped cream', ['whipped', 'creamy'], [], 'mixing bowl', True), (1, 841, 'greek salad'")
    assert lines[5] == "[('beef stroganoff',), ('breakfast muffin',), ('carrot salad',)]"
    assert len(lines) == 6
