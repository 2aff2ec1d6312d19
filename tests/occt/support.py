"""Shared checks for the OCCT tests: raw OCP originals and the evaluation comparison."""

from __future__ import annotations

import numpy as np

import polarcad
from polarcad.core.blossom import error_scale

EPS = 2.0**-52


def raw_geom(curve: polarcad.BezierCurve):  # noqa: ANN201 - an OCP object
    """The ORIGINAL curve built with plain OCP calls (not through polarcad.to_occt)."""
    from OCP.Geom import Geom_BezierCurve
    from OCP.gp import gp_Pnt

    try:
        from OCP.collections import Array1_double, Array1_gp_Pnt
    except ImportError:
        from OCP.TColgp import TColgp_Array1OfPnt as Array1_gp_Pnt
        from OCP.TColStd import TColStd_Array1OfReal as Array1_double
    points = np.zeros((curve.degree + 1, 3))
    points[:, : curve.dim] = curve.points
    poles = Array1_gp_Pnt(1, len(points))
    for i, (x, y, z) in enumerate(points, start=1):
        poles.SetValue(i, gp_Pnt(float(x), float(y), float(z)))
    if curve.weights is None:
        return Geom_BezierCurve(poles)
    weights = Array1_double(1, len(points))
    for i, w in enumerate(curve.weights, start=1):
        weights.SetValue(i, float(w))
    return Geom_BezierCurve(poles, weights)


def xyz(point) -> np.ndarray:  # noqa: ANN001 - gp_Pnt
    return np.array([point.X(), point.Y(), point.Z()])


def worst_deviation(curve: polarcad.BezierCurve, a: float, b: float, exported, samples: int = 11) -> float:  # noqa: ANN001
    """max over s of |exported.Value(s) - original.Value(a + (b - a) s)| / (d eps scale).

    The scale is the evaluation's condition scale: the running-error scale of
    the original's evaluation at u plus that of the piece's control points
    (sum_i B_i(s) S_i, S_i from error_scale), in homogeneous coordinates, divided
    by the weight for a rational curve. Both sides are Geom_*::Value (accurate),
    never an adaptor.
    """
    original = raw_geom(curve)
    homogeneous = np.zeros((curve.degree + 1, 4))
    homogeneous[:, : curve.dim] = curve.homogeneous_points[:, :-1]
    homogeneous[:, 3] = curve.homogeneous_points[:, -1]
    piece_scale = polarcad.BezierCurve(error_scale(homogeneous, a, b))
    worst = 0.0
    for s in np.linspace(0.0, 1.0, samples):
        u = a + (b - a) * s
        value = xyz(original.Value(u))
        error = np.abs(xyz(exported.Value(s)) - value)
        scale = error_scale(homogeneous, u, u)[0] + piece_scale(s)
        weight = abs(polarcad.BezierCurve(homogeneous)(u)[3])
        bound = (scale[:3] + np.abs(value) * scale[3]) / weight
        ratio = np.divide(error, curve.degree * EPS * bound, out=np.zeros(3), where=error != 0)
        worst = max(worst, float(np.max(ratio)))
    return worst
