"""polarcad.cadquery in real CadQuery scripts (skipped where CadQuery is absent)."""

from __future__ import annotations

import math

import numpy as np
import pytest

cq = pytest.importorskip("cadquery")

import polarcad
from polarcad.cadquery import bezier_edges, from_edge, to_edge, trim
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
    assert isinstance(edge, cq.Edge) and edge.geomType() == "BEZIER"
    check_exact_edge(edge.wrapped, curve)
    assert from_edge(edge) == curve


def test_trim_uses_the_native_parameters_of_the_curve() -> None:
    curve = polarcad.BezierCurve(np.random.default_rng(2).normal(size=(5, 3)))
    edge = to_edge(curve)
    for a, b in [(0.2, 0.6), (0.9, 0.1), (-0.3, 1.2)]:
        piece = trim(edge, a, b)
        check_exact_edge(piece.wrapped, curve.segment(a, b))
        assert from_edge(piece) == curve.segment(a, b)


def test_bezier_edges_cover_the_edge() -> None:
    edge = cq.Edge.makeBezier([cq.Vector(0, 0, 0), cq.Vector(1, 2, 0), cq.Vector(3, 1, 0)])
    (piece,) = bezier_edges(edge)
    check_exact_edge(piece.wrapped)
    assert piece.startPoint().toTuple() == edge.startPoint().toTuple()


def test_degree_26_is_refused_and_25_exported() -> None:
    points = np.random.default_rng(3).normal(size=(27, 3))
    check_exact_edge(to_edge(polarcad.BezierCurve(points[:26])).wrapped)
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25"):
        to_edge(polarcad.BezierCurve(points))
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25"):
        cq.Workplane().bezier_segment([tuple(p) for p in points])


def test_from_edge_wants_an_edge() -> None:
    with pytest.raises(polarcad.UnsupportedCurveError, match="expected a cadquery.Edge, got str"):
        from_edge("edge")


def test_a_workplane_chain_of_segments_extrudes_to_a_valid_solid() -> None:
    workplane = (
        cq.Workplane("XY")
        .bezier_segment([(-2, 0), (0, 4), (2, 0)], 0.25, 0.75)
        .lineTo(1, -1.5)
        .bezier_segment([(2, 0), (0, -4), (-2, 0)], 0.25, 0.75)
        .close()
        .extrude(2.0)
    )
    solid = workplane.val()
    assert solid.isValid()
    for edge in workplane.edges("%BEZIER").vals():
        check_exact_edge(edge.wrapped)
    assert abs(solid.Volume() - 2.0 * 22.0 / 3.0) <= 64 * EPS * solid.Volume()


def test_workplane_segments_are_placed_in_local_coordinates() -> None:
    piece = cq.Workplane("XZ", origin=(0, 0, 5)).bezier_segment([(0, 0), (1, 1), (2, 0)], 0.5, 1.0).val()
    assert piece.startPoint().toTuple() == (1.0, 0.0, 5.5)
    assert piece.endPoint().toTuple() == (2.0, 0.0, 5.0)
    construction = cq.Workplane().bezier_segment([(0, 0), (1, 1)], forConstruction=True)
    assert construction.ctx.pendingEdges == []
    wire = cq.Workplane().bezier_segment([(0, 0), (1, 1), (2, 0)], makeWire=True).val()
    assert isinstance(wire, cq.Wire)


def test_rational_workplane_segments_make_an_exact_disk() -> None:
    quarter = [(1, 0), (1, 1), (0, 1)]
    workplane = cq.Workplane("XY")
    for c, s in [(1, 0), (0, 1), (-1, 0), (0, -1)]:
        workplane = workplane.bezier_segment(
            [(c * x - s * y, s * x + c * y) for x, y in quarter], weights=[1, SQRT_HALF, 1]
        )
    disk = workplane.close().extrude(1.0)
    solid = disk.val()
    assert solid.isValid()
    for edge in disk.edges("%BEZIER").vals():
        geom = BRep_Tool.Curve_s(edge.wrapped, 0.0, 0.0)
        for t in np.linspace(0, 1, 9):
            x, y, _ = xyz(geom.Value(t))
            assert abs(math.hypot(x, y) - 1.0) <= 4 * EPS
    # the bottom face's area by OCCT's finest surface integration (its volume integration is only 1e-11)
    properties = GProp_GProps()
    BRepGProp.SurfaceProperties_s(disk.faces("<Z").val().wrapped, properties, 1e-13)
    assert abs(properties.Mass() - math.pi) <= 16 * EPS * math.pi


def test_includecurrent_adds_the_current_point_as_first_control_point() -> None:
    chain = cq.Workplane().moveTo(0, 0).lineTo(1, 0).bezier_segment([(2, 1), (3, 0)], includeCurrent=True)
    piece = chain.val()
    assert piece.startPoint().toTuple() == (1.0, 0.0, 0.0)
    assert from_edge(piece).degree == 2


def _real_edges() -> dict[str, list]:
    glyphs = cq.Workplane().text("polarcad", 10, 1).edges().vals()
    filleted = cq.Workplane().box(10, 10, 10).edges().fillet(2).edges().vals()
    points = [cq.Vector(*p) for p in [(0, 0, 0), (1, 2, 0), (3, 1, 0), (4, 3, 0), (6, 0, 0)]]
    spline = cq.Edge.makeSpline(points)
    periodic = cq.Edge.makeSpline([cq.Vector(*p) for p in [(0, 0, 0), (2, 1, 0), (3, 3, 0), (1, 4, 0), (-1, 2, 0)]], periodic=True)
    return {
        "glyph outlines": glyphs[::9],
        "fillet edges": [e for e in filleted if e.geomType() == "CIRCLE"][:4] + [e for e in filleted if e.geomType() == "LINE"][:2],
        "splines": [spline, periodic],
        "circles and ellipses": [cq.Edge.makeCircle(3), cq.Edge.makeEllipse(3, 1.5), cq.Edge.makeCircle(2, angle1=30, angle2=200)],
    }


@pytest.mark.parametrize("kind", ["glyph outlines", "fillet edges", "splines", "circles and ellipses"])
def test_real_edges_trim_and_cut_into_exact_bezier_pieces(kind: str) -> None:
    from tests.occt.support import check_real_edge

    for edge in _real_edges()[kind]:
        check_real_edge(edge.wrapped)
        pieces = bezier_edges(edge)
        assert all(piece.geomType() == "BEZIER" for piece in pieces)
        for left, right in zip(pieces, pieces[1:]):
            assert from_edge(left).points[-1].tobytes() == from_edge(right).points[0].tobytes()
        first, last = BRep_Tool.Range_s(edge.wrapped)
        assert trim(edge, first + 0.25 * (last - first), first + 0.5 * (last - first)).isValid()
