"""Drawing DOT through Graphviz's ``dot`` program (SVG or PNG), with an install hint when it is absent."""

from __future__ import annotations

import os
import shutil
import subprocess

from foonkb.runtime.errors import FoonkbError

INSTALL_HINT = (
    "Graphviz's 'dot' program is not installed; install Graphviz (Debian/Ubuntu: sudo apt-get install graphviz; "
    "macOS: brew install graphviz; conda: conda install graphviz), or write --format dot and draw it elsewhere"
)


def dot_program() -> str | None:
    """The ``dot`` executable: ``$FOONKB_DOT`` or ``dot`` on PATH."""
    return os.environ.get("FOONKB_DOT") or shutil.which("dot")


def render_dot(dot_text: str, output_format: str) -> bytes:
    """The picture of a DOT graph as ``svg`` or ``png`` bytes."""
    program = dot_program()
    if program is None:
        raise FoonkbError(INSTALL_HINT)
    try:
        done = subprocess.run(
            [program, f"-T{output_format}"], input=dot_text.encode("utf-8"), capture_output=True, timeout=120, check=False
        )
    except OSError as error:
        raise FoonkbError(f"{program}: cannot run ({error.strerror or error}); {INSTALL_HINT}") from None
    if done.returncode != 0:
        message = done.stderr.decode("utf-8", "replace").strip().splitlines()
        raise FoonkbError(f"{program} failed: {message[0] if message else f'exit status {done.returncode}'}")
    return done.stdout
