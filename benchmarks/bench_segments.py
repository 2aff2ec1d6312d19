"""Control polygons of many sub-intervals: polarcad.BezierCurve.segments against OCCT and the memory floor.

Same curve, same intervals, one run. The intervals are sorted and inside
[0, 1] because OCCT's ``Geom_BezierCurve::Segment`` refuses a > b.

* OCCT peer: per interval ``Geom_BezierCurve.Copy()`` + ``Segment(a, b)`` +
  reading the poles back (``Pole(i).Coord()``), from Python, into an
  ``(N, d + 1, 3)`` array. It is timed on the first ``occt_count`` intervals
  and scaled per interval to N (said in the peer's name).
* Memory floor: one ``np.copyto`` of an output-sized ``(N, d + 1, 3)`` float64
  array into another (both allocated beforehand): no kernel can write its
  output faster. Target: polarcad within 15x of it.

:func:`accuracy` reports the worst error of both on a sample, in units of
eps S_i (the bound is 4 d), against polarcad's exact Fraction path.

Both float64 kernels run in the same run: the numpy kernels (the row without
a suffix, ``batch.use_kernels("numpy")``) and, where numba is installed (the
extra ``polarcad[fast]``), the compiled kernels (the row "compiled (numba)"),
with the numpy kernels as one more peer (target at degree 3: >= 2x faster).
The compiled row's size column says how long its first call in this process
took (loading the cached machine code, or compiling it once per machine; the
first compiled row of a process also carries numba's one-off start-up, about
0.5 s; numba's import, before it, is not counted); the timings come after a
warm-up. Without numba the compiled rows are left
out with a one-line note.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from fractions import Fraction
from functools import cache

import numpy as np

import polarcad
from benchmarks.timing import Row, best_and_median, scaled
from polarcad.core.blossom import error_scale
from polarcad.core.kernels import batch

EPS = 2.0**-52


def _occt_curve(points: np.ndarray):
    from polarcad.occt import compat

    from OCP.Geom import Geom_BezierCurve

    return Geom_BezierCurve(compat.point_array(points))


def occt_segments(original, intervals: list[tuple[float, float]], degree: int) -> np.ndarray:
    """What a Python user of OCCT writes: copy, segment, read the poles."""
    out = np.empty((len(intervals), degree + 1, 3))
    for row, (a, b) in enumerate(intervals):
        piece = original.Copy()
        piece.Segment(a, b)
        out[row] = [piece.Pole(i).Coord() for i in range(1, degree + 2)]
    return out


@contextmanager
def kernels(choice: str) -> Iterator[None]:
    """The float64 batch kernels ``choice`` ("numpy" or "compiled") inside the block."""
    previous = batch.use_kernels(choice)
    try:
        yield
    finally:
        batch.use_kernels(previous)


@cache
def compiled_available() -> bool:
    """Whether the compiled kernels can run here (numba installed); prints the one-line note once when not."""
    from polarcad.core.kernels import compiled

    if not compiled.AVAILABLE:
        print("note: numba is not installed (extra polarcad[fast]): the compiled-kernel rows are left out", file=sys.stderr)
    return compiled.AVAILABLE


def first_call(function: Callable[[], object]) -> float:
    """Seconds of one call (the compiled kernels' first: cache load or compilation)."""
    start = time.perf_counter()
    function()
    return time.perf_counter() - start


def _case(degree: int, count: int, occt_count: int, repeats: int, seed: int) -> list[Row]:
    rng = np.random.default_rng(seed)
    points = rng.uniform(-1, 1, (degree + 1, 3))
    curve = polarcad.BezierCurve(points)
    intervals = np.sort(rng.uniform(0, 1, (count, 2)), axis=1)
    original = _occt_curve(points)
    occt_intervals = intervals[:occt_count].tolist()

    with kernels("numpy"):
        ours = curve.segments(intervals)
    theirs = occt_segments(original, occt_intervals, degree)
    # the same pieces (OCCT goes through the power basis: up to ~1e-5 off at degree 25, see accuracy())
    assert np.allclose(ours[:occt_count], theirs, rtol=0, atol=1e-3), "OCCT and polarcad disagree"

    with kernels("numpy"):
        polarcad_time = best_and_median(lambda: curve.segments(intervals), repeats)
    occt_time = best_and_median(lambda: occt_segments(original, occt_intervals, degree), max(3, repeats // 2))
    peers = {f"OCCT Copy+Segment+poles (timed on {occt_count:,}, scaled)": scaled(occt_time, count / occt_count)}
    occt_name = next(iter(peers))
    targets = {occt_name: ">= 30x faster" if degree == 3 else ">= 10x faster"}
    minimum = {occt_name: 30.0 if degree == 3 else 10.0}
    source = np.ascontiguousarray(ours)  # the memory floor, beside every case
    destination = np.empty_like(source)
    floor = "memory floor: np.copyto of the output"
    peers[floor] = best_and_median(lambda: np.copyto(destination, source), repeats)
    if degree == 3:
        targets[floor], minimum[floor] = "polarcad <= 15x floor (ratio >= 0.067x)", 1 / 15
    else:
        targets[floor] = "report"
    rows = [Row(f"segments, degree {degree}, 3D", f"{count:,} intervals", polarcad_time, dict(peers), targets=targets, minimum=minimum)]
    if compiled_available():
        with kernels("compiled"):
            first = first_call(lambda: curve.segments(intervals))
            assert np.array_equal(curve.segments(intervals), ours), "compiled and numpy kernels disagree"
            compiled_time = best_and_median(lambda: curve.segments(intervals), repeats)
        numpy_name = "polarcad numpy kernels (row above)"
        peers[numpy_name] = polarcad_time
        targets = {**targets, numpy_name: ">= 2x faster" if degree == 3 else "report"}
        minimum = {**minimum, numpy_name: 2.0} if degree == 3 else dict(minimum)
        rows.append(
            Row(
                f"segments, degree {degree}, 3D, compiled (numba)",
                f"{count:,} intervals (first call {first * 1e3:.0f} ms)",
                compiled_time,
                peers,
                targets=targets,
                minimum=minimum,
            )
        )
    return rows


def accuracy(degree: int = 25, samples: int = 12, seed: int = 25) -> tuple[str, bool]:
    """Worst |error| / (eps S_i) over a sample of intervals, polarcad and OCCT; and whether polarcad kept its bound."""
    rng = np.random.default_rng(seed)
    points = rng.uniform(-1, 1, (degree + 1, 3))
    curve = polarcad.BezierCurve(points)
    exact_curve = curve.to_exact()
    intervals = np.sort(rng.uniform(0, 1, (samples, 2)), axis=1)
    ours = curve.segments(intervals)
    theirs = occt_segments(_occt_curve(points), intervals.tolist(), degree)
    worst = {"polarcad": 0.0, "OCCT": 0.0}
    for row, (a, b) in enumerate(intervals):
        exact = exact_curve.segment(Fraction(a), Fraction(b)).points
        scale = error_scale(points, a, b)
        for name, result in (("polarcad", ours[row]), ("OCCT", theirs[row])):
            rows = zip(result, exact, strict=True)
            error = np.array([[float(abs(Fraction(x) - e)) for x, e in zip(r, er, strict=True)] for r, er in rows])
            worst[name] = max(worst[name], float(np.max(error / (EPS * scale))))
    text = (
        f"segments accuracy, degree {degree}, {samples} intervals inside [0, 1]: worst |error| / (eps S_i) = "
        f"{worst['polarcad']:.3g} for polarcad (bound 4 d = {4 * degree}), {worst['OCCT']:.3g} for OCCT"
    )
    return text, worst["polarcad"] <= 4 * degree


def run(repeats: int = 7) -> list[Row]:
    return [
        *_case(3, 200_000, 20_000, repeats, seed=3),
        *_case(25, 20_000, 2_000, repeats, seed=25),
    ]
