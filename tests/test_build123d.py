"""polarcad.build123d in real build123d scripts (skipped where build123d is absent)."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("build123d")

from build123d import BuildLine, BuildPart, BuildSketch, Edge, Plane, extrude, make_face

import polarcad
from polarcad.build123d import BezierSegment, bezier_edges, from_edge, to_edge, trim
from tests.occt.support import xyz
from tests.occt.test_edges import check_exact_edge

from OCP.BRep import BRep_Tool
from OCP.BRepGProp import BRepGProp
from OCP.GProp import GProp_GProps

EPS = 2.0**-52
SQRT_HALF = 2**-0.5


def test_to_edge_and_back() -> None:
    curve = polarcad.BezierCurve(np.random.default_rng(1).normal(size=(7, 3)))
    edge = to_edge(curve)
    assert isinstance(edge, Edge) and edge.geom_type.name == "BEZIER"
    check_exact_edge(edge.wrapped, curve)
    assert from_edge(edge) == curve


def test_trim_uses_the_native_parameters_of_the_curve() -> None:
    curve = polarcad.BezierCurve(np.random.default_rng(2).normal(size=(5, 3)))
    edge = to_edge(curve)
    for a, b in [(0.2, 0.6), (0.9, 0.1), (-0.3, 1.2)]:
        piece = trim(edge, a, b)
        check_exact_edge(piece.wrapped, curve.segment(a, b))
        assert from_edge(piece) == curve.segment(a, b)
    # An edge trimmed by build123d still trims in its curve's own parameters
    partial = edge.trim(0.25, 0.75)
    assert from_edge(trim(partial, 0.0, 0.5)) == curve.segment(0.0, 0.5)
    assert from_edge(partial) == curve.segment(*BRep_Tool.Range_s(partial.wrapped))


def test_bezier_edges_cover_the_edge() -> None:
    edge = Edge.make_bezier((0, 0), (1, 2), (3, 1), (4, 0))
    (piece,) = bezier_edges(edge)
    check_exact_edge(piece.wrapped)
    assert tuple(piece.start_point()) == tuple(edge.start_point())


def test_degree_25_is_exported_where_make_bezier_stops() -> None:
    points = np.random.default_rng(3).normal(size=(26, 3))
    with pytest.raises(ValueError, match="maximum number of control points is 25"):
        Edge.make_bezier(*map(tuple, points))
    check_exact_edge(to_edge(polarcad.BezierCurve(points)).wrapped)
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25"):
        to_edge(polarcad.BezierCurve(np.vstack([points, points[:1]])))


def test_from_edge_wants_an_edge() -> None:
    with pytest.raises(polarcad.UnsupportedCurveError, match="expected a build123d.Edge, got str"):
        from_edge("edge")


def test_a_profile_of_segments_extrudes_to_a_valid_solid() -> None:
    # A lens of two parabolic arcs, each a piece of a larger curve: only [0.25, 0.75] of each is used.
    big_top = [(-2, 0), (0, 4), (2, 0)]  # y = 4t(1-t)*2 ... the piece on [0.25, 0.75] runs from (-1, 1.5) to (1, 1.5)
    with BuildPart() as part:
        with BuildSketch(Plane.XY):
            with BuildLine():
                top = BezierSegment(big_top, 0.25, 0.75)
                right = BezierSegment([(1, 1.5), (1, -1.5)], 0.0, 1.0)
                bottom = BezierSegment([(2, 0), (0, -4), (-2, 0)], 0.25, 0.75)
                left = BezierSegment([(-1, -1.5), (-1, 1.5)], 0.0, 1.0)
            make_face()
        extrude(amount=2.0)
    solid = part.part
    assert solid.is_valid
    for segment in (top, right, bottom, left):
        check_exact_edge(segment.wrapped)
    # joins are exact: the top piece ends bitwise where the right line starts
    assert xyz_of(top.end_point()) == xyz_of(right.start_point())
    # area of the lens: 2 * integral of (piece height - 0) ... exact value 2 * (2 * 1.5 + 2 * 2 / 3 * 0.5) = 22/3
    volume = solid.volume
    assert abs(volume - 2.0 * 22.0 / 3.0) <= 64 * EPS * volume


def xyz_of(vector) -> tuple[float, float, float]:
    return tuple(vector)


def test_rational_segments_make_an_exact_disk() -> None:
    quarter = [(1, 0), (1, 1), (0, 1)]
    with BuildSketch() as sketch:
        with BuildLine():
            arcs = [
                BezierSegment([(c * x - s * y, s * x + c * y) for x, y in quarter], 0.0, 1.0, weights=[1, SQRT_HALF, 1])
                for c, s in [(1, 0), (0, 1), (-1, 0), (0, -1)]
            ]
        make_face()
    face = sketch.sketch.faces()[0]
    assert face.is_valid
    for arc in arcs:
        geom = BRep_Tool.Curve_s(arc.wrapped, 0.0, 0.0)
        for s in np.linspace(0, 1, 9):
            x, y, _ = xyz(geom.Value(s))
            assert abs(math.hypot(x, y) - 1.0) <= 4 * EPS
    # OCCT's surface integration at its finest setting (build123d's default .area is off by 2e-3 here)
    properties = GProp_GProps()
    BRepGProp.SurfaceProperties_s(face.wrapped, properties, 1e-13)
    assert abs(properties.Mass() - math.pi) <= 16 * EPS * math.pi


def _real_edges() -> dict[str, list[Edge]]:
    from build123d import Box, Text, fillet

    glyphs = Text("polarcad", 10).edges()
    filleted = fillet(Box(10, 10, 10).edges(), 2).edges()
    spline = Edge.make_spline([(0, 0), (1, 2), (3, 1), (4, 3), (6, 0)])
    periodic = Edge.make_spline([(0, 0), (2, 1), (3, 3), (1, 4), (-1, 2)], periodic=True)
    return {
        "glyph outlines": list(glyphs)[::3],
        "fillet edges": [e for e in filleted if e.geom_type.name == "CIRCLE"][:4] + [e for e in filleted if e.geom_type.name == "LINE"][:2],
        "splines": [spline, periodic],
        "circles and ellipses": [Edge.make_circle(3), Edge.make_ellipse(3, 1.5), Edge.make_circle(2, start_angle=30, end_angle=200)],
    }


@pytest.mark.parametrize("kind", ["glyph outlines", "fillet edges", "splines", "circles and ellipses"])
def test_real_edges_trim_and_cut_into_exact_bezier_pieces(kind: str) -> None:
    from tests.occt.support import check_real_edge

    for edge in _real_edges()[kind]:
        check_real_edge(edge.wrapped)
        pieces = bezier_edges(edge)
        assert all(piece.geom_type.name == "BEZIER" for piece in pieces)
        for left, right in zip(pieces, pieces[1:]):
            assert from_edge(left).points[-1].tobytes() == from_edge(right).points[0].tobytes()
        first, last = BRep_Tool.Range_s(edge.wrapped)
        piece = trim(edge, first + 0.25 * (last - first), first + 0.5 * (last - first))
        assert piece.is_valid
