"""polarcad.occt.edges.trim_edge (issue 12): the edge's range is the rule, lines and conics stay their kind."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import compat, edges
from tests.occt.edge_kinds import CLOSED, FRAME, KINDS, make_edge, part_size, value

from OCP.BRep import BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Curve
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.Geom import Geom_BSplineCurve, Geom_Circle, Geom_Ellipse, Geom_Line
from OCP.GeomAbs import (
    GeomAbs_BezierCurve,
    GeomAbs_BSplineCurve,
    GeomAbs_Circle,
    GeomAbs_Ellipse,
    GeomAbs_Hyperbola,
    GeomAbs_Line,
    GeomAbs_Parabola,
)
from OCP.TopAbs import TopAbs_FORWARD
from OCP.TopExp import TopExp

NATIVE_TYPES = {
    "line": GeomAbs_Line, "circle": GeomAbs_Circle, "big arc across 0": GeomAbs_Circle, "small arc": GeomAbs_Circle,
    "ellipse": GeomAbs_Ellipse, "parabola": GeomAbs_Parabola, "hyperbola": GeomAbs_Hyperbola,
    "full circle": GeomAbs_Circle, "full ellipse": GeomAbs_Ellipse,
}
OPEN = [kind for kind in KINDS if kind not in CLOSED]


def _ends(edge) -> tuple[np.ndarray, np.ndarray]:
    first, last = (BRep_Tool.Pnt_s(vertex) for vertex in (TopExp.FirstVertex_s(edge), TopExp.LastVertex_s(edge)))
    return np.array([first.X(), first.Y(), first.Z()]), np.array([last.X(), last.Y(), last.Z()])


@pytest.mark.parametrize("kind", OPEN)
@pytest.mark.parametrize("moved", [False, True])
def test_ends_outside_the_edge_are_refused_naming_the_range(kind: str, moved: bool) -> None:
    edge = make_edge(kind, moved=moved)
    first, last = BRep_Tool.Range_s(edge)
    outside = last + 0.1 * (last - first)
    with pytest.raises(polarcad.InvalidParameterError, match=rf"b = {outside!r} lies outside the edge's range \[{first!r}, {last!r}\]"):
        edges.trim_edge(edge, first, outside)
    with pytest.raises(polarcad.InvalidParameterError, match=r"a = .* lies outside .*pass extrapolate=True"):
        edges.trim_edge(edge, first - 0.1 * (last - first), last, keep_kind=False)
    piece = edges.trim_edge(edge, first, outside, extrapolate=True)  # the advice works
    assert BRepCheck_Analyzer(piece).IsValid()
    assert np.abs(_ends(piece)[1] - value(edge, outside)).max() <= 64 * 2.0**-52 * part_size(edge)


@pytest.mark.parametrize("kind", OPEN)
def test_round_off_past_the_ends_is_put_on_them(kind: str) -> None:
    edge = make_edge(kind)
    first, last = BRep_Tool.Range_s(edge)
    ulp = math.ulp(max(abs(first), abs(last)))
    piece = edges.trim_edge(edge, first - 4 * ulp, last + 4 * ulp)
    start, end = _ends(piece)
    scale = 16 * 2.0**-52 * part_size(edge)
    assert np.abs(start - value(edge, first)).max() <= scale and np.abs(end - value(edge, last)).max() <= scale
    with pytest.raises(polarcad.InvalidParameterError, match="outside"):
        edges.trim_edge(edge, first, last + 5 * ulp * (2 if kind == "small arc" else 1))


def test_bare_curves_are_checked_against_their_own_domain() -> None:
    bezier = polarcad.to_occt(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]))
    with pytest.raises(polarcad.InvalidParameterError, match=r"b = 3.0 lies outside the Geom_BezierCurve's range \[0.0, 1.0\]"):
        edges.trim_edge(bezier, 0.5, 3.0)
    assert BRepCheck_Analyzer(edges.trim_edge(bezier, 0.5, 3.0, extrapolate=True)).IsValid()
    assert BRepCheck_Analyzer(edges.segment_edge(polarcad.BezierCurve([[0.0], [1.0], [3.0]]), 0.5, 3.0)).IsValid()
    line = Geom_Line(FRAME.Location(), FRAME.Direction())
    assert BRep_Tool.Range_s(edges.trim_edge(line, -1e6, 1e6)) == (-1e6, 1e6)  # unbounded
    circle = Geom_Circle(FRAME, 1.0)
    assert BRepCheck_Analyzer(edges.trim_edge(circle, 5.0, 8.0)).IsValid()  # periodic: any angles, a turn at most
    with pytest.raises(polarcad.InvalidParameterError, match=r"spans at most one period \(6.283185307179586\)"):
        edges.trim_edge(circle, 0.0, 7.0)


@pytest.mark.parametrize("kind", list(NATIVE_TYPES))
@pytest.mark.parametrize("moved", [False, True])
@pytest.mark.parametrize("backwards", [False, True])
def test_lines_and_conics_keep_their_kind(kind: str, moved: bool, backwards: bool) -> None:
    edge = make_edge(kind, moved=moved)
    first, last = BRep_Tool.Range_s(edge)
    a, b = first + 0.2 * (last - first), first + 0.65 * (last - first)
    if backwards:
        a, b = b, a
    piece = edges.trim_edge(edge, a, b)
    assert BRepCheck_Analyzer(piece).IsValid() and piece.Orientation() == TopAbs_FORWARD
    adaptor = BRepAdaptor_Curve(piece)
    assert adaptor.GetType() == NATIVE_TYPES[kind]
    start, end = _ends(piece)
    assert start.tobytes() == value(edge, a).tobytes() and end.tobytes() == value(edge, b).tobytes()  # OCCT's Value
    geom, original = BRep_Tool.Curve_s(piece, 0.0, 0.0), BRep_Tool.Curve_s(edge, 0.0, 0.0)
    low, high = BRep_Tool.Range_s(piece)
    for s in np.linspace(0.0, 1.0, 7):  # the same points, from a to b
        point = geom.Value(low + s * (high - low))
        expected = value(edge, a + s * (b - a))
        assert np.abs(np.array([point.X(), point.Y(), point.Z()]) - expected).max() <= 64 * 2.0**-52 * part_size(edge)
    if adaptor.GetType() == GeomAbs_Circle:
        circle = adaptor.Circle()
        assert circle.Radius() == original.Radius() and circle.Location().IsEqual(original.Location(), 0.0)
    exact = BRepAdaptor_Curve(edges.trim_edge(edge, a, b, keep_kind=False)).GetType()
    assert exact == (GeomAbs_BezierCurve if kind in ("line", "parabola") else GeomAbs_BSplineCurve)


def test_keep_kind_false_gives_the_exact_polynomial_or_rational_piece() -> None:
    circle = edges.trim_edge(make_edge("circle"), 5.0, 6.0, keep_kind=False)
    assert isinstance(BRep_Tool.Curve_s(circle, 0.0, 0.0), Geom_BSplineCurve)
    line = edges.trim_edge(make_edge("line"), 0.0, 1.0, keep_kind=False)
    assert BRep_Tool.Curve_s(line, 0.0, 0.0).DynamicType().Name() == "Geom_BezierCurve"


@pytest.mark.parametrize("kind", CLOSED)
def test_closed_edges_wrap_across_the_seam(kind: str) -> None:
    edge = make_edge(kind)
    first, last = BRep_Tool.Range_s(edge)
    period = last - first
    a, b = first + 0.8 * period, first + 1.3 * period  # across the seam
    for keep_kind in (True, False):
        piece = edges.trim_edge(edge, a, b, keep_kind=keep_kind)
        assert BRepCheck_Analyzer(piece).IsValid()
        start, end = _ends(piece)
        scale = 64 * 2.0**-52 * part_size(edge)
        assert np.abs(start - value(edge, a)).max() <= scale and np.abs(end - value(edge, b - period)).max() <= scale
    whole = edges.trim_edge(edge, first + 0.5 * period, first + 1.5 * period)  # a whole turn: one closed edge
    assert TopExp.FirstVertex_s(whole).IsSame(TopExp.LastVertex_s(whole))
    with pytest.raises(polarcad.InvalidParameterError, match="spans at most one period"):
        edges.trim_edge(edge, first, first + 1.01 * period)


def test_an_arc_takes_the_same_places_a_whole_turn_away() -> None:
    """OCCT moves ranges by whole turns (MakeEdge(circle, -0.7, 2.9) has [5.58, 9.18]): the given angles still work."""
    circle = Geom_Ellipse(FRAME, 3.0, 1.0)
    edge = BRepBuilderAPI_MakeEdge(circle, -0.7, 2.9).Edge()
    assert BRep_Tool.Range_s(edge)[0] > 5
    piece = edges.trim_edge(edge, -0.7, 2.9)
    start, end = _ends(piece)
    assert start.tobytes() == value(edge, -0.7).tobytes() and end.tobytes() == value(edge, 2.9).tobytes()
    with pytest.raises(polarcad.InvalidParameterError, match="outside the edge's range"):
        edges.trim_edge(edge, -0.7, 3.0)


def test_a_piece_too_short_for_occt_is_refused_clearly() -> None:
    with pytest.raises(polarcad.DegenerateCurveError, match="Precision::Confusion"):
        edges.trim_edge(make_edge("circle"), 5.0, 5.0 + 1e-9)


# ------------------------------------------------------------------------------------------ ordered wires


def _filleted_box_wires() -> list[list]:
    """The ordered outer wires (BRepTools_WireExplorer) of every face of a box with all edges filleted."""
    from OCP.BRepFilletAPI import BRepFilletAPI_MakeFillet
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    from OCP.BRepTools import BRepTools, BRepTools_WireExplorer
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer

    box = BRepPrimAPI_MakeBox(10.0, 8.0, 5.0).Shape()
    fillet = BRepFilletAPI_MakeFillet(box)
    explorer = TopExp_Explorer(box, TopAbs_EDGE)
    while explorer.More():
        fillet.Add(1.5, compat.as_edge(explorer.Current()))
        explorer.Next()
    wires = []
    faces = TopExp_Explorer(fillet.Shape(), TopAbs_FACE)
    while faces.More():
        face = compat.as_face(faces.Current())
        ordered = BRepTools_WireExplorer(BRepTools.OuterWire_s(face), face)
        wire = []
        while ordered.More():
            if not BRep_Tool.Degenerated_s(ordered.Current()):  # a point (the corners' seams): no curve
                wire.append(ordered.Current())
            ordered.Next()
        wires.append(wire)
        faces.Next()
    return wires


def test_oriented_curves_and_pieces_of_ordered_wires_chain_end_to_start() -> None:
    wires = _filleted_box_wires()
    broken = 0
    for wire in wires:
        for oriented in (False, True):
            curves = [polarcad.from_occt(edge, oriented=oriented) for edge in wire]
            joins = [np.abs(left.points[-1] - right.points[0]).max()  # clamped curves: the ends are the end points
                     for left, right in zip(curves, curves[1:] + curves[:1], strict=True)]
            if oriented:
                assert max(joins) <= 1e-9 * 10.0
            else:
                broken += sum(join > 1e-9 * 10.0 for join in joins)
        pieces = [piece for edge in wire for piece in edges.bezier_pieces(edge, oriented=True)]
        for left, right in zip(pieces, pieces[1:] + pieces[:1], strict=True):
            assert np.abs(left.points[-1] - right.points[0]).max() <= 1e-9 * 10.0
    assert broken > 0  # the raw curves do not chain: the test sees the difference


@pytest.mark.parametrize("start", [0.0, 1.0, math.pi, 3.0 * math.pi, -2.5])
@pytest.mark.parametrize("fraction", [0.0, 0.25, 0.5, 0.7])
@pytest.mark.parametrize("curve", ["ellipse", "circle"])
def test_a_whole_turn_of_a_closed_conic_is_one_closed_piece(curve: str, fraction: float, start: float) -> None:
    """Found on a corpus file (fusion_atf106_two_ellipses): fraction 0.5 -> 1.5 of a whole ellipse came to b - a one
    ulp above the period and was refused; a whole turn is now one turn exactly, its piece closed (equal ends)."""
    from polarcad.occt.positions import native_parameters

    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    frame = gp_Ax2(gp_Pnt(1.0, -2.0, 0.5), gp_Dir(0.0, 0.0, 1.0))
    geom = Geom_Ellipse(frame, 5.0, 2.0) if curve == "ellipse" else Geom_Circle(frame, 3.0)
    edge = BRepBuilderAPI_MakeEdge(geom, start, start + 2.0 * math.pi).Edge()
    a, b = native_parameters(edge, fraction, fraction + 1.0, by="fraction")
    assert abs(abs(b - a) - geom.Period()) <= 4 * math.ulp(max(abs(a), abs(b)))
    piece = polarcad.from_occt(edges.trim_edge(edge, a, b, keep_kind=False))
    assert piece.points[0].tolist() == piece.points[-1].tolist()
    native = edges.trim_edge(edge, a, b)
    assert BRepCheck_Analyzer(native).IsValid() and BRep_Tool.IsClosed_s(native)


@pytest.mark.parametrize("kind", CLOSED)
@pytest.mark.parametrize(("by", "start", "end"), [("normalized", 0.9, -0.1), ("fraction", 0.9, -0.1), ("normalized", 0.1, 1.1),
                                                  ("fraction", 0.35, -0.65), ("normalized", 0.0, -1.0)])
def test_a_whole_turn_across_the_seam_either_way_is_closed(kind: str, by: str, start: float, end: float) -> None:
    """Found on a corpus file (soliddesigner_k1, a periodic B-spline): normalized 0.9 -> -0.1 was refused as a curve
    whose ends differ by 1e-14 (the shift onto the unperiodized layout rounded b - a off the period)."""
    from polarcad.occt.positions import native_parameters

    edge = make_edge(kind)
    a, b = native_parameters(edge, start, end, by=by)
    piece = polarcad.from_occt(edges.trim_edge(edge, a, b, keep_kind=False))
    assert piece.points[0].tolist() == piece.points[-1].tolist()
