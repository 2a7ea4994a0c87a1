"""The ``souffle`` engine: run the real Soufflé binary on the same files.

The binary is ``$FOONKB_SOUFFLE`` or ``souffle`` on PATH. Interpreted by default; ``compiled=True``
passes ``-c`` (Soufflé then needs a C++ compiler). Outputs are Soufflé's own ``.csv`` files.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

from .errors import DatalogError

NO_SOUFFLE = "the souffle binary is not installed (set FOONKB_SOUFFLE or put it on PATH)"


def souffle_path() -> str | None:
    """The Soufflé binary to use, or None when there is none."""
    named = os.environ.get("FOONKB_SOUFFLE")
    if named:
        return named if Path(named).is_file() else shutil.which(named)
    return shutil.which("souffle")


def run_souffle(
    program: Path, fact_dir: Path, out_dir: Path, jobs: int = 1, compiled: bool = False, time_limit: float | None = None
) -> None:
    """``souffle -F fact_dir -D out_dir [-j N] [-c] program``; its errors become DatalogError."""
    binary = souffle_path()
    if binary is None:
        raise DatalogError(program, None, NO_SOUFFLE)
    out_dir.mkdir(parents=True, exist_ok=True)
    command = [binary, "-F", str(fact_dir), "-D", str(out_dir), f"-j{jobs}"]
    if compiled:
        command.append("-c")
    command.append(str(program))
    try:
        result = subprocess.run(command, capture_output=True, text=True, check=False, timeout=time_limit)
    except subprocess.TimeoutExpired:
        raise DatalogError(program, None, f"souffle stopped at the time limit of {time_limit:g} s") from None
    if result.returncode != 0:
        raise souffle_error(result.stderr or result.stdout, program, result.returncode)


_LOCATION = re.compile(r" in file (?P<file>.+?) at line (?P<line>\d+)$")
_CARET = re.compile(r"^-*\^-*$")


def souffle_error(text: str, program: Path, returncode: int = 1) -> DatalogError:
    """Soufflé's error text as ``PROGRAM:LINE: message``, on one line.

    Soufflé writes ``Error: <message> in file F at line N``, often followed by more lines, each
    with a location, the source line and a caret line under it (``Unable to stratify relation(s)
    {win}`` / ``Relation win in file program.dl at line 4`` / ... / ``has cyclic negation in file
    program.dl at line 5``). The message keeps the first line and the further notes, each with its
    line; the location is the last one given, the most specific (the negation, not the declaration).
    """
    lines = [line.rstrip() for line in text.strip().splitlines()]
    if not lines:
        return DatalogError(program, None, f"souffle failed with exit status {returncode} and no message")
    parts: list[str] = []
    where: int | None = None
    for index, line in enumerate(lines):
        following = lines[index + 1] if index + 1 < len(lines) else ""
        if _CARET.match(line) or _CARET.match(following) or re.fullmatch(r"\d+ errors? generated.*", line):
            continue  # a caret line, or the source line it marks, or the closing count
        line = line.removeprefix("Error: ")
        found = _LOCATION.search(line)
        if found:
            where = int(found.group("line"))
            line = line[: found.start()] + ("" if not parts else f" (line {where})")
        parts.append(line.strip())
    message = parts[0] + (": " + " ".join(parts[1:]) if len(parts) > 1 else "")
    return DatalogError(program, where, message)
