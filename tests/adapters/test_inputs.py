"""Framework-native inputs (issue 12, items 6 and 7), with each stack's real classes.

build123d: its ``Vector``/``Vertex`` as control points of polarcad's curves;
``BezierSegment(*points, weights=, start=, end=)`` written like build123d's own
``Bezier`` and placed like it (workplanes, BuildSketch, ``Locations``), its pieces
exact. CadQuery: its ``Vector`` as control points; ``Workplane.bezier_segment``
taking one list like ``Workplane.bezier``, refusing a piece that does not start at
the current point unless ``connect=True``. Each half skips where its stack is absent.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import polarcad
from polarcad import InvalidCurveError, InvalidParameterError

try:
    import build123d as bd

    from polarcad.build123d import BezierSegment
except ImportError:
    bd = None
try:
    import cadquery as cq

    import polarcad.cadquery  # registers Workplane.bezier_segment
except ImportError:
    cq = None

needs_build123d = pytest.mark.skipif(bd is None, reason="build123d is not installed here: tested in .venv/build123d")
needs_cadquery = pytest.mark.skipif(cq is None, reason="CadQuery is not installed here: tested in .venv/cadquery")

EPS = 2.0**-52
ARCH = [(0.0, 0.0), (1.0, 2.0), (3.0, 1.5), (4.0, 0.0)]


def poles(edge: Any) -> tuple[np.ndarray, np.ndarray]:
    """The world poles and weights of an edge's Bezier curve (``Geom_Curve`` with the edge's Location applied)."""
    from OCP.BRep import BRep_Tool

    curve = BRep_Tool.Curve_s(edge.wrapped, 0.0, 0.0)
    count = curve.NbPoles()
    points = np.array([[curve.Pole(i).X(), curve.Pole(i).Y(), curve.Pole(i).Z()] for i in range(1, count + 1)])
    weights = np.array([curve.Weight(i) for i in range(1, count + 1)])
    return points, weights


def exact_piece(world: np.ndarray, start: float, end: float, weights: list[float] | None = None) -> np.ndarray:
    """The exact control points of the piece [start, end] of the curve with these (float) control points, as floats."""
    fractions = [[Fraction(value) for value in point] for point in world]
    exact_weights = None if weights is None else [Fraction(weight) for weight in weights]
    piece = polarcad.BezierCurve(fractions, exact_weights).segment(Fraction(start), Fraction(end))
    return np.array(piece.points, dtype=float)


def ulps(values: np.ndarray, reference: np.ndarray) -> float:
    """The largest difference in units of the last place of the reference's magnitude (max |coordinate|, at least 1)."""
    scale = max(1.0, float(np.max(np.abs(reference))))
    return float(np.max(np.abs(values - reference))) / (EPS * scale)


# ---------------------------------------------------------------------------------------------------- build123d


@needs_build123d
def test_build123d_vectors_and_vertices_are_control_points() -> None:
    vectors = [bd.Vector(0, 0), bd.Vertex(1, 2, 0), bd.Vector(3, 1.5, 0.5)]
    curve = polarcad.BezierCurve(vectors)
    assert curve.points.tolist() == [[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 1.5, 0.5]]
    assert polarcad.blossom(vectors, [0.5, 0.5]).tolist() == curve.evaluate([0.5])[0].tolist()
    spline = polarcad.BSplineCurve(vectors + [bd.Vector(4, 0, 0)], [0, 0, 0, 0.5, 1, 1, 1])
    assert spline.points[0].tolist() == [0.0, 0.0, 0.0]
    with pytest.raises(InvalidCurveError, match=r"ragged sequence \(a build123d or CadQuery Vector is 3-d"):
        polarcad.BezierCurve([(0, 0), bd.Vector(1, 2)])


@needs_build123d
@pytest.mark.parametrize(
    "arguments",
    [
        [(0, 0), (1, 2), (3, 1.5), (4, 0)],  # build123d's Bezier(*points) style
        [[(0, 0), (1, 2), (3, 1.5), (4, 0)]],  # one sequence
        [[[0, 0], [1, 2]], ([3, 1.5], (4, 0))],  # nested lists of lists: each [x, y] is a point
        *([[bd.Vector(0, 0), bd.Vertex(1, 2, 0), (3, 1.5, 0), np.array([4.0, 0.0])]] if bd else []),  # mixed VectorLike
        [iter([(0, 0), (1, 2), (3, 1.5), (4, 0)])],  # an iterator
    ],
)
def test_bezier_segment_takes_points_as_bezier_does(arguments: list[Any]) -> None:
    with bd.BuildLine():
        whole = BezierSegment(*arguments)
    with bd.BuildLine():
        reference = bd.Bezier(*ARCH)
    assert poles(whole)[0].tobytes() == poles(reference)[0].tobytes()


