"""Reading a STEP file: polarcad.import_step's second call (a warm reader process) against the stack's own reader.

polarcad reads in its reader's worker process (polarcad.occt.step.worker: a crash
or a hang in OCCT costs a clear error, never the caller): the first call starts
it (a Python start and an OCP import, about 1 s, not timed: best_and_median's
warm-up makes it), later calls send a request down a pipe, OCCT reads the file
there, and the records come back pickled; the parent builds the curves. The peer
is the stack's reader on the same file, in this process: build123d's
``import_step`` when build123d is importable, else CadQuery's
``cq.importers.importStep`` (both read with OCCT's STEPControl_Reader and build
the shape; polarcad also builds the exact polarcad curve of every edge). The
target (issue 10): polarcad within 2x of the peer (ratio >= 0.5) on the small file; the
larger files are reported (their gap is per-edge Python in the reader's records, not the process).

Files: a small one (2 Bezier edges) and a medium one (60 cubic B-spline edges of
8 spans), made here; with the shared corpus (``../shared/corpus`` next to the
clone), also a real solid from another CAD system (Unigraphics 19, 40 curve edges).
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np

import polarcad
from benchmarks.timing import Row, best_and_median

CORPUS_FILE = Path(__file__).resolve().parents[1] / ".." / "shared" / "corpus" / "ug19_io1.stp"
"""The real file of the third row (read only when the shared corpus is there)."""


def _peer() -> tuple[str, Callable[[Path], object]] | None:
    """The stack's own STEP reader: build123d's, else CadQuery's, else None."""
    try:
        import build123d

        return "build123d import_step", lambda path: build123d.import_step(str(path))
    except ImportError:
        pass
    try:
        import cadquery

        return "cq.importers.importStep", lambda path: cadquery.importers.importStep(str(path))
    except ImportError:
        return None


def _made_files(folder: Path) -> list[tuple[str, Path]]:
    rng = np.random.default_rng(0)
    small = [polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 0.0]]),
             polarcad.BezierCurve([[2.0, 0.0, 0.0], [3.0, -1.0, 0.5], [4.0, 0.0, 0.0]])]
    knots = [0.0] * 4 + [k / 8 for k in range(1, 8)] + [1.0] * 4
    medium = [polarcad.BSplineCurve(rng.normal(size=(11, 3)), knots) for _ in range(60)]
    return [
        ("2 Bezier edges (made)", polarcad.export_step(small, folder / "small.step")),
        ("60 cubic B-spline edges, 8 spans (made)", polarcad.export_step(medium, folder / "medium.step")),
    ]


def run(repeats: int = 7) -> list[Row]:
    peer = _peer()
    with tempfile.TemporaryDirectory(prefix="polarcad-bench-import-") as name:
        files = _made_files(Path(name))
        if CORPUS_FILE.is_file():
            files.append(("ug19_io1.stp, 40 curve edges (shared corpus)", CORPUS_FILE))
        rows = []
        for index, (size, path) in enumerate(files):
            ours = best_and_median(lambda path=path: polarcad.import_step(path), repeats)  # the warm-up starts the worker
            if peer is None:
                rows.append(Row("import_step, second call", size, ours))
                continue
            label, read = peer
            theirs = best_and_median(lambda path=path, read=read: read(path), repeats)
            if index == 0:  # the target is for a small file; the larger ones are reported
                rows.append(Row("import_step, second call", size, ours, {label: theirs},
                                target="polarcad <= 2x the stack's reader (ratio >= 0.5)", minimum={label: 0.5}))
            else:
                rows.append(Row("import_step, second call", size, ours, {label: theirs}, target="report"))
    return rows


if __name__ == "__main__":
    from benchmarks.timing import table

    print(table(run()))
