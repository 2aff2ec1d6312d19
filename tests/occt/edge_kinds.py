"""Edges of every kind polarcad converts, forward or reversed, in place or moved: shared by the position tests."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

import polarcad
from polarcad.occt import compat
from tests.core.test_bspline import random_bspline

from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.Geom import Geom_BSplineCurve, Geom_Circle, Geom_Ellipse, Geom_Hyperbola, Geom_Line, Geom_Parabola
from OCP.GeomAPI import GeomAPI_Interpolate
from OCP.gp import gp_Ax1, gp_Ax2, gp_Dir, gp_Pnt, gp_Trsf, gp_Vec
from OCP.TopAbs import TopAbs_FORWARD, TopAbs_REVERSED
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS_Edge

FRAME = gp_Ax2(gp_Pnt(1.0, -2.0, 0.5), gp_Dir(0.3, 0.4, 0.866), gp_Dir(0.9165151389911680, -0.4, 0.0))


def periodic_bspline() -> Geom_BSplineCurve:
    """A periodic cubic B-spline interpolating 9 points (OCCT's own periodic layout)."""
    points = [(math.cos(k * 0.7), math.sin(k * 0.7) * 0.6, 0.1 * k % 0.3) for k in range(9)]
    array = compat.point_array(np.array(points))
    try:
        from OCP.TColgp import TColgp_HArray1OfPnt as HArray
    except ImportError:  # pragma: no cover - OCP 8.0 naming
        from OCP.collections import HArray1_gp_Pnt as HArray
    handle = HArray(1, len(points))
    for index in range(1, len(points) + 1):
        handle.SetValue(index, array.Value(index))
    interpolate = GeomAPI_Interpolate(handle, True, 1e-9)
    interpolate.Perform()
    geom = interpolate.Curve()
    assert geom.IsPeriodic()
    return geom


def _bezier() -> Any:
    points = np.random.default_rng(3).uniform(-4, 4, (6, 3))
    return polarcad.to_occt(polarcad.BezierCurve(points, [1.0, 0.7, 1.3, 0.9, 1.1, 1.0]))


def _bspline() -> Any:
    return polarcad.to_occt(random_bspline(np.random.default_rng(4), 3, True, False, True))


def _periodic_range() -> tuple[float, float]:
    geom = periodic_bspline()
    start, period = geom.FirstParameter(), geom.Period()
    return start + 0.6 * period, start + 1.3 * period  # across the seam


def _full_periodic() -> tuple[float, float]:
    geom = periodic_bspline()
    return geom.FirstParameter(), geom.LastParameter()


def _spline_range(fractions: tuple[float, float]) -> Callable[[], tuple[float, float]]:
    def inner() -> tuple[float, float]:
        geom = _bspline()
        start, end = geom.FirstParameter(), geom.LastParameter()
        return start + fractions[0] * (end - start), start + fractions[1] * (end - start)
    return inner


KINDS: dict[str, tuple[Callable[[], Any], Callable[[], tuple[float, float]]]] = {
    "line": (lambda: Geom_Line(gp_Ax1(gp_Pnt(1.0, 2.0, 3.0), gp_Dir(0.6, 0.0, 0.8))), lambda: (-3.0, 7.5)),
    "circle": (lambda: Geom_Circle(FRAME, 2.5), lambda: (3 * math.pi / 2, 2 * math.pi)),
    "big arc across 0": (lambda: Geom_Circle(FRAME, 400.0), lambda: (-2.0, 3.5)),
    "small arc": (lambda: Geom_Circle(FRAME, 0.01), lambda: (0.3, 0.9)),
    "ellipse": (lambda: Geom_Ellipse(FRAME, 3.0, 1.25), lambda: (0.5, 5.9)),
    "parabola": (lambda: Geom_Parabola(FRAME, 0.8), lambda: (-2.0, 3.0)),
    "hyperbola": (lambda: Geom_Hyperbola(FRAME, 2.0, 0.75), lambda: (-1.2, 2.3)),
    "bezier": (_bezier, lambda: (0.2, 0.85)),
    "bspline": (_bspline, _spline_range((0.15, 0.8))),
    "periodic bspline": (periodic_bspline, _periodic_range),
    "full circle": (lambda: Geom_Circle(FRAME, 1.5), lambda: (0.0, 2 * math.pi)),
    "full ellipse": (lambda: Geom_Ellipse(FRAME, 3.0, 1.25), lambda: (1.0, 1.0 + 2 * math.pi)),
    "full periodic bspline": (periodic_bspline, _full_periodic),
}
CLOSED = ("full circle", "full ellipse", "full periodic bspline")
MOTION = gp_Trsf()
MOTION.SetRotation(gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(1.0, 1.0, 0.3)), 0.7)
_SHIFT = gp_Trsf()
_SHIFT.SetTranslation(gp_Vec(5.0, -3.0, 2.0))
MOTION = _SHIFT.Multiplied(MOTION)


def edge_on(geom: Any, first: float, last: float) -> TopoDS_Edge:
    """An edge of ``geom`` with the range exactly [first, last] (OCCT's MakeEdge would move a periodic range)."""
    builder = BRep_Builder()
    edge = TopoDS_Edge()
    builder.MakeEdge(edge, geom, 1e-7)
    start = BRepBuilderAPI_MakeVertex(geom.Value(first)).Vertex()
    closed = geom.IsPeriodic() and abs(last - first - geom.Period()) < 1e-12
    end = start if closed else BRepBuilderAPI_MakeVertex(geom.Value(last)).Vertex()
    builder.Add(edge, start.Oriented(TopAbs_FORWARD))
    builder.Add(edge, end.Oriented(TopAbs_REVERSED))
    builder.Range(edge, first, last)
    assert BRepCheck_Analyzer(edge).IsValid()
    return edge


def make_edge(kind: str, reversed_: bool = False, moved: bool = False) -> TopoDS_Edge:
    """The edge of ``kind`` (a name of :data:`KINDS`), reversed and/or moved by :data:`MOTION` on request."""
    geom_of, range_of = KINDS[kind]
    edge = edge_on(geom_of(), *range_of())
    if moved:
        edge = compat.as_edge(edge.Moved(TopLoc_Location(MOTION)))
    return compat.as_edge(edge.Reversed()) if reversed_ else edge


def value(edge: TopoDS_Edge, u: float) -> np.ndarray:
    """OCCT's ``Geom_Curve::Value(u)`` of the edge's located curve."""
    point = BRep_Tool.Curve_s(edge, 0.0, 0.0).Value(float(u))
    return np.array([point.X(), point.Y(), point.Z()])


def part_size(edge: TopoDS_Edge) -> float:
    """The scale of the ulps of point comparisons: the largest coordinate of the exact curve's points (and centre)."""
    curve = polarcad.from_occt(edge)
    geom = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    size = float(np.abs(curve.points).max())
    if hasattr(geom, "Position"):
        location = geom.Position().Location()
        size = max(size, abs(location.X()), abs(location.Y()), abs(location.Z()))
    return size
