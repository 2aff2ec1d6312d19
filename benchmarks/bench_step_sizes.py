"""STEP file sizes on the shared corpus: OCCT's default REALs, ``%.17G``, ``%#.17G`` and polarcad's shortest exact REALs.

Each corpus file (``../shared/corpus`` next to the clone; skipped cleanly
without it) is read with OCCT in its own unit (as :func:`polarcad.import_step`
reads it) and its shapes are written four times through the same transfer
(:mod:`polarcad.occt.step.write`: AP214, the file's unit, numbers unchanged),
only the printing of REALs differing:

- ``OCCT default``: ``StepData_StepWriter``'s default float format (what
  ``STEPControl_Writer.Write`` prints): rounded, lossy;
- ``%.17G``: 17 significant digits, lossless, but ``0`` and ``100`` are not
  ISO 10303-21 REALs (no decimal point);
- ``%#.17G``: what polarcad wrote before (17 digits, decimal point kept);
- ``shortest``: what polarcad writes (:func:`polarcad.occt.step.write.shortest_reals`).

Run ``python -m benchmarks.bench_step_sizes``; :func:`sizes_table` gives the
Markdown table to :mod:`benchmarks.run`.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

CORPUS = Path(__file__).resolve().parents[1] / ".." / "shared" / "corpus"
"""The shared corpus: the folder ``shared/corpus`` next to the clone."""

COLUMNS = ("OCCT default", "%.17G", "%#.17G", "shortest")


@dataclass(frozen=True)
class Sizes:
    """The bytes of one file written four ways (:data:`COLUMNS`), and its unit."""

    name: str
    unit: str
    sizes: tuple[int, int, int, int]


def corpus_files(folder: Path = CORPUS) -> list[Path]:
    """The STEP files of the corpus, sorted; empty when the folder is absent."""
    if not folder.is_dir():
        return []
    return sorted(path for path in folder.iterdir() if path.suffix.lower() in (".step", ".stp"))


def measure(path: Path) -> Sizes:
    """The four sizes of one file's shapes (see the module docstring)."""
    from polarcad.occt.helpers import quiet_messenger
    from polarcad.occt.step import write
    from polarcad.occt.step.child import _load, kept_unit

    with write._LOCK, quiet_messenger():
        reader, unit_mm, _ = _load(str(path))
        shape, unit = reader.OneShape(), kept_unit(unit_mm)
        default = write._print(shape, path.name, unit, None)
        plain = write._print(shape, path.name, unit, "%.17G")
        pointed = write._print(shape, path.name, unit, write.REAL_FORMAT)
    shortest = write.shortest_reals(pointed)
    return Sizes(path.name, unit, (len(default), len(plain), len(pointed), len(shortest)))


def _row(name: str, unit: str, sizes: tuple[int, ...]) -> str:
    default, plain, pointed, shortest = sizes
    ratios = (shortest / default, shortest / plain, shortest / pointed)
    cells = [name, unit, *(f"{size:,}" for size in sizes), *(f"{ratio:.3f}" for ratio in ratios)]
    return "| " + " | ".join(cells) + " |"


def sizes_table(folder: Path = CORPUS) -> str:
    """The Markdown table of bytes per corpus file and writer, with the ratios and a total line.

    An empty string when the corpus is absent (``../shared/corpus``).

    >>> sizes_table(Path("/no/such/corpus"))
    ''
    """
    results = [measure(path) for path in corpus_files(folder)]
    if not results:
        return ""
    header = ["file", "unit", *(f"{column} (bytes)" for column in COLUMNS), "shortest / default", "shortest / %.17G", "shortest / %#.17G"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += [_row(result.name, result.unit, result.sizes) for result in results]
    totals = tuple(sum(result.sizes[k] for result in results) for k in range(len(COLUMNS)))
    lines.append(_row(f"**total ({len(results)} files)**", "", totals))
    return "\n".join(lines)


def main() -> int:
    """Print the table (or say the corpus is absent); 0."""
    table = sizes_table()
    print(table or f"no shared corpus at {CORPUS.resolve()}: nothing to measure")
    return 0


if __name__ == "__main__":
    sys.exit(main())
