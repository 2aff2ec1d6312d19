"""Derivatives and curvature at many parameters: polarcad against OCCT, geomdl and dhermes' bezier.

Same curves, same parameters (fixed seeds), one run; polarcad is timed on all
N parameters, the per-parameter peers on the first few and scaled per
parameter to N (said in the peer's name):

* ``curve.derivatives(ts, 2)`` (point, C', C'') on a cubic Bezier curve, a
  1,000-span cubic B-spline and a rational quadratic (a circle arc), against
  OCCT ``Geom_*Curve.D2(u, P, V1, V2)`` per parameter from Python and geomdl
  ``derivatives(u, order=2)`` per parameter; on the cubic Bezier also dhermes'
  ``hazmat.curve_helpers.evaluate_hodograph(s, nodes)`` (first derivative only);
* ``curve.curvature(ts)`` on a planar cubic Bezier (3D, z = 0) against OCCT ``GeomLProp_CLProps``
  (``SetParameter`` + ``Curvature``) and dhermes' ``get_curvature``.

Every peer's values are checked against polarcad's before timing. No
targets: the issue sets none for these operations; the table reports the ratios.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

import polarcad
from benchmarks.timing import Row, Timing, best_and_median, scaled

COUNT = 100_000


def _occt_d2(geom: Any, parameters: list[float]) -> np.ndarray:
    from OCP.gp import gp_Pnt, gp_Vec

    point, first, second = gp_Pnt(), gp_Vec(), gp_Vec()
    out = np.empty((len(parameters), 3, 3))
    for row, u in enumerate(parameters):
        geom.D2(u, point, first, second)
        out[row, 0], out[row, 1], out[row, 2] = point.Coord(), first.Coord(), second.Coord()
    return out


def _occt_curvature(geom: Any, parameters: list[float]) -> np.ndarray:
    from OCP.GeomLProp import GeomLProp_CLProps

    props = GeomLProp_CLProps(geom, 2, 1e-12)
    out = np.empty(len(parameters))
    for row, u in enumerate(parameters):
        props.SetParameter(u)
        out[row] = props.Curvature()
    return out


def _geomdl_curve(curve: polarcad.BSplineCurve) -> Any:
    from geomdl import NURBS, BSpline

    spline = NURBS.Curve() if curve.is_rational else BSpline.Curve()
    spline.degree = curve.degree
    if curve.is_rational:
        spline.ctrlptsw = curve.homogeneous_points.tolist()
    else:
        spline.ctrlpts = curve.points.tolist()
    spline.knotvector = curve.knots.tolist()
    return spline


def _per_parameter(function: Callable[[list[float]], object], parameters: np.ndarray, count: int, repeats: int) -> Timing:
    few = parameters[:count].tolist()
    return scaled(best_and_median(lambda: function(few), max(3, repeats // 2)), parameters.shape[0] / count)


def _derivatives_row(name: str, curve: Any, parameters: np.ndarray, repeats: int, dhermes: Any = None) -> Row:
    spline = curve if isinstance(curve, polarcad.BSplineCurve) else polarcad.BSplineCurve.from_bezier(curve)
    geom = polarcad.to_occt(curve)
    geomdl = _geomdl_curve(spline)
    ours = curve.derivatives(parameters, 2)
    scale = float(np.abs(ours).max())
    assert np.abs(_occt_d2(geom, parameters[:100].tolist()) - ours[:100]).max() <= 1e-12 * scale
    geomdl_values = np.array([geomdl.derivatives(u, order=2) for u in parameters[:100].tolist()])
    assert np.abs(geomdl_values - ours[:100]).max() <= 1e-9 * scale
    peers = {
        "OCCT D2 per parameter (timed on 10,000, scaled)": _per_parameter(lambda ts: _occt_d2(geom, ts), parameters, 10_000, repeats),
        "geomdl derivatives(order=2) (timed on 1,000, scaled)": _per_parameter(
            lambda ts: [geomdl.derivatives(u, order=2) for u in ts], parameters, 1_000, repeats
        ),
    }
    if dhermes is not None:
        from bezier.hazmat import curve_helpers

        hodograph = np.array([curve_helpers.evaluate_hodograph(s, dhermes)[:, 0] for s in parameters[:100].tolist()])
        assert np.abs(hodograph - ours[:100, 1]).max() <= 1e-12 * scale
        peers["bezier (dhermes) evaluate_hodograph, first derivative only (timed on 10,000, scaled)"] = _per_parameter(
            lambda ts: [curve_helpers.evaluate_hodograph(s, dhermes) for s in ts], parameters, 10_000, repeats
        )
    timing = best_and_median(lambda: curve.derivatives(parameters, 2), repeats)
    return Row(f"derivatives(ts, 2), {name}", f"{parameters.shape[0]:,} parameters", timing, peers, target="report")


def _curvature_row(curve: polarcad.BezierCurve, nodes: np.ndarray, parameters: np.ndarray, repeats: int) -> Row:
    from bezier.hazmat import curve_helpers

    geom = polarcad.to_occt(curve)
    ours = curve.curvature(parameters)
    assert np.abs(_occt_curvature(geom, parameters[:100].tolist()) - ours[:100]).max() <= 1e-10 * ours.max()

    def dhermes_curvature(ts: list[float]) -> list[float]:
        return [curve_helpers.get_curvature(nodes, curve_helpers.evaluate_hodograph(s, nodes), s) for s in ts]

    assert np.abs(np.abs(dhermes_curvature(parameters[:100].tolist())) - ours[:100]).max() <= 1e-10 * ours.max()
    peers = {
        "OCCT GeomLProp_CLProps Curvature (timed on 10,000, scaled)": _per_parameter(
            lambda ts: _occt_curvature(geom, ts), parameters, 10_000, repeats
        ),
        "bezier (dhermes) get_curvature (timed on 10,000, scaled)": _per_parameter(dhermes_curvature, parameters, 10_000, repeats),
    }
    timing = best_and_median(lambda: curve.curvature(parameters), repeats)
    return Row("curvature(ts), planar cubic Bezier (z = 0)", f"{parameters.shape[0]:,} parameters", timing, peers, target="report")


def _spline(spans: int = 1000) -> polarcad.BSplineCurve:
    rng = np.random.default_rng(1000)
    interior = np.sort(rng.uniform(0.0, 1.0, spans - 1))
    knots = np.concatenate([[0.0] * 4, interior, [1.0] * 4])
    return polarcad.BSplineCurve(rng.normal(size=(len(knots) - 4, 3)), knots)


def run(repeats: int = 7) -> list[Row]:
    rng = np.random.default_rng(11)
    parameters = rng.uniform(0, 1, COUNT)
    points = rng.uniform(-1, 1, (4, 3))
    cubic = polarcad.BezierCurve(points)
    nodes = np.asfortranarray(points.T)
    planar = polarcad.BezierCurve(np.column_stack([points[:, :2], np.zeros(4)]))  # dhermes' curvature is planar
    arc = polarcad.BezierCurve([[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]], weights=[1.0, 2**-0.5, 1.0])
    return [
        _derivatives_row("cubic Bezier, 3D", cubic, parameters, repeats, dhermes=nodes),
        _derivatives_row("cubic B-spline, 1000 spans, 3D", _spline(), parameters, repeats),
        _derivatives_row("rational quadratic (circle arc), 3D", arc, parameters, repeats),
        _curvature_row(planar, np.asfortranarray(points[:, :2].T), parameters, repeats),
    ]