def _planes() -> list[Any]:
    rotated = bd.Plane(origin=(3, -2, 5), x_dir=(1, 1, 0), z_dir=(0, 0, 1)).rotated((20, 35, 10))
    return [bd.Plane.XY, bd.Plane.XZ, rotated]


@needs_build123d
@pytest.mark.parametrize("plane_index", [0, 1, 2], ids=["XY", "XZ", "rotated offset"])
@pytest.mark.parametrize("weights", [None, [1.0, 0.5, 2.0, 1.0]], ids=["polynomial", "rational"])
def test_bezier_segment_is_placed_like_bezier(plane_index: int, weights: list[float] | None) -> None:
    plane = _planes()[plane_index]
    with bd.BuildLine(plane) as ours:
        BezierSegment(*ARCH, weights=weights)
    with bd.BuildLine(plane) as theirs:
        bd.Bezier(*ARCH, weights=weights)
    (our_edge,), (their_edge,) = ours.line.edges(), theirs.line.edges()
    our_points, our_weights = poles(our_edge)
    their_points, their_weights = poles(their_edge)
    assert our_points.tobytes() == their_points.tobytes()
    assert our_weights.tobytes() == their_weights.tobytes()
    assert tuple(our_edge.start_point()) == tuple(their_edge.start_point())
    assert tuple(our_edge.end_point()) == tuple(their_edge.end_point())


@needs_build123d
@pytest.mark.parametrize("plane_index", [0, 1, 2], ids=["XY", "XZ", "rotated offset"])
@pytest.mark.parametrize(("start", "end"), [(0.25, 0.75), (0.9, 0.1), (0.0, 0.5)])
def test_a_placed_piece_is_the_placed_bezier_trimmed_exactly(plane_index: int, start: float, end: float) -> None:
    plane = _planes()[plane_index]
    weights = [1.0, 0.5, 2.0, 1.0]
    with bd.BuildLine(plane) as ours:
        BezierSegment(*ARCH, weights=weights, start=start, end=end)
    with bd.BuildLine(plane) as theirs:
        bd.Bezier(*ARCH, weights=weights)
    reference = exact_piece(poles(theirs.line.edges()[0])[0], start, end, weights)
    ours_points = poles(ours.line.edges()[0])[0]
    assert ulps(ours_points, reference) <= 4  # measured: at most 0.68 ulp of the scale (rounding of placement and blossom)


coordinate = st.floats(min_value=-100, max_value=100, allow_nan=False)
angle = st.floats(min_value=-180, max_value=180, allow_nan=False)


@needs_build123d
@settings(max_examples=40)
@given(
    st.lists(st.tuples(coordinate, coordinate, coordinate), min_size=2, max_size=8),
    st.tuples(coordinate, coordinate, coordinate),
    st.tuples(angle, angle, angle),
)
def test_bezier_segment_is_bezier_on_any_plane(points: list[tuple[float, ...]], origin: tuple[float, ...], angles: Any) -> None:
    assume(math.dist(points[0], points[-1]) > 1e-3)  # a curve OCCT takes for one (polarcad refuses near-closed ones)
    plane = bd.Plane(origin=origin).rotated(angles)
    with bd.BuildLine(plane) as ours:
        BezierSegment(points)
    with bd.BuildLine(plane) as theirs:
        bd.Bezier(*points)
    assert poles(ours.line.edges()[0])[0].tobytes() == poles(theirs.line.edges()[0])[0].tobytes()


@needs_build123d
def test_bezier_segment_in_a_sketch_on_xz_and_with_locations() -> None:
    with bd.BuildSketch(bd.Plane.XZ) as ours:
        with bd.BuildLine():
            BezierSegment(*ARCH)
            BezierSegment((4, 0), (0, 0))
        bd.make_face()
    with bd.BuildSketch(bd.Plane.XZ) as theirs:
        with bd.BuildLine():
            bd.Bezier(*ARCH)
            bd.Line((4, 0), (0, 0))
        bd.make_face()
    our_face, their_face = ours.sketch.faces()[0], theirs.sketch.faces()[0]
    assert our_face.is_valid
    assert tuple(our_face.normal_at()) == tuple(their_face.normal_at())
    our_curves = [edge for edge in our_face.edges() if edge.geom_type == bd.GeomType.BEZIER]
    their_curves = [edge for edge in their_face.edges() if edge.geom_type == bd.GeomType.BEZIER]
    assert poles(our_curves[0])[0].tobytes() == poles(their_curves[0])[0].tobytes()
    with bd.BuildLine() as ours_at:
        with bd.Locations((5, 5), (7, 1)):
            BezierSegment(*ARCH)
    with bd.BuildLine() as theirs_at:
        with bd.Locations((5, 5), (7, 1)):
            bd.Bezier(*ARCH)
    ours_placed = sorted(poles(edge)[0].tobytes() for edge in ours_at.line.edges())
    theirs_placed = sorted(poles(edge)[0].tobytes() for edge in theirs_at.line.edges())
    assert len(ours_placed) == 2
    assert ours_placed == theirs_placed


