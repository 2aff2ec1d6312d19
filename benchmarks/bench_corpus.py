"""Corpus validation throughput: files/s and edges/s of ``validate_corpus`` against OCCT's own read of the same files.

On the shared corpus (``../shared/corpus`` next to the clone: 19 files from other CAD systems; without it no
row, cleanly):

- the floor: OCCT's reader in this process, ``STEPControl_Reader.ReadFile`` + ``TransferRoots`` per file
  (what any validation must at least do; no process, no isolation, no checks); edges are counted with
  ``TopExp.MapShapes(shape, TopAbs_EDGE)`` outside the timing;
- :func:`polarcad.tools.corpus.validate_corpus` with ``jobs=1``, ``jobs=2`` and ``scheduler="local"``,
  ``workers=2`` (a Dask ``LocalCluster``), each timed on the wall clock from the call to the last record:
  process starts (a fresh Python importing OCP per validation process, 1.3-1.5 s) and the cluster's start
  included, as a user's run pays them. The steady state (process starts excluded) is the files' own seconds
  in their workers (each record's ``seconds``), summed and divided by the processes running at once.

One cold run each by default (``repeats=1``: the best is the median; a run is 10-30 s, and ``make bench`` runs
the suite in both stacks). No target: every row is reported ("report"), its ratio the floor's time over polarcad's (below 1: slower than
the bare read; polarcad reads the file too, in an isolated process, and then checks every edge).
:func:`throughput_table` gives the files/s and edges/s table to :mod:`benchmarks.run` (the same
measurements as the rows). ``python -m benchmarks.bench_corpus`` prints both.
"""

from __future__ import annotations

import statistics
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from benchmarks.bench_step_sizes import CORPUS, corpus_files
from benchmarks.timing import Row, Timing

FLOOR = "OCCT read (ReadFile + TransferRoots, in process)"
"""The peer of every row."""

RUNS = (
    ("validate_corpus, jobs=1", {"jobs": 1}, 1),
    ("validate_corpus, jobs=2", {"jobs": 2}, 2),
    ("validate_corpus, scheduler=local, workers=2", {"scheduler": "local", "workers": 2}, 2),
)
"""Each polarcad run: its name, validate_corpus's keywords, the processes validating at once."""


@dataclass(frozen=True)
class Measured:
    """One way of going through the corpus: wall clock (best and median), the files' own seconds, edges, statuses."""

    name: str
    wall: Timing
    steady: float | None
    """Seconds without process starts: the records' seconds summed over the processes at once (None for the floor)."""
    edges: int
    statuses: dict[str, int]


def _timed(function: Callable[[], Any], repeats: int) -> tuple[Timing, list[Any]]:
    """Best and median wall clock of ``repeats`` calls (no warm-up: each call is a whole cold run), their results."""
    times, results = [], []
    for _ in range(repeats):
        start = time.perf_counter()
        results.append(function())
        times.append(time.perf_counter() - start)
    return Timing(min(times), statistics.median(times)), results


def _occt_read(paths: list[Path]) -> int:
    """Read every file with OCCT in this process; the number of edges (TopExp.MapShapes) of all of them."""
    from polarcad.occt.compat import shape_map
    from polarcad.occt.helpers import quiet_messenger

    from OCP.IFSelect import IFSelect_RetDone
    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp

    edges = 0
    with quiet_messenger():
        for path in paths:
            reader = STEPControl_Reader()
            if reader.ReadFile(str(path)) != IFSelect_RetDone:
                continue
            reader.TransferRoots()
            found = shape_map()
            TopExp.MapShapes_s(reader.OneShape(), TopAbs_EDGE, found)
            edges += found.Extent()
    return edges


def _floor(paths: list[Path], repeats: int) -> Measured:
    wall, edges = _timed(lambda: _occt_read(paths), repeats)
    return Measured(FLOOR, wall, None, edges[-1], {})


def _polarcad(name: str, keywords: dict[str, Any], processes: int, paths: list[Path], repeats: int) -> Measured:
    from polarcad.tools.corpus import validate_corpus

    with warnings.catch_warnings():  # a LocalCluster's "port 8787 is already in use" (its dashboard) is no result
        warnings.simplefilter("ignore", UserWarning)
        wall, runs = _timed(lambda: list(validate_corpus(paths, **keywords)), repeats)
    records = runs[-1]
    statuses: dict[str, int] = {}
    for record in records:
        statuses[record["status"]] = statuses.get(record["status"], 0) + 1
    steady = min(sum(record["seconds"] for record in records) for records in runs) / processes
    return Measured(name, wall, steady, sum(record["edges"] or 0 for record in records), statuses)


_MEASURED: dict[tuple[str, int], list[Measured]] = {}


def measure(folder: Path = CORPUS, repeats: int = 1) -> list[Measured]:
    """The floor and each run of :data:`RUNS` on the corpus in ``folder`` (empty without it); measured once per run.

    A run that cannot be made here (``scheduler="local"`` without dask installed) is left out.
    """
    key = (str(folder), repeats)
    if key in _MEASURED:
        return _MEASURED[key]
    paths = corpus_files(folder)
    measured: list[Measured] = []
    if paths:
        measured.append(_floor(paths, repeats))
        for name, keywords, processes in RUNS:
            if "scheduler" in keywords and not _have_dask():
                continue
            measured.append(_polarcad(name, keywords, processes, paths, repeats))
    _MEASURED[key] = measured
    return measured


def _have_dask() -> bool:
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        return False
    return True


def run(repeats: int = 1) -> list[Row]:
    """One row per polarcad run, its peer the OCCT read floor; none without the shared corpus."""
    measured = measure(repeats=repeats)
    if not measured:
        return []
    floor, runs = measured[0], measured[1:]
    size = f"{len(corpus_files())} files, {floor.edges} edges"
    return [Row(f"{run.name} (wall, process starts included)", size, run.wall, {FLOOR: floor.wall}, target="report") for run in runs]


def throughput_table(folder: Path = CORPUS, repeats: int = 1) -> str:
    """The Markdown table of files/s and edges/s per way through the corpus; '' without the corpus.

    >>> throughput_table(Path("/no/such/corpus"))
    ''
    """
    measured = measure(folder, repeats)
    if not measured:
        return ""
    files = len(corpus_files(folder))
    floor = measured[0]
    header = "| run | wall best (median) | files/s | edges/s | x floor | steady state (no starts) | steady files/s | statuses |"
    lines = [header, "|" + "---|" * 8]
    for run in measured:
        rate = files / run.wall.best
        steady = "—" if run.steady is None else f"{run.steady:.2f} s"
        steady_rate = "—" if not run.steady else f"{files / run.steady:.1f}"
        statuses = ", ".join(f"{count} {status}" for status, count in sorted(run.statuses.items())) or "—"
        cells = [run.name, f"{run.wall.best:.2f} s ({run.wall.median:.2f} s)", f"{rate:.1f}", f"{floor.edges / run.wall.best:.0f}",
                 f"{floor.wall.best / run.wall.best:.2f}x", steady, steady_rate, statuses]  # fmt: skip
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main() -> int:
    """Print the rows and the throughput table (or say the corpus is absent); 0."""
    from benchmarks.timing import table

    rows = run()
    if not rows:
        print(f"no shared corpus at {CORPUS.resolve()}: nothing to measure")
        return 0
    print(table(rows))
    print()
    print(throughput_table())
    return 0


if __name__ == "__main__":
    import sys

    sys.exit(main())
