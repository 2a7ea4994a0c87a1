"""A folder of adapted task trees with its summary (``foonkb adapt`` of several recipes,
:meth:`foonkb.api.KnowledgeBase.write_adapted`): one file per recipe, ``recipes.csv`` (a row per
recipe) and ``summary.csv`` (a row per dish type, :mod:`foonkb.adapt.batch`); html adds
``index.html``. The folder is written whole or not at all (:class:`foonkb.render.outputs.OutputFolder`)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from foonkb.runtime.errors import FoonkbError, InputError

if TYPE_CHECKING:  # they import DuckDB: the CLI's options need only the formats
    from foonkb.adapt.batch import TypeSummary
    from foonkb.adapt.model import Adaptation

# Each output format of an adapted tree and the suffix of its file.
ADAPT_FORMATS = {"foon": ".txt", "json": ".json", "html": ".html"}


@dataclass
class AdaptedFolder:
    """What :func:`write_adapted_folder` wrote: the folder, how many files, the adaptations, the
    per-type summary (the rows of summary.csv) and the recipe files left out (unreadable, or of a
    type no category names)."""

    folder: Path
    written: int
    adaptations: list[Adaptation]
    summary: list[TypeSummary]
    left_out: list[InputError] = field(default_factory=list)

    @property
    def failing(self) -> list[Adaptation]:
        """The adapted trees that do not replay from the kitchen (and what the cook brings)."""
        return [a for a in self.adaptations if not a.replays]

    def summary_table(self) -> str:
        """summary.csv as a Markdown table (what ``foonkb adapt`` prints)."""
        from foonkb.adapt.batch import SUMMARY_COLUMNS, summary_rows
        from foonkb.render.tables import markdown_table

        return markdown_table(SUMMARY_COLUMNS, summary_rows(self.summary))


def refuse_json_among_recipes(destination: Path | None, recipes: Iterable[str | Path], folder: bool) -> None:
    """JSON trees written inside a recipe folder would be read as recipes by the next run there."""
    if destination is None:
        return
    where = destination.resolve() if folder else destination.resolve().parent
    for given in recipes:
        source = Path(given).resolve()
        if source.is_dir() and (where == source or source in where.parents):
            raise FoonkbError(
                f"-o {destination}: inside the recipe folder {given}, whose *.json files are read as recipes: "
                "the next run would adapt these trees too (write them elsewhere)"
            )


def write_adapted_folder(
    adaptations: Sequence[Adaptation],
    folder: str | Path,
    output_format: str = "foon",
    inputs: Iterable[str | Path] = (),
    left_out: Sequence[InputError] = (),
) -> AdaptedFolder:
    """Write each adaptation as a file of ``output_format`` (foon, json or html) into ``folder``,
    named by its recipe's id, with recipes.csv and summary.csv (html: and index.html).
    ``inputs``: files the folder must not replace; ``left_out``: the recipe files the run left out,
    kept in the result."""
    from foonkb.adapt.batch import (
        SUMMARY_COLUMNS,
        recipe_table,
        summarise,
        summary_rows,
        write_csv,
    )
    from foonkb.render.outputs import INDEX_STEM, OutputFolder, safe_stem, unique_stems

    if output_format not in ADAPT_FORMATS:
        raise FoonkbError(f"format: give one of {', '.join(ADAPT_FORMATS)}, not {output_format!r}")
    folder = Path(folder)
    summary = summarise(adaptations)
    stems = unique_stems([safe_stem(a.recipe.id, "recipe") for a in adaptations], [INDEX_STEM] if output_format == "html" else [])
    with OutputFolder(folder, inputs=inputs) as out:
        for adaptation, stem in zip(adaptations, stems):
            data = adaptation.written(output_format)
            (out.staging / f"{stem}{ADAPT_FORMATS[output_format]}").write_text(data, encoding="utf-8")
        if output_format == "html":
            from foonkb.render.view import IndexRow, index_page

            rows = [
                IndexRow(a.recipe.id, a.recipe.type, a.verdict, len(a.steps), f"{stem}.html")
                for a, stem in zip(adaptations, stems)
            ]
            page = index_page(f"foonkb adapted recipes: {folder.name}", rows, ("recipe", "type", "verdict", "steps", "page"))
            (out.staging / f"{INDEX_STEM}.html").write_text(page, encoding="utf-8")
        write_csv(recipe_table(adaptations), out.staging / "recipes.csv")
        write_csv((list(SUMMARY_COLUMNS), summary_rows(summary)), out.staging / "summary.csv")
        written = len(out.names())
    return AdaptedFolder(folder, written, list(adaptations), summary, list(left_out))
