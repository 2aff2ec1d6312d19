"""Curve-curve intersection: polarcad's ``intersect`` against OCCT and dhermes/bezier on the same random pairs.

* 2D: 40 pairs of random cubic Bezier curves (seeded), polarcad ``intersect``
  against OCCT's ``Geom2dAPI_InterCurveCurve`` intersector (``Geom2dInt_GInter``,
  run directly to read the parameters) on ``Geom2d_BezierCurve`` (built from
  the same points here) and ``bezier.Curve.intersect`` (when installed);
* 3D: the same pairs rotated into space: ``GeomAPI_ExtremaCurveCurve`` on
  ``polarcad.to_occt`` curves (its extrema within polarcad's tolerance count);
* two cubic B-splines of 100 spans each: ``intersect`` against
  ``Geom2dInt_GInter`` on ``Geom2d_BSplineCurve``;
* ``self_intersections`` of a random-walk 100-span cubic B-spline (no peer
  has the operation).

Agreement: :func:`agreement` gives, per library, the number of intersections
found and the worst distance |A(s) - B(t)| at its parameters (evaluated by
polarcad in float64), in units of eps S (S the larger max |P_i|).
"""

from __future__ import annotations

from typing import Any

import numpy as np

import polarcad
from benchmarks.timing import Row, best_and_median, scaled
from polarcad.core.intersect import intersect

EPS = 2.0**-52


def _pairs(count: int = 40, seed: int = 11) -> list[tuple[polarcad.BezierCurve, polarcad.BezierCurve]]:
    rng = np.random.default_rng(seed)
    return [(polarcad.BezierCurve(rng.uniform(-1, 1, (4, 2))), polarcad.BezierCurve(rng.uniform(-1, 1, (4, 2)))) for _ in range(count)]


def _rotation(seed: int = 12) -> np.ndarray:
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q


def _lift(curve: polarcad.BezierCurve, rotation: np.ndarray) -> polarcad.BezierCurve:
    return polarcad.BezierCurve(np.c_[curve.points, np.zeros(len(curve.points))] @ rotation.T)


def _splines(spans: int = 100, seed: int = 13) -> tuple[polarcad.BSplineCurve, polarcad.BSplineCurve]:
    rng = np.random.default_rng(seed)
    knots = np.r_[[0.0] * 4, np.linspace(0, 1, spans + 1)[1:-1], [1.0] * 4]
    count = len(knots) - 4
    x = np.linspace(-1, 1, count)
    a = np.c_[x, 0.3 * rng.normal(size=count)]
    b = np.c_[x[::-1] * 0.9, 0.3 * rng.normal(size=count)]
    return polarcad.BSplineCurve(a, knots), polarcad.BSplineCurve(b, knots)


def _walk(spans: int = 100, seed: int = 5) -> polarcad.BSplineCurve:
    """A cubic B-spline through normal random control points: it crosses itself hundreds of times."""
    knots = np.r_[[0.0] * 4, np.linspace(0, 1, spans + 1)[1:-1], [1.0] * 4]
    return polarcad.BSplineCurve(np.random.default_rng(seed).normal(size=(spans + 3, 2)), knots)


def _geom2d(curve: polarcad.BezierCurve | polarcad.BSplineCurve) -> Any:
    from polarcad.occt.compat import integer_array, real_array

    from OCP.Geom2d import Geom2d_BezierCurve, Geom2d_BSplineCurve
    from OCP.gp import gp_Pnt2d

    try:  # OCCT 8 (build123d's OCP) names NCollection arrays in OCP.collections; OCCT 7.9 in TColgp
        from OCP.collections import Array1_gp_Pnt2d as PointArray
    except ImportError:
        from OCP.TColgp import TColgp_Array1OfPnt2d as PointArray

    points = PointArray(1, len(curve.points))
    for i, (x, y) in enumerate(np.asarray(curve.points, dtype=float), start=1):
        points.SetValue(i, gp_Pnt2d(float(x), float(y)))
    if isinstance(curve, polarcad.BezierCurve):
        return Geom2d_BezierCurve(points)
    values, counts = np.unique(np.asarray(curve.knots, dtype=float), return_counts=True)
    knots, mults = real_array(values.tolist()), integer_array(counts.tolist())
    return Geom2d_BSplineCurve(points, knots, mults, curve.degree)


def _occt_2d(first: Any, second: Any, tolerance: float) -> list[tuple[float, float]]:
    """Geom2dAPI_InterCurveCurve's intersector (Geom2dInt_GInter), run directly to read the parameters back."""
    from OCP.Geom2dAdaptor import Geom2dAdaptor_Curve
    from OCP.Geom2dInt import Geom2dInt_GInter

    inter = Geom2dInt_GInter(Geom2dAdaptor_Curve(first), Geom2dAdaptor_Curve(second), tolerance, tolerance)
    return [(inter.Point(i).ParamOnFirst(), inter.Point(i).ParamOnSecond()) for i in range(1, inter.NbPoints() + 1)]


def _occt_3d(first: Any, second: Any, tolerance: float) -> list[tuple[float, float]]:
    from OCP.GeomAPI import GeomAPI_ExtremaCurveCurve

    extrema = GeomAPI_ExtremaCurveCurve(first, second)
    found = []
    for i in range(1, extrema.NbExtrema() + 1):
        if extrema.Distance(i) <= tolerance:
            try:  # OCP for OCCT 8 returns the pair; older bindings take two output arguments
                found.append(tuple(extrema.Parameters(i)))
            except TypeError:
                found.append(tuple(extrema.Parameters(i, 0.0, 0.0)))
    return found


