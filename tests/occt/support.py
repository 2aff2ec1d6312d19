"""Shared checks for the OCCT tests: raw OCP originals and the evaluation comparison."""

from __future__ import annotations

import numpy as np

import polarcad
from polarcad.core.blossom import error_scale

EPS = 2.0**-52


def raw_geom(curve: polarcad.BezierCurve):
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


def xyz(point) -> np.ndarray:
    return np.array([point.X(), point.Y(), point.Z()])


def worst_deviation(curve: polarcad.BezierCurve, a: float, b: float, exported, samples: int = 11) -> float:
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


def _abs_curve_value(geom, t: float) -> np.ndarray:
    """sum |N_i(t)| |w_i P_i| and sum |N_i| w_i (homogeneous scale) for a Bezier or B-spline geom, via polarcad."""
    import polarcad.occt.convert as convert

    from OCP.Geom import Geom_BezierCurve

    # the geom's own poles and knots (a periodic curve unperiodized, not clamped)
    curve = convert.read_bezier(geom) if isinstance(geom, Geom_BezierCurve) else convert._read_bspline(geom)
    homogeneous = np.abs(curve.homogeneous_points)
    if isinstance(curve, polarcad.BezierCurve):
        first, last = 0.0, 1.0
        scale_curve = polarcad.BezierCurve(homogeneous)
        return scale_curve((t - first) / (last - first))
    scale_curve = polarcad.BSplineCurve(homogeneous, curve.knots)
    return scale_curve(t, extrapolate=True)


def deviation_at(geom, exported, t: float, s: float) -> float:
    """|exported.Value(s) - geom.Value(t)| in units of eps * (curve scale + |t| |C'(t)|), Bezier / B-spline geoms."""
    from OCP.gp import gp_Pnt, gp_Vec

    point, tangent = gp_Pnt(), gp_Vec()
    geom.D1(t, point, tangent)  # only for the tangent: D1's point is not Value's
    value = xyz(geom.Value(t))
    error = np.abs(xyz(exported.Value(s)) - value)
    scale = _abs_curve_value(geom, t)
    weight = float(np.min([geom.Weight(i) for i in range(1, geom.NbPoles() + 1)]))  # w(t) >= the least weight
    bound = (scale[:3] + np.abs(value) * scale[3]) / weight
    bound = bound + abs(t) * np.abs(xyz(tangent))  # the parameter t itself carries eps |t|
    return float(np.max(np.divide(error, EPS * bound, out=np.zeros(3), where=error != 0)))


def conic_residual(geom, point: np.ndarray) -> float:
    """How far ``point`` is from a circle / ellipse / hyperbola / parabola / line, in units of eps * its size."""
    from OCP.Geom import Geom_Circle, Geom_Hyperbola, Geom_Line, Geom_Parabola

    if isinstance(geom, Geom_Line):
        frame = geom.Position()
        origin, direction = xyz(frame.Location()), xyz(frame.Direction())
        offset = point - origin
        distance = np.linalg.norm(offset - np.dot(offset, direction) * direction)
        return float(distance / (EPS * (np.linalg.norm(offset) + np.linalg.norm(origin) + 1e-300)))
    frame = geom.Position()
    center, x_axis, y_axis = xyz(frame.Location()), xyz(frame.XDirection()), xyz(frame.YDirection())
    offset = point - center
    x, y = float(np.dot(offset, x_axis)), float(np.dot(offset, y_axis))
    z = float(np.dot(offset, np.cross(x_axis, y_axis)))
    size = np.linalg.norm(offset) + np.linalg.norm(center)
    if isinstance(geom, Geom_Parabola):
        focal = geom.Focal()
        residual = abs(x - y * y / (4 * focal)) / (EPS * (size + y * y / (4 * focal)))
    else:
        if isinstance(geom, Geom_Circle):
            major = minor = geom.Radius()
        else:
            major, minor = geom.MajorRadius(), geom.MinorRadius()
        sign = -1.0 if isinstance(geom, Geom_Hyperbola) else 1.0
        residual = abs((x / major) ** 2 + sign * (y / minor) ** 2 - 1.0) / (EPS * (1 + (x / major) ** 2 + (y / minor) ** 2))
    return float(max(residual, abs(z) / (EPS * size)))


def check_real_edge(edge) -> None:
    """Trim a real edge at several native sub-intervals and cut it into Bezier pieces; check each against OCCT."""
    from polarcad.occt import convert, edges

    from OCP.BRep import BRep_Tool
    from OCP.BRepCheck import BRepCheck_Analyzer
    from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve
    from OCP.TopExp import TopExp

    geom, first, last = convert.native_curve(edge)
    length = last - first
    intervals = [(first, last), (first + 0.2 * length, first + 0.7 * length), (first + 0.9 * length, first + 0.35 * length)]
    for a, b in intervals:
        trimmed = edges.trim_edge(edge, a, b)
        assert BRepCheck_Analyzer(trimmed).IsValid()
        exported = BRep_Tool.Curve_s(trimmed, 0.0, 0.0)
        low, high = BRep_Tool.Range_s(trimmed)
        if isinstance(geom, Geom_BezierCurve):
            degree = geom.Degree()
            worst = max(deviation_at(geom, exported, a + (b - a) * s, s) for s in np.linspace(0, 1, 7))
        elif isinstance(geom, Geom_BSplineCurve):
            degree = geom.Degree()
            worst = max(deviation_at(geom, exported, a + b - t if a > b else t, t) for t in np.linspace(low, high, 7))
        else:  # lines and conics: the same point set, the native ends bit for bit
            degree = 1
            worst = max(conic_residual(geom, xyz(exported.Value(t))) for t in np.linspace(low, high, 7)) / 8
            start_gap = float(np.abs(xyz(exported.Value(low)) - xyz(geom.Value(a))).max())
            if a < b:
                assert start_gap == 0.0
            else:  # the reversed native curve (Reversed(), ReversedParameter): the same point to a few ulps
                assert start_gap <= 4 * EPS * max(1.0, float(np.abs(xyz(geom.Value(a))).max()))
        assert worst <= 16 * degree, f"{type(geom).__name__} on [{a}, {b}]: {worst:.3g}"
    pieces = edges.bezier_edges(edge)
    assert pieces
    for piece in pieces:
        assert BRepCheck_Analyzer(piece).IsValid()
        assert isinstance(BRep_Tool.Curve_s(piece, 0.0, 0.0), Geom_BezierCurve)
    for left, right in zip(pieces[:-1], pieces[1:], strict=True):
        assert TopExp.LastVertex_s(left).IsSame(TopExp.FirstVertex_s(right))
