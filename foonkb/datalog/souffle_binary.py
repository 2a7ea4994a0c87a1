"""The ``souffle`` engine: run the real Soufflé binary on the same files.

The binary is ``$FOONKB_SOUFFLE`` or ``souffle`` on PATH. Interpreted by default; ``compiled=True``
passes ``-c`` (Soufflé then needs a C++ compiler). Outputs are Soufflé's own ``.csv`` files.
"""

from __future__ import annotations

import os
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
        message = (result.stderr or result.stdout).strip().splitlines()
        raise DatalogError(program, None, "souffle failed: " + (message[0] if message else f"exit {result.returncode}"))
