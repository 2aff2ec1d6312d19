"""B-spline degree elevation in float64 (issue 17): polarcad's ``BSplineCurve.elevate`` against OCCT's ``IncreaseDegree``.

* ``elevate(1)`` of a 1,000-span cubic (the curve of :mod:`benchmarks.bench_bspline`, same seed)
  against ``Geom_BSplineCurve.Copy()`` + ``IncreaseDegree(4)``: target at least
  as fast;
* ``elevate(12)`` of the same curve against ``IncreaseDegree(15)``: reported;
* the accuracy of both against the exact Fraction elevation, as the worst
  |error| / (eps S) over every control point (S the largest absolute input
  coordinate; polarcad's documented bound is sum_(k=d)^(d+times-1) (3k + 2),
  11 for elevate(1) of a cubic), in the rows' size column.

Each row's two sides run interleaved (:func:`interleaved`, 15 repeats of 20
calls for elevate(1), 7 repeats for elevate(12)), best and median shown.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from typing import Any

import numpy as np

import polarcad
from benchmarks.bench_bspline import _curve  # the same cubic as the B-spline rows
from benchmarks.timing import Row, interleaved, scaled
from polarcad.core.kernels import elevation

EPS = float(np.finfo(np.float64).eps)


def _occt_elevated(geom: Any, degree: int) -> Any:
    copy = geom.Copy()
    copy.IncreaseDegree(degree)
    return copy


def _poles(geom: Any) -> np.ndarray:
    return np.array([geom.Pole(i).Coord() for i in range(1, geom.NbPoles() + 1)])


def _units(computed: np.ndarray, exact: np.ndarray, scale: float) -> float:
    """max |computed - exact| / (eps S), exactly."""
    worst = max(abs(Fraction(float(x)) - y) for x, y in zip(computed.ravel().tolist(), exact.ravel().tolist(), strict=True))
    return float(worst / Fraction(EPS * scale))


def accuracy(spans: int, times: int) -> tuple[str, bool]:
    """The worst error of polarcad and OCCT in eps S against the exact elevation; whether polarcad kept its bound."""
    curve = _curve(spans)
    geom = polarcad.to_occt(curve)
    exact = curve.to_exact()
    values, _ = elevation.elevate_float(exact._values(), exact._knots, curve.degree, times)
    scale = float(np.abs(curve.points).max())
    ours = _units(curve.elevate(times).points, values, scale)
    theirs = _units(_poles(_occt_elevated(geom, curve.degree + times)), values, scale)
    bound = elevation.elevation_bound(curve.degree, times, 1.0) / EPS
    text = f"worst error {ours:.2g} eps S (bound {bound:.0f}), OCCT {theirs:.2g} eps S ({spans} spans)"
    return text, ours <= bound


def run(repeats: int = 15) -> list[Row]:
    curve = _curve()
    geom = polarcad.to_occt(curve)

    def loop(function: Callable[[], object], count: int) -> Callable[[], object]:
        return lambda: [function() for _ in range(count)]

    ones = interleaved({"polarcad": loop(lambda: curve.elevate(1), 20), "OCCT": loop(lambda: _occt_elevated(geom, 4), 20)}, repeats)
    once, occt_once = (scaled(ones[name], 1 / 20) for name in ("polarcad", "OCCT"))
    twelves = interleaved({"polarcad": lambda: curve.elevate(12), "OCCT": lambda: _occt_elevated(geom, 15)}, max(repeats // 2, 1))
    twelve, occt_twelve = twelves["polarcad"], twelves["OCCT"]
    one_text, _ = accuracy(1000, 1)
    twelve_text, _ = accuracy(10, 12)
    return [
        Row(
            "BSplineCurve.elevate(1)",
            f"cubic, 1000 spans (per call, 20 in a row); {one_text}",
            once,
            {"OCCT Copy + IncreaseDegree(4)": occt_once},
            target="at least as fast as OCCT",
            minimum={"OCCT Copy + IncreaseDegree(4)": 1.0},
        ),
        Row(
            "BSplineCurve.elevate(12)",
            f"cubic, 1000 spans; {twelve_text}",
            twelve,
            {"OCCT Copy + IncreaseDegree(15)": occt_twelve},
            target="reported",
        ),
    ]
