"""Arc length and its inverse: polarcad's certified length against OCCT, geomdl and dhermes/bezier.

* ``curve.length()`` on a cubic Bezier, a 1000-span cubic B-spline and a
  rational quarter circle, against ``GCPnts_AbscissaPoint.Length_s`` on the Geom
  curve (through ``GeomAdaptor_Curve``; default and with a tolerance of 1e-12),
  geomdl ``operations.length_curve`` (a polyline through ``delta``-spaced
  points) and bezier ``Curve.length`` (QUADPACK);
* ``curve.parameter_at_length(s)`` for 1000 lengths (one call) against a
  loop of ``GCPnts_AbscissaPoint(adaptor, s, u0)``.

Each row's per-peer text is the peer's error against the reference, in eps
times the length: the closed form pi / 2 for the quarter circle, the
long-double value 4.704001316564035 (tests/core/test_length.py's reference,
uncertainty < 1e-17 relative) for the cubic, and polarcad's certified value
(its bound in the text) for the B-spline.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

import polarcad
from benchmarks.bench_bspline import _curve as _spline
from benchmarks.timing import Row, Timing, best_and_median, scaled

EPS = 2.0**-52
CUBIC = [[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, -1.0, 0.5], [4.0, 1.0, 0.0]]
CUBIC_LENGTH = 4.704001316564035  # tests/core/test_length.py reference(CUBIC, None): uncertainty 5e-18
QUARTER = ([[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]], [1.0, 2**-0.5, 1.0])


def _error(value: float, reference: float) -> str:
    return f"error {abs(value - reference) / (EPS * reference):.3g} eps L"


def _loop(function: Callable[[], object], count: int) -> Callable[[], object]:
    return lambda: [function() for _ in range(count)]


def _geomdl_curve(curve: polarcad.BezierCurve | polarcad.BSplineCurve) -> Any:
    from geomdl import NURBS, BSpline

    degree = curve.degree
    knots = [0.0] * (degree + 1) + [1.0] * (degree + 1) if isinstance(curve, polarcad.BezierCurve) else curve.knots.tolist()
    result = NURBS.Curve() if curve.is_rational else BSpline.Curve()
    result.degree = degree
    if curve.is_rational:
        result.ctrlptsw = [[*(p * w), w] for p, w in zip(curve.points, curve.weights, strict=True)]
    else:
        result.ctrlpts = curve.points.tolist()
    result.knotvector = knots
    return result


def _peers(curve: polarcad.BezierCurve | polarcad.BSplineCurve, reference: float, repeats: int, count: int) -> tuple[dict, dict]:
    from geomdl import operations

    from OCP.GCPnts import GCPnts_AbscissaPoint
    from OCP.GeomAdaptor import GeomAdaptor_Curve

    adaptor = GeomAdaptor_Curve(polarcad.to_occt(curve))
    peers: dict[str, Timing] = {}
    texts: dict[str, str] = {}
    calls = {
        "OCCT GCPnts_AbscissaPoint.Length_s": lambda: GCPnts_AbscissaPoint.Length_s(adaptor),
        "OCCT Length_s(tolerance 1e-12)": lambda: GCPnts_AbscissaPoint.Length_s(adaptor, 1e-12),
    }
    geomdl_curve = _geomdl_curve(curve)
    calls["geomdl length_curve (delta 0.01)"] = lambda: operations.length_curve(geomdl_curve)
    if isinstance(curve, polarcad.BezierCurve) and not curve.is_rational:
        import bezier

        nodes = np.asfortranarray(curve.points.T)
        calls["bezier Curve.length"] = lambda: bezier.Curve(nodes, degree=curve.degree).length
    for name, call in calls.items():
        loops = count if "geomdl" not in name else max(1, count // 20)
        peers[name] = scaled(best_and_median(_loop(call, loops), repeats), 1 / loops)
        texts[name] = _error(float(call()), reference)
    return peers, texts


def _length_rows(repeats: int) -> list[Row]:
    rows = []
    spline = _spline()
    spline_length = spline.length()
    cases = [
        ("cubic Bezier (3D)", polarcad.BezierCurve(CUBIC), CUBIC_LENGTH, 200),
        ("rational quarter circle", polarcad.BezierCurve(*QUARTER), math.pi / 2, 200),
        ("cubic B-spline, 1000 spans", spline, spline_length, 3),
    ]
    for size, curve, reference, count in cases:
        mine = scaled(best_and_median(_loop(curve.length, count), repeats), 1 / count)
        peers, texts = _peers(curve, reference, repeats, count)
        length, bound = curve.length(with_bound=True)
        mine_text = f"{size}; polarcad {_error(length, reference)}, certified bound {bound / (EPS * reference):.0f} eps L"
        rows.append(Row("curve.length()", mine_text, mine, peers, targets=texts))
    return rows


def _inverse_row(repeats: int) -> Row:
    from OCP.GCPnts import GCPnts_AbscissaPoint
    from OCP.GeomAdaptor import GeomAdaptor_Curve

    curve = polarcad.BezierCurve(CUBIC)
    adaptor = GeomAdaptor_Curve(polarcad.to_occt(curve))
    total = curve.length()
    s = np.linspace(0.0, total, 1000)
    mine = best_and_median(lambda: curve.parameter_at_length(s), repeats)

    def occt() -> list[float]:
        return [GCPnts_AbscissaPoint(adaptor, float(x), 0.0).Parameter() for x in s]

    theirs = best_and_median(occt, max(1, repeats // 3))
    t, bound = curve.parameter_at_length(s, with_bound=True)
    difference = float(np.max(np.abs(np.array(occt()) - t)))
    return Row("curve.parameter_at_length(s)", "cubic Bezier, 1000 lengths (one call)", mine,
               {"OCCT GCPnts_AbscissaPoint(adaptor, s, 0) looped": theirs},
               target=f"polarcad's largest bound {float(np.max(bound)):.2g}; OCCT differs by up to {difference:.2g}")


def run(repeats: int = 7) -> list[Row]:
    return [*_length_rows(repeats), _inverse_row(repeats)]
