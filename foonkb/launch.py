"""The ``foonkb`` command's entry point: SIGTERM is handled as Ctrl-C from the first instruction,
and a Ctrl-C or SIGTERM that comes while the command's modules are still being imported (click,
the CLI) ends it as any other stop does (one line, exit 130 or 143), not with a traceback.

DuckDB is imported with both signals held (:class:`ImportedWithSignalsHeld`): a Ctrl-C in the
middle of its native module's start left it half registered, and the next ``import duckdb`` of
the clean-up ended the process with SIGABRT ("Critical nanobind error: refusing to add duplicate
key"). A signal that came meanwhile is delivered once the import is done.

Imports nothing but :mod:`foonkb.runtime.termination` (itself light) before the CLI."""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import signal
import sys
from types import ModuleType

from foonkb.runtime.termination import stop_on_sigterm, terminated

HELD = {signal.SIGINT, signal.SIGTERM}


class ImportedWithSignalsHeld(importlib.abc.MetaPathFinder):
    """Finds the modules named as the other finders do, and runs their import with SIGINT and
    SIGTERM blocked in the importing thread (the main thread: no other runs at a command's start)."""

    def __init__(self, names: frozenset[str]) -> None:
        self.names = names

    def find_spec(self, name: str, path: object = None, target: ModuleType | None = None) -> importlib.machinery.ModuleSpec | None:
        if name not in self.names:
            return None
        spec = importlib.machinery.PathFinder.find_spec(name, path)  # type: ignore[arg-type]
        if spec is None or spec.loader is None or not hasattr(spec.loader, "exec_module"):
            return spec
        run = spec.loader.exec_module

        def held(module: ModuleType) -> None:
            previous = signal.pthread_sigmask(signal.SIG_BLOCK, HELD)
            try:
                run(module)
            finally:
                signal.pthread_sigmask(signal.SIG_SETMASK, previous)

        spec.loader.exec_module = held  # type: ignore[method-assign]
        return spec


def main() -> None:
    stop_on_sigterm()
    sys.meta_path.insert(0, ImportedWithSignalsHeld(frozenset({"duckdb"})))
    try:
        from foonkb.cli import main as commands
    except KeyboardInterrupt:  # Terminated (SIGTERM) is one too
        what = "stopped (SIGTERM)" if terminated() else "interrupted (Ctrl-C)"
        sys.stderr.write(f"foonkb: {what}; nothing was committed\n")
        raise SystemExit(143 if terminated() else 130) from None
    commands()


if __name__ == "__main__":
    main()