@needs_build123d
def test_bezier_segment_pieces_reverse_and_extrapolate_only_when_asked() -> None:
    with bd.BuildLine():
        backwards = BezierSegment(*ARCH, start=0.75, end=0.25)
        extended = BezierSegment(*ARCH, start=0.5, end=1.5, extrapolate=True)
    curve = polarcad.BezierCurve(ARCH)
    assert poles(backwards)[0][:, :2].tobytes() == curve.segment(0.75, 0.25).points.tobytes()
    assert poles(extended)[0][:, :2].tobytes() == curve.segment(0.5, 1.5).points.tobytes()


@needs_build123d
@pytest.mark.parametrize(
    ("arguments", "keywords", "error", "message"),
    [
        # the old positional form: a clear error that says start= and end= are keywords now
        ([ARCH, 0.25, 0.75], {}, InvalidParameterError, r"got the number 0.25 among its control points: start= and end= are keywords now"),
        (ARCH, {"end": 1.5}, InvalidParameterError, r"end 1.5 lies outside the Bezier curve's parameter range \[0, 1\]; pass extrapolate"),
        (ARCH, {"start": -0.25}, InvalidParameterError, r"start -0.25 lies outside .* \[0, 1\]"),
        (ARCH, {"start": float("nan")}, InvalidParameterError, r"start must be a finite real number, got nan"),
        (ARCH, {"end": "1"}, InvalidParameterError, r"end must be a finite real number, got '1' \(str\)"),
        (ARCH, {"start": 0.5, "end": 0.5}, InvalidParameterError, r"a == b|empty|differ"),
        (ARCH, {"extrapolate": "yes"}, InvalidParameterError, r"extrapolate must be True or False, got 'yes'"),
        ([(0, 0), (1, float("nan"))], {}, InvalidCurveError, r"control point 1 must be finite, got \(1.0, nan, 0.0\)"),
        ([(0, 0), (1, 2, 3, 4)], {}, InvalidCurveError, r"control point 1 must be a point: a Vector, a Vertex or 2 or 3 real numbers"),
        ([(0, 0), "ab"], {}, InvalidCurveError, r"control point 1 must be a point"),
        ([(0, 0), (True, 1)], {}, InvalidCurveError, r"control point 1 must be a point"),
        ([(0, 0)], {}, InvalidCurveError, r"needs at least 2 control points .* got 1"),
        (ARCH, {"weights": [1, 1]}, InvalidCurveError, r"4 control points needs 4 weights, got 2"),
        (ARCH, {"weights": [1, -1, 1, 1]}, InvalidCurveError, r"weights must be positive"),
    ],
)
def test_bezier_segment_says_what_was_wrong(arguments: list[Any], keywords: dict[str, Any], error: type, message: str) -> None:
    with pytest.raises(error, match=message), bd.BuildLine():
        BezierSegment(*arguments, **keywords)


# ---------------------------------------------------------------------------------------------------- CadQuery


@needs_cadquery
def test_cadquery_vectors_are_control_points() -> None:
    vectors = [cq.Vector(0, 0, 0), cq.Vector(1, 2, 0), cq.Vertex.makeVertex(3, 1.5, 0.5)]
    curve = polarcad.BezierCurve(vectors)
    assert curve.points.tolist() == [[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 1.5, 0.5]]
    with pytest.raises(InvalidCurveError, match=r"ragged sequence \(a build123d or CadQuery Vector is 3-d"):
        polarcad.BezierCurve([(0, 0), cq.Vector(1, 2, 0)])
    piece = cq.Workplane("XZ").bezier_segment([cq.Vector(0, 0, 0), (1, 2), cq.Vector(3, 1.5, 0), (4, 0)], end=0.5).val()
    reference = cq.Workplane("XZ").bezier_segment(ARCH, 0.0, 0.5).val()  # the old positional form reads the same
    assert poles(piece)[0].tobytes() == poles(reference)[0].tobytes()