def _bezier_lib(first: Any, second: Any) -> list[tuple[float, float]]:
    return [tuple(column) for column in first.intersect(second).T]


def _worst(a: Any, b: Any, parameters: list[tuple[float, float]]) -> float:
    """The largest |A(s) - B(t)| over the parameters, in eps S."""
    if not parameters:
        return 0.0
    s, t = np.array(parameters, dtype=float).T
    gap = np.linalg.norm(a.evaluate(np.clip(s, *_domain(a))) - b.evaluate(np.clip(t, *_domain(b))), axis=1)
    scale = max(float(np.abs(a.points).max()), float(np.abs(b.points).max()))
    return float(gap.max() / (EPS * scale))


def _domain(curve: Any) -> tuple[float, float]:
    return (0.0, 1.0) if isinstance(curve, polarcad.BezierCurve) else tuple(map(float, curve.domain))


def _summary(pairs: list[tuple[Any, Any]], found: list[list[tuple[float, float]]]) -> tuple[int, float]:
    return sum(map(len, found)), max(_worst(a, b, p) for (a, b), p in zip(pairs, found, strict=True))


def agreement() -> dict[str, tuple[int, float]]:
    """Per library and input set: (intersections found, worst |A(s) - B(t)| in eps S) on the benchmark's inputs."""
    pairs = _pairs()
    rotation = _rotation()
    result: dict[str, tuple[int, float]] = {}
    result["polarcad 2D"] = _summary(pairs, [[(h.s, h.t) for h in intersect(a, b)] for a, b in pairs])
    result["OCCT Geom2dInt_GInter"] = _summary(pairs, [_occt_2d(_geom2d(a), _geom2d(b), 1e-12) for a, b in pairs])
    lifted = [(_lift(a, rotation), _lift(b, rotation)) for a, b in pairs]
    result["polarcad 3D"] = _summary(lifted, [[(h.s, h.t) for h in intersect(a, b)] for a, b in lifted])
    extrema = [_occt_3d(polarcad.to_occt(a), polarcad.to_occt(b), 2.0**10 * EPS * 2) for a, b in lifted]
    result["OCCT GeomAPI_ExtremaCurveCurve"] = _summary(lifted, extrema)
    try:
        import bezier
    except ImportError:
        pass
    else:
        curves = [(bezier.Curve(np.asfortranarray(a.points.T), 3), bezier.Curve(np.asfortranarray(b.points.T), 3)) for a, b in pairs]
        result["bezier Curve.intersect"] = _summary(pairs, [_bezier_lib(x, y) for x, y in curves])
    spline_a, spline_b = _splines()
    spline_hits = intersect(spline_a, spline_b)
    result["polarcad 100-span B-splines"] = (len(spline_hits), _worst(spline_a, spline_b, [(h.s, h.t) for h in spline_hits]))
    occt_spline = _occt_2d(_geom2d(spline_a), _geom2d(spline_b), 1e-12)
    result["OCCT 100-span B-splines"] = (len(occt_spline), _worst(spline_a, spline_b, occt_spline))
    return result


def run(repeats: int = 7) -> list[Row]:
    pairs = _pairs()
    rotation = _rotation()
    lifted = [(_lift(a, rotation), _lift(b, rotation)) for a, b in pairs]
    geoms = [(_geom2d(a), _geom2d(b)) for a, b in pairs]
    geoms_3d = [(polarcad.to_occt(a), polarcad.to_occt(b)) for a, b in lifted]
    per_pair = 1 / len(pairs)
    peers_2d = {"OCCT Geom2dInt_GInter": scaled(best_and_median(lambda: [_occt_2d(x, y, 1e-12) for x, y in geoms], repeats), per_pair)}
    try:
        import bezier
    except ImportError:
        pass
    else:
        curves = [(bezier.Curve(np.asfortranarray(a.points.T), 3), bezier.Curve(np.asfortranarray(b.points.T), 3)) for a, b in pairs]
        peers_2d["bezier Curve.intersect"] = scaled(best_and_median(lambda: [_bezier_lib(x, y) for x, y in curves], repeats), per_pair)
    spline_a, spline_b = _splines()
    geom_a, geom_b = _geom2d(spline_a), _geom2d(spline_b)
    walk = _walk()

    def occt_3d() -> list[list[tuple[float, float]]]:
        return [_occt_3d(x, y, 1e-12) for x, y in geoms_3d]

    return [
        Row("intersect, 2D", "random cubic Bezier pairs (per pair, 40 pairs)",
            scaled(best_and_median(lambda: [intersect(a, b) for a, b in pairs], repeats), per_pair), peers_2d),
        Row("intersect, 3D", "the same pairs rotated into space (per pair)",
            scaled(best_and_median(lambda: [intersect(a, b) for a, b in lifted], repeats), per_pair),
            {"OCCT GeomAPI_ExtremaCurveCurve": scaled(best_and_median(occt_3d, repeats), per_pair)}),
        Row("intersect, B-splines", "two cubic B-splines of 100 spans",
            best_and_median(lambda: intersect(spline_a, spline_b), max(1, repeats // 2)),
            {"OCCT Geom2dInt_GInter": best_and_median(lambda: _occt_2d(geom_a, geom_b, 1e-12), max(1, repeats // 2))}),
        Row("self_intersections", f"a random-walk cubic B-spline of 100 spans ({len(walk.self_intersections())} crossings)",
            best_and_median(walk.self_intersections, max(1, repeats // 2))),
    ]
