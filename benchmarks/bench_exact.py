"""Exact arithmetic: BezierCurve.segment on a Fraction curve of degree 3, reported alone (no peer).

The curve's points and the interval ends are Fractions with small
denominators; every control point of the piece is the exact rational number.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

import polarcad
from benchmarks.timing import Row, best_and_median, scaled


def run(count: int = 200, repeats: int = 7) -> list[Row]:
    rng = np.random.default_rng(4)
    numerators = rng.integers(-50, 51, (4, 3))
    curve = polarcad.BezierCurve([[Fraction(int(x), 7) for x in row] for row in numerators])
    ends = np.sort(rng.integers(0, 97, (count, 2)), axis=1)
    intervals = [(Fraction(int(a), 96), Fraction(int(b) + 1, 96)) for a, b in ends]

    def segments_one_by_one() -> None:
        for a, b in intervals:
            curve.segment(a, b)

    assert curve.segment(*intervals[0]).points.dtype == object
    timing = best_and_median(segments_one_by_one, repeats)
    return [
        Row(
            "exact Fraction segment, degree 3, 3D (per call)",
            f"1 interval (mean of {count})",
            scaled(timing, 1 / count),
            target="report",
        )
    ]