@needs_cadquery
@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        # build123d's style: a clear error, not a raw TypeError from inside CadQuery
        (lambda w: w.bezier_segment((0, 0), (1, 2), (2, 0)), InvalidParameterError, r"takes ONE list of control points, like Workplane"),
        (lambda w: w.bezier_segment(cq.Vector(0, 0, 0), cq.Vector(1, 2, 0)), InvalidParameterError, r"ONE list of control points"),
        (lambda w: w.bezier_segment(ARCH, 0.0, 1.5), InvalidParameterError, r"end 1.5 lies outside .* range \[0, 1\]"),
        (lambda w: w.bezier_segment(ARCH, float("nan")), InvalidParameterError, r"start must be a finite real number, got nan"),
        (lambda w: w.bezier_segment(ARCH, connect="yes"), InvalidParameterError, r"connect must be True or False, got 'yes'"),
        (lambda w: w.bezier_segment(ARCH, makeWire=1), InvalidParameterError, r"makeWire must be True or False, got 1"),
        (lambda w: w.bezier_segment([(0, 0), (Fraction(10**400), 1)]), InvalidCurveError, r"control point 1 must fit in float64"),
        (lambda w: w.bezier_segment([(0, 0), (float("nan"), 1)]), InvalidCurveError, r"control point 1 must be finite"),
        (lambda w: w.bezier_segment([(0, 0), "xy"]), InvalidCurveError, r"control point 1 must be a point"),
        (lambda w: w.bezier_segment(5), InvalidCurveError, r"the control points must be a sequence of points, got 5 \(int\)"),
        (lambda w: w.bezier_segment(ARCH, weights=[1, 2]), InvalidCurveError, r"needs 4 weights, got 2"),
    ],
)
def test_workplane_bezier_segment_says_what_was_wrong(call: Any, error: type, message: str) -> None:
    with pytest.raises(error, match=message):
        call(cq.Workplane("XY"))


@needs_cadquery
def test_a_piece_off_the_current_point_is_refused_where_cadquery_built_an_invalid_solid() -> None:
    from polarcad.cadquery import _MADE

    # what CadQuery did with the old bezier_segment: the piece as a pending edge, wherever it starts
    old = cq.Workplane().lineTo(2, 0)
    piece = _MADE.bezier_segment([(2, 0, 0), (1, 2, 0), (0, 0, 0)], 0.25, 1.0)
    old._addPendingEdge(piece)
    assert not old.newObject([piece]).close().extrude(1.0).val().isValid()
    with pytest.raises(InvalidParameterError, match=r"piece starts at \(1.5, 0.75, 0.0\), not at the current point \(2.0, 0.0, 0.0\)"):
        cq.Workplane().lineTo(2, 0).bezier_segment([(2, 0), (1, 2), (0, 0)], start=0.25)
    connected = cq.Workplane().lineTo(2, 0).bezier_segment([(2, 0), (1, 2), (0, 0)], start=0.25, connect=True)
    solid = connected.close().extrude(1.0).val()
    assert solid.isValid()
    assert len(solid.Edges()) == 3 * 3  # the line, the connecting line and the piece, at the bottom, the top and between


@needs_cadquery
def test_only_a_wire_in_progress_has_a_current_point() -> None:
    far = [(5, 5), (6, 7), (7, 5)]
    # no edges pending: a fresh workplane, center, pushPoints, moveTo start no wire (like Workplane.bezier)
    for workplane in (cq.Workplane(), cq.Workplane().center(10, 0), cq.Workplane().pushPoints([(1, 1)]), cq.Workplane().moveTo(1, 1)):
        assert workplane.bezier_segment(far).val().startPoint().toTuple()[1] == 5.0
    # construction edges are not checked, and add nothing to the wire
    construction = cq.Workplane().lineTo(1, 0).bezier_segment(far, forConstruction=True)
    assert len(construction.ctx.pendingEdges) == 1
    # a moveTo after pending edges is the current point
    with pytest.raises(InvalidParameterError, match=r"not at the current point \(1.0, 1.0, 0.0\)"):
        cq.Workplane().lineTo(1, 0).moveTo(1, 1).bezier_segment(far)
    # includeCurrent: the piece starts at the current point only from start = 0
    assert cq.Workplane().lineTo(1, 0).bezier_segment([(2, 1), (3, 0)], includeCurrent=True).val().startPoint().toTuple() == (1.0, 0.0, 0.0)
    with pytest.raises(InvalidParameterError, match=r"piece starts at \(2.5, 0.5, 0.0\), not at the current point \(1.0, 0.0, 0.0\)"):
        cq.Workplane().lineTo(1, 0).bezier_segment([(3, 1), (3, 0)], start=0.5, includeCurrent=True)
    # round-off within OCCT's Precision::Confusion is a join, not a gap: no error, no connecting line
    nearly = cq.Workplane().lineTo(1, 0).bezier_segment([(1 + 1e-9, 0), (2, 1)])
    assert len(nearly.ctx.pendingEdges) == 2


@needs_cadquery
def test_connect_joins_a_wire_too() -> None:
    wire = cq.Workplane().lineTo(2, 0).bezier_segment([(2, 0), (1, 2), (0, 0)], start=0.25, connect=True, makeWire=True).val()
    assert isinstance(wire, cq.Wire)
    assert len(wire.Edges()) == 2
    starts = sorted(edge.startPoint().toTuple() for edge in wire.Edges())
    assert starts == [(1.5, 0.75, 0.0), (2.0, 0.0, 0.0)]
