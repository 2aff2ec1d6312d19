"""B-splines, periodic B-splines and conics through polarcad.occt: exact pieces checked against OCCT's Value."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import convert, edges
from tests.core.test_bspline import random_bspline
from tests.occt.edge_kinds import periodic_bspline
from tests.occt.support import conic_residual, deviation_at, xyz

from OCP.BRep import BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Curve
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.Geom import Geom_BSplineCurve, Geom_Circle, Geom_Ellipse, Geom_Hyperbola, Geom_Line, Geom_Parabola
from OCP.GeomAbs import GeomAbs_Circle
from OCP.gp import gp_Ax1, gp_Ax2, gp_Dir, gp_Pnt
from OCP.TopExp import TopExp


def test_bspline_round_trip_is_bit_for_bit() -> None:
    rng = np.random.default_rng(1)
    for clamped in (True, False):
        for rational in (False, True):
            curve = random_bspline(rng, 3, clamped, False, rational)
            geom = polarcad.to_occt(curve)
            assert isinstance(geom, Geom_BSplineCurve) and geom.IsRational() == rational
            back = convert._read_bspline(geom)
            assert back == curve


@pytest.mark.parametrize("degree", [1, 2, 3, 5, 9, 17, 25])
@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("clamped", [True, False])
def test_trimmed_bsplines_match_occt_value(degree: int, rational: bool, clamped: bool) -> None:
    rng = np.random.default_rng(degree * 4 + rational * 2 + clamped)
    curve = random_bspline(rng, degree, clamped, False, rational)
    geom = polarcad.to_occt(curve)
    start, end = curve.domain
    inner = sorted(rng.uniform(start, end, 2).tolist())
    for a, b in [(start, end), tuple(inner), (inner[1], inner[0])]:
        edge = edges.trim_edge(geom, a, b)
        assert BRepCheck_Analyzer(edge).IsValid()
        exported = BRep_Tool.Curve_s(edge, 0.0, 0.0)
        assert BRep_Tool.Range_s(edge) == (min(a, b), max(a, b))
        worst = 0.0
        for t in np.linspace(min(a, b), max(a, b), 9):
            native = a + b - t if a > b else t
            worst = max(worst, deviation_at(geom, exported, native, t))
        assert worst <= 16 * degree, f"[{a}, {b}]: {worst:.3g}"


@pytest.mark.parametrize("rational", [False, True])
def test_bezier_edges_of_a_bspline_edge(rational: bool) -> None:
    rng = np.random.default_rng(7 + rational)
    curve = random_bspline(rng, 3, True, False, rational)
    geom = polarcad.to_occt(curve)
    start, end = curve.domain
    a, b = start + 0.1 * (end - start), end - 0.2 * (end - start)
    edge = BRepBuilderAPI_MakeEdge(geom, a, b).Edge()
    pieces = edges.bezier_edges(edge)
    piece_curves = edges.bezier_pieces(edge)
    assert len(pieces) == len(piece_curves) >= 1
    for left, right in zip(pieces[:-1], pieces[1:], strict=True):
        assert TopExp.LastVertex_s(left).IsSame(TopExp.FirstVertex_s(right))
    for left, right in zip(piece_curves[:-1], piece_curves[1:], strict=True):
        assert left.points[-1].tobytes() == right.points[0].tobytes()
    restricted = polarcad.from_occt(edge)
    for k, piece in zip(restricted.spans, pieces, strict=True):
        assert BRepCheck_Analyzer(piece).IsValid()
        left, right = restricted.knots[k], restricted.knots[k + 1]
        exported = BRep_Tool.Curve_s(piece, 0.0, 0.0)
        for s in (0.0, 0.37, 1.0):
            assert deviation_at(geom, exported, left + (right - left) * s, s) <= 16 * 3


def test_periodic_bspline_is_unperiodized_and_trimmed_across_its_seam() -> None:
    geom = periodic_bspline()
    curve = polarcad.from_occt(geom)
    start, end = geom.FirstParameter(), geom.LastParameter()
    period = geom.Period()
    for t in np.linspace(start, end, 13):
        assert deviation_at(geom, polarcad.to_occt(curve), t, t) <= 64
    across = (end - 0.2 * period, end + 0.3 * period)
    edge = edges.trim_edge(geom, *across)
    assert BRepCheck_Analyzer(edge).IsValid()
    exported = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    for t in np.linspace(*across, 11):
        value, expected = xyz(exported.Value(t)), xyz(geom.Value(t))
        assert np.max(np.abs(value - expected)) <= 64 * 2.0**-52 * (1 + np.max(np.abs(expected)))


FRAME = gp_Ax2(gp_Pnt(1.0, -2.0, 0.5), gp_Dir(0.3, 0.4, 0.866), gp_Dir(0.9165151389911680, -0.4, 0.0))

CONICS = {
    "circle": lambda: Geom_Circle(FRAME, 2.5),
    "ellipse": lambda: Geom_Ellipse(FRAME, 3.0, 1.25),
    "hyperbola": lambda: Geom_Hyperbola(FRAME, 2.0, 0.75),
    "parabola": lambda: Geom_Parabola(FRAME, 0.8),
    "line": lambda: Geom_Line(gp_Ax1(gp_Pnt(1.0, 2.0, 3.0), gp_Dir(0.6, 0.0, 0.8))),
}


@pytest.mark.parametrize("kind", sorted(CONICS))
@pytest.mark.parametrize(("a", "b"), [(0.3, 1.1), (-0.7, 2.9), (2.9, -0.7), (0.0, 2 * math.pi)])
def test_conic_pieces_are_exact_rational_forms(kind: str, a: float, b: float) -> None:
    geom = CONICS[kind]()
    if kind in ("line", "parabola", "hyperbola") and b - a == 2 * math.pi:
        a, b = -1.5, 1.75
    edge = edges.trim_edge(BRepBuilderAPI_MakeEdge(geom, min(a, b), max(a, b)).Edge(), a, b, keep_kind=False)
    assert BRepCheck_Analyzer(edge).IsValid()
    exported = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    first, last = BRep_Tool.Range_s(edge)
    # the ends are OCCT's own values, bit for bit
    assert xyz(exported.Value(first)).tobytes() == xyz(geom.Value(a)).tobytes()
    whole_turn = abs(b - a) == 2 * math.pi  # closed by one point: Value(2 pi) is 1 ulp off Value(0)
    assert xyz(exported.Value(last)).tobytes() == xyz(geom.Value(a if whole_turn else b)).tobytes()
    for s in np.linspace(first, last, 17):
        assert conic_residual(geom, xyz(exported.Value(s))) <= 64
    curve = polarcad.from_occt(edge)
    if isinstance(curve, polarcad.BSplineCurve):  # circles, ellipses, hyperbolas: the native parameter at every knot
        assert curve.is_rational and curve.degree == 2
        for knot in sorted(set(curve.knots.tolist())):
            native = a + b - knot if a > b else knot
            expected = xyz(geom.Value(native))
            assert np.max(np.abs(xyz(exported.Value(knot)) - expected)) <= 16 * 2.0**-52 * (1 + np.max(np.abs(expected)))
    pieces = edges.bezier_edges(edge)
    for left, right in zip(pieces[:-1], pieces[1:], strict=True):
        assert TopExp.LastVertex_s(left).IsSame(TopExp.FirstVertex_s(right))


def test_a_full_circle_is_one_closed_edge_and_longer_is_refused() -> None:
    circle = Geom_Circle(FRAME, 1.0)
    edge = edges.trim_edge(circle, 0.0, 2 * math.pi)
    assert BRepCheck_Analyzer(edge).IsValid()
    assert len(edges.bezier_pieces(edge)) == 4
    assert BRepAdaptor_Curve(edge).GetType() == GeomAbs_Circle  # keep_kind: a whole circle stays a circle
    with pytest.raises(polarcad.InvalidParameterError, match=r"spans at most one period \(6.28"):
        edges.trim_edge(circle, 0.0, 7.0)
    with pytest.raises(polarcad.InvalidParameterError, match=r"spans at most one period"):
        edges.trim_edge(circle, 0.0, 7.0, keep_kind=False)


def test_bspline_trim_outside_the_domain_needs_extrapolate() -> None:
    curve = polarcad.BSplineCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], [0, 0, 0, 0.5, 1, 1, 1])
    geom = polarcad.to_occt(curve)
    with pytest.raises(polarcad.InvalidParameterError, match="extrapolate=True"):
        edges.trim_edge(geom, 0.5, 1.5)
    edge = edges.trim_edge(geom, 0.5, 1.5, extrapolate=True)
    assert BRepCheck_Analyzer(edge).IsValid()
