"""Progress of a load on a terminal: bars that appear once a stage passes a second, and keep
their clock running while one long SQL statement or batch works.

tqdm's ``delay`` draws a bar only on its next update after the delay, so a stage whose first
update comes late (the SQL parser's first 64 MB batch, a normalising script with nothing to
count) showed nothing for seconds. :func:`ticking` redraws a bar from a thread of its own every
:data:`STEP_DELAY` seconds (DuckDB lets go of Python's lock while it works); :func:`step` is a
bar with no count, its name and elapsed time. Nothing is drawn unless ``progress`` (a terminal).
"""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Iterator
from typing import Any, Self

STEP_DELAY = 1.0  # seconds before a stage of the load is shown, and between its redraws


@contextlib.contextmanager
def ticking(bar: Any) -> Iterator[Any]:
    """``bar`` (a tqdm), redrawn every STEP_DELAY seconds while the block runs, and closed after."""
    done = threading.Event()

    def redraw() -> None:
        while not done.wait(STEP_DELAY):
            bar.refresh()

    ticker = None if bar.disable else threading.Thread(target=redraw, name="foonkb-progress", daemon=True)
    if ticker is not None:
        ticker.start()
    try:
        with bar:
            yield bar
    finally:
        done.set()
        if ticker is not None:
            ticker.join()


class _NoBar:
    """What a load without ``progress`` counts on: nothing drawn, and tqdm not even imported (a
    notebook's or a script's load spared its 17 ms of import)."""

    disable = True

    def update(self, n: float = 1) -> None:
        """Count nothing."""

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        return None


def progress_bar(progress: bool, **options: Any) -> Any:
    """A tqdm bar shown after STEP_DELAY seconds on a terminal only, cleared when done."""
    if not progress:
        return _NoBar()
    # imported here: only a load draws a bar, and the planner imports this package too
    from tqdm import tqdm

    return tqdm(delay=STEP_DELAY, leave=False, **options)


@contextlib.contextmanager
def step(description: str, progress: bool) -> Iterator[None]:
    """A stage with nothing to count, shown by its name and elapsed time once it takes a second."""
    with ticking(progress_bar(progress, desc=description, bar_format="{desc}: {elapsed}")):
        yield
