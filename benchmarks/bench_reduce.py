"""Knot removal and degree reduction: polarcad beside OCCT, geomdl and dhermes/bezier, accuracy beside the time.

* ``BSplineCurve.remove_knot`` (Tiller with a certified deviation) on a 1,000-span
  cubic, removing a knot that ``insert_knot`` put in, against OCCT
  ``Geom_BSplineCurve::RemoveKnot`` on a ``Copy()`` and geomdl
  ``operations.remove_knot`` (on a deep copy; its own copy is timed apart);
* ``BezierCurve.reduce_degree`` of a degree-4 and a degree-10 Bezier curve against
  dhermes/bezier ``Curve.reduce_`` (which reduces degrees 1 to 4 only) and OCCT
  ``GeomConvert_ApproxCurve`` (to degree d - 1, one segment, tolerance 1e-7);
* ``to_max_degree(25, 1e-9)`` of a degree-30 curve (the export option), alone: no
  peer exports degree 30 to OCCT.

Accuracy is the largest distance to the original at 2,001 parameters, in units
of eps * S (S = max |P_i|), printed in the size column; polarcad's certified
bound is printed beside its own. No ``minimum=`` targets: the issue sets none.
"""

from __future__ import annotations

import copy
import sys

import numpy as np

import polarcad
from benchmarks.timing import Row, best_and_median, scaled
from polarcad.core.reduce import point_scale

EPS = sys.float_info.epsilon
SAMPLES = np.linspace(0.0, 1.0, 2001)


def _spline(spans: int = 1000) -> polarcad.BSplineCurve:
    rng = np.random.default_rng(1000)
    degree = 3
    interior = np.sort(rng.uniform(0.0, 1.0, spans - 1))
    knots = np.concatenate([[0.0] * (degree + 1), interior, [1.0] * (degree + 1)])
    return polarcad.BSplineCurve(rng.normal(size=(len(knots) - degree - 1, 3)), knots)


def _gap(values: np.ndarray, reference: np.ndarray, scale: float) -> float:
    """The largest distance in units of eps * scale."""
    return float(np.sqrt(((values - reference) ** 2).sum(axis=1)).max() / (EPS * scale))


def _occt_values(geom: object, ts: np.ndarray) -> np.ndarray:
    return np.array([geom.Value(float(t)).Coord() for t in ts])  # type: ignore[attr-defined]


def _remove_rows(repeats: int) -> list[Row]:
    from geomdl import BSpline, operations

    curve = _spline()
    u = 0.5123
    inserted = curve.insert_knot(u)
    scale = point_scale(inserted)
    geom = polarcad.to_occt(inserted)
    index = next(i for i in range(1, geom.NbKnots() + 1) if geom.Knot(i) == u)

    def occt() -> object:
        copied = geom.Copy()
        copied.RemoveKnot(index, 0, 1e-9)
        return copied

    peer = BSpline.Curve()
    peer.degree = 3
    peer.ctrlpts = inserted.points.tolist()
    peer.knotvector = inserted.knots.tolist()

    def geomdl_remove() -> object:
        return operations.remove_knot(copy.deepcopy(peer), [u], [1])

    removed, deviation = inserted.remove_knot(u)
    ts = SAMPLES
    reference = curve.evaluate(ts)
    ours = _gap(removed.evaluate(ts), reference, scale)
    theirs = _gap(_occt_values(occt(), ts), reference, scale)
    geomdl_curve = geomdl_remove()
    geomdl_gap = _gap(np.array(geomdl_curve.evaluate_list(ts.tolist())), reference, scale)  # type: ignore[attr-defined]

    def loop(function, count: int):
        return lambda: [function() for _ in range(count)]

    mine = scaled(best_and_median(loop(lambda: inserted.remove_knot(u), 20), repeats), 1 / 20)
    return [
        Row(
            "BSplineCurve.remove_knot",
            f"cubic, 1000 spans, an inserted knot; max gap (eps S): polarcad {ours:.1f} (certified {deviation / (EPS * scale):.1f}), "
            f"OCCT {theirs:.1f}, geomdl {geomdl_gap:.1f}",
            mine,
            {
                "OCCT Copy + RemoveKnot": scaled(best_and_median(loop(occt, 20), repeats), 1 / 20),
                "geomdl deepcopy + remove_knot": best_and_median(geomdl_remove, max(1, repeats // 3)),
                "geomdl deepcopy alone": best_and_median(lambda: copy.deepcopy(peer), max(1, repeats // 3)),
            },
            target="report (the issue sets none)",
        )
    ]


def _reduce_row(degree: int, repeats: int) -> Row:
    import bezier

    from OCP.GeomAbs import GeomAbs_C2
    from OCP.GeomConvert import GeomConvert_ApproxCurve

    curve = polarcad.BezierCurve(np.random.default_rng(degree).normal(size=(degree + 1, 3)))
    scale = point_scale(curve)
    reference = curve.evaluate(SAMPLES)
    nodes = np.array(curve.points.T, order="F")
    geom = polarcad.to_occt(curve)

    def dhermes() -> object:
        return bezier.Curve(nodes, degree=degree, copy=False).reduce_()

    def occt() -> object:
        return GeomConvert_ApproxCurve(geom, 1e-7, GeomAbs_C2, 1, degree - 1)

    def loop(function, count: int):
        return lambda: [function() for _ in range(count)]

    reduced, bound = curve.reduce_degree()
    ours = _gap(reduced.evaluate(SAMPLES), reference, scale)
    approx = occt()
    occt_gap = _gap(_occt_values(approx.Curve(), SAMPLES), reference, scale) if approx.HasResult() else float("nan")
    occt_shape = f"degree {approx.Curve().Degree()}, {approx.Curve().NbKnots() - 1} span(s)" if approx.HasResult() else "no result"
    peers = {"OCCT GeomConvert_ApproxCurve": scaled(best_and_median(loop(occt, 10), repeats), 1 / 10)}
    if degree <= 4:  # dhermes/bezier reduces degrees 1 to 4 only (UnsupportedDegree above)
        dhermes_gap = f"{_gap(dhermes().evaluate_multi(SAMPLES).T, reference, scale):.3g}"  # type: ignore[attr-defined]
        peers["dhermes bezier Curve.reduce_"] = scaled(best_and_median(loop(dhermes, 50), repeats), 1 / 50)
    else:
        dhermes_gap = "refused (degrees 1-4 only)"
    return Row(
        "BezierCurve.reduce_degree",
        f"degree {degree} -> {degree - 1}; max gap (eps S): polarcad {ours:.3g} (certified bound {bound / (EPS * scale):.3g}), "
        f"dhermes {dhermes_gap}, OCCT ApproxCurve {occt_gap:.3g} ({occt_shape}, its tolerance 1e-7)",
        scaled(best_and_median(loop(curve.reduce_degree, 50), repeats), 1 / 50),
        peers,
        target="report (the issue sets none)",
    )


def _lean_row(repeats: int) -> Row:
    high = polarcad.BezierCurve(np.random.default_rng(30).normal(size=(31, 3)))
    lean, bound = high.to_max_degree(25, 1e-9)
    return Row(
        "BezierCurve.to_max_degree(25, 1e-9)",
        f"degree 30 -> {len(lean.spans)} degree-25 pieces, certified bound {bound:.2g}",
        best_and_median(lambda: high.to_max_degree(25, 1e-9), max(1, repeats // 2)),
        {},
        target="report (no peer exports degree 30)",
    )


def run(repeats: int = 7) -> list[Row]:
    return [*_remove_rows(repeats), _reduce_row(4, repeats), _reduce_row(10, repeats), _lean_row(repeats)]
