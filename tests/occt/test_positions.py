"""polarcad.occt.positions: the parameter maps against OCCT's Value, and every convention ``by`` on every kind."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("OCP")

from hypothesis import given, settings
from hypothesis import strategies as st

import polarcad
from polarcad.occt import positions
from tests.occt.edge_kinds import CLOSED, FRAME, KINDS, edge_on, make_edge, part_size, value

from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_Circle, Geom_Ellipse

EPS = 2.0**-52
CONICS = ("circle", "big arc across 0", "small arc", "ellipse", "full circle", "full ellipse")
EDGES = [(kind, reversed_, moved) for kind in KINDS for reversed_ in (False, True) for moved in (False, True)]
IDS = [f"{kind}{' reversed' if reversed_ else ''}{' moved' if moved else ''}" for kind, reversed_, moved in EDGES]
ROUND_TRIP_ULPS = 4  # measured 2 (hyperbolas), 1 (the others) on 600 random arcs of every kind
EVALUATION_ULPS = 32  # measured 20 (ellipses), 14 (circles), 8 (hyperbolas), 4 (lines, parabolas)


def _range(edge) -> tuple[float, float]:
    return BRep_Tool.Range_s(edge)


def _scale(kind: str, first: float, last: float) -> float:
    """The magnitude whose ulps a native parameter carries: max(|f|, |l|), and pi for angles."""
    return max(abs(first), abs(last), math.pi if kind in CONICS else 0.0)


@pytest.mark.parametrize(("kind", "reversed_", "moved"), EDGES, ids=IDS)
@pytest.mark.parametrize("oriented", [False, True])
def test_the_map_round_trips_and_evaluates_at_native_parameters(kind: str, reversed_: bool, moved: bool, oriented: bool) -> None:
    edge = make_edge(kind, reversed_, moved)
    first, last = _range(edge)
    curve, mapping = found = positions.edge_curve(edge, oriented=oriented)
    assert mapping.reversed == (oriented and reversed_) and mapping.native_range == (first, last)
    us = np.concatenate([np.linspace(first, last, 41), np.random.default_rng(1).uniform(first, last, 40)])
    back = mapping.to_native(mapping.to_curve(us))
    assert np.abs(back - us).max() <= ROUND_TRIP_ULPS * math.ulp(_scale(kind, first, last))
    size = math.ulp(part_size(edge))
    expected = np.array([value(edge, u) for u in us])
    assert np.abs(found.at_native(us) - expected).max() <= EVALUATION_ULPS * size
    low, high = mapping.curve_range
    ts = np.linspace(low, high, 41)
    assert np.abs(curve.evaluate(ts) - np.array([value(edge, u) for u in mapping.to_native(ts)])).max() <= EVALUATION_ULPS * size
    # the ends map exactly onto each other, the curve running as the edge does when oriented
    start, end = (last, first) if oriented and reversed_ else (first, last)
    assert mapping.to_native(low) == start and mapping.to_native(high) == end
    assert mapping.to_curve(start) == low and mapping.to_curve(end) == high


def test_the_map_is_vectorised_float_in_float_out() -> None:
    mapping = positions.parameter_map(make_edge("circle"))
    assert isinstance(mapping.to_curve(5.0), float) and isinstance(mapping.to_native(5.0), float)
    assert mapping.to_curve(np.array([[5.0, 5.5]])).shape == (1, 2)
    with pytest.raises(polarcad.InvalidParameterError, match="native parameters u must be (a )?finite"):
        mapping.to_curve(float("nan"))


def test_the_conic_map_is_the_tangent_of_the_half_angle() -> None:
    """tan((u - m) / 2) = tan(h / 2) (2 s - 1) on each piece: checked at the quarter points of a half circle."""
    edge = edge_on(Geom_Circle(FRAME, 2.0), 0.0, math.pi)
    mapping = positions.parameter_map(edge)
    assert mapping.kind == "circular" and mapping.breaks == (0.0, math.pi / 2, math.pi)
    h, m = math.pi / 4, math.pi / 4
    for s in (0.0, 0.25, 0.5, 0.75, 1.0):
        u = m + 2 * math.atan(math.tan(h / 2) * (2 * s - 1))
        assert abs(mapping.to_curve(u) - s * math.pi / 2) <= 2 * EPS * math.pi
    assert mapping.to_curve(math.pi / 4) == math.pi / 4  # the middle of a piece: the angle itself


def test_a_periodic_native_parameter_names_its_place_modulo_the_period() -> None:
    edge = make_edge("circle")
    found = positions.edge_curve(edge)
    point = found.at_native(3 * math.pi / 2 + 0.3)
    assert np.abs(found.at_native(3 * math.pi / 2 + 0.3 - 4 * math.pi) - point).max() <= 32 * EPS * part_size(edge)


# ------------------------------------------------------------------------------------------ the conventions


def _length_between(edge, a: float, b: float) -> float:
    curve, mapping = positions.edge_curve(edge)
    return float(curve.length(*sorted((mapping.to_curve(a), mapping.to_curve(b)))))


@pytest.mark.parametrize(("kind", "reversed_", "moved"), EDGES, ids=IDS)
def test_every_convention_on_every_kind(kind: str, reversed_: bool, moved: bool) -> None:
    edge = make_edge(kind, reversed_, moved)
    first, last = _range(edge)
    start_u = last if reversed_ else first  # where the edge starts as oriented
    # parameter: as given
    a, b = first + 0.2 * (last - first), first + 0.7 * (last - first)
    assert positions.native_parameters(edge, a, b) == (a, b)
    # normalized: from the oriented start
    got = positions.native_parameters(edge, 0.0, 0.25, by="normalized")
    quarter = start_u + 0.25 * (-1 if reversed_ else 1) * (last - first)
    assert got[0] == start_u and abs(got[1] - quarter) <= 4 * math.ulp(_scale(kind, first, last))
    assert positions.native_parameters(edge, 0.0, 1.0, by="normalized", oriented=False) == (first, last)
    # fraction and length: arc length from the oriented start
    total = _length_between(edge, first, last)
    a, b = positions.native_parameters(edge, 0.3, 0.9, by="fraction")
    assert abs(_length_between(edge, start_u, a) - 0.3 * total) <= 1e-12 * total
    assert abs(_length_between(edge, start_u, b) - 0.9 * total) <= 1e-12 * total
    a, b = positions.native_parameters(edge, 0.1 * total, total, by="length")
    assert abs(_length_between(edge, start_u, a) - 0.1 * total) <= 1e-12 * total
    assert abs(_length_between(edge, start_u, b) - total) <= 1e-12 * total
    # point: the closest point, whatever by
    target = value(edge, first + 0.4 * (last - first))
    for by in positions.BY:
        other = {"parameter": last, "length": 0.0, "point": value(edge, first + 0.9 * (last - first))}.get(by, 1.0)
        a, _ = positions.native_parameters(edge, target, other, by=by)
        assert np.abs(value(edge, a) - target).max() <= 1e-9 * part_size(edge)


@pytest.mark.parametrize("reversed_", [False, True])
def test_line_and_circle_arc_length_is_closed_form(reversed_: bool) -> None:
    line = make_edge("line", reversed_)
    assert positions.native_parameters(line, 0.0, 2.5, by="length") == ((7.5, 5.0) if reversed_ else (-3.0, -0.5))
    arc = make_edge("circle", reversed_)
    first, last = _range(arc)
    a, b = positions.native_parameters(arc, 0.0, 2.5 * (last - first) / 2, by="length")
    assert b == (first + last) / 2 or abs(b - (first + last) / 2) <= 2 * math.ulp(last)


def test_framework_vectors_and_short_points_are_points() -> None:
    edge = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0, 0.0], [10.0, 0.0]]))

    class Build123dVector:  # .X .Y .Z properties
        X, Y, Z = 2.0, 0.0, 0.0

    class CadQueryVector:
        def toTuple(self) -> tuple[float, float, float]:
            return (5.0, 0.0, 0.0)

    assert positions.native_parameters(edge, Build123dVector(), CadQueryVector()) == (0.2, 0.5)
    assert positions.native_parameters(edge, [2, 0], np.array([5.0, 0.0, 0.0]), by="fraction") == (0.2, 0.5)


# ------------------------------------------------------------------------------------------ errors


@pytest.mark.parametrize(
    ("by", "start", "end", "message"),
    [
        ("parameter", -3.5, 7.5, r"start -3.5 lies outside the edge's range \[-3.0, 7.5\] \(by='parameter', 0.5 past its start"),
        ("normalized", 0.25, 1.25, r"end 1.25 lies outside the edge's range \[0.0, 1.0\] \(by='normalized'"),
        ("fraction", -0.5, 0.5, r"start -0.5 lies outside the edge's range \[0.0, 1.0\] \(by='fraction'"),
        ("length", 0.0, 11.0, r"end 11.0 lies outside the edge's range \[0.0, 10.5\] \(by='length'"),
        ("point", (0.0, 50.0, 0.0), (1.0, 2.0, 3.0), r"start point \(0.0, 50.0, 0.0\) lies [0-9.]+ from the edge \(by='point'\); "
                                          r"expected a point on it, within 1e-07"),
    ],
)
def test_out_of_range_names_the_range_in_the_conventions_units(by: str, start, end, message: str) -> None:
    edge = make_edge("line")
    with pytest.raises(polarcad.InvalidParameterError, match=message) as caught:
        positions.native_parameters(edge, start, end, by=by)
    assert by == "point" or "pass extrapolate=True (`--extrapolate` on the command line)" in str(caught.value)


def test_extrapolate_extends_where_it_can_and_says_where_it_cannot() -> None:
    line = make_edge("line")
    assert positions.native_parameters(line, -0.5, 1.5, by="fraction", extrapolate=True) == (-8.25, 12.75)
    assert positions.native_parameters(line, -3.5, 8.0, extrapolate=True) == (-3.5, 8.0)
    bezier = make_edge("bezier")
    assert positions.native_parameters(bezier, -0.5, 1.0, by="normalized", extrapolate=True) == (0.2 - 0.5 * (0.85 - 0.2), 0.85)
    with pytest.raises(polarcad.InvalidParameterError, match=r"extends a Geom_BezierCurve only by='parameter' or by='normalized'"):
        positions.native_parameters(bezier, 0.0, 1.5, by="fraction", extrapolate=True)
    assert positions.native_parameters(bezier, 0.0, 0.5, by="fraction", extrapolate=True)[0] == 0.2  # inside: fine


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), True, "0.5", None, (1.0,), (1.0, 2.0, 3.0, 4.0), [1.0, float("nan")]])
def test_bad_positions_are_named(bad) -> None:
    edge = make_edge("line")
    with pytest.raises(polarcad.InvalidParameterError, match=r"^start"):
        positions.native_parameters(edge, bad, 0.5, by="fraction")
    with pytest.raises(polarcad.InvalidParameterError, match=r"^end"):
        positions.native_parameters(edge, 0.5, bad, by="fraction")


def test_unknown_by_and_empty_pieces_are_refused() -> None:
    edge = make_edge("line")
    expected = "by must be one of 'parameter', 'normalized', 'length', 'fraction', 'point', got 'angle'"
    with pytest.raises(polarcad.InvalidParameterError, match=expected):
        positions.native_parameters(edge, 0.0, 1.0, by="angle")  # type: ignore[arg-type]
    with pytest.raises(polarcad.InvalidParameterError, match=r"by='point' takes points .*, got end = 0.5"):
        positions.native_parameters(edge, (1.0, 2.0, 3.0), 0.5, by="point")
    with pytest.raises(polarcad.InvalidParameterError, match="name the same place"):
        positions.native_parameters(edge, 0.5, 0.5, by="fraction")
    with pytest.raises(polarcad.InvalidParameterError, match="name the same place"):
        positions.native_parameters(make_edge("full circle"), 0.25, 0.25, by="fraction")


def test_round_off_at_the_ends_is_put_on_them() -> None:
    edge = make_edge("line")
    assert positions.native_parameters(edge, -3.0 - 4 * math.ulp(7.5), 7.5 + 4 * math.ulp(7.5)) == (-3.0, 7.5)
    with pytest.raises(polarcad.InvalidParameterError, match="outside"):
        positions.native_parameters(edge, -3.0, 7.5 + 5 * math.ulp(7.5))
    assert positions.native_parameters(edge, 0.0, 1.0 + 2 * EPS, by="fraction") == (-3.0, 7.5)


# ------------------------------------------------------------------------------------------ closed edges wrap


@pytest.mark.parametrize("kind", CLOSED)
@pytest.mark.parametrize("reversed_", [False, True])
def test_closed_edges_wrap_across_the_seam(kind: str, reversed_: bool) -> None:
    edge = make_edge(kind, reversed_)
    first, last = _range(edge)
    period = last - first
    sign = -1.0 if reversed_ else 1.0
    a, b = positions.native_parameters(edge, 0.75, 1.25, by="normalized")
    start = last if reversed_ else first
    assert abs(a - (start + sign * 0.75 * period)) <= 4 * math.ulp(_scale(kind, first, last))
    assert abs(b - a - sign * 0.5 * period) <= 8 * math.ulp(_scale(kind, first, last))  # past the seam
    a, b = positions.native_parameters(edge, first + 0.5 * period + 3 * period, first + 1.25 * period + 3 * period)
    assert abs(a - (first + 0.5 * period)) <= 16 * math.ulp(period * 4) and b > last  # any values: moved by whole turns
    a, b = positions.native_parameters(edge, 1.5, 1.0, by="normalized")  # backwards, down to the start
    assert a == pytest.approx(start + sign * 0.5 * period, abs=1e-9) and b == start
    with pytest.raises(polarcad.InvalidParameterError, match=r"more than one turn .* spans at most one turn"):
        positions.native_parameters(edge, 0.0, 1.5, by="fraction")
    a, b = positions.native_parameters(edge, 0.25, 1.25, by="normalized")  # a whole turn is a piece
    assert abs(abs(b - a) - period) <= 8 * math.ulp(_scale(kind, first, last))
    # points: from start along the edge's direction, across the seam
    near_end, near_start = value(edge, first + 0.9 * period), value(edge, first + 0.1 * period)
    a, b = positions.native_parameters(edge, near_end if not reversed_ else near_start, near_start if not reversed_ else near_end)
    assert abs(abs(b - a) - 0.2 * period) <= 1e-9 * period


def test_a_whole_turn_is_one_piece_of_a_closed_edge() -> None:
    edge = make_edge("full circle")
    assert positions.native_parameters(edge, 0.0, 1.0, by="fraction") == (0.0, 2 * math.pi)
    assert positions.native_parameters(edge, 0.5, 1.5, by="fraction") == pytest.approx((math.pi, 3 * math.pi), abs=1e-15)


# ------------------------------------------------------------------------------------------ identities


@settings(max_examples=60, deadline=None)
@given(
    first=st.floats(-7.0, 7.0), span=st.floats(0.01, 2 * math.pi), radius=st.floats(0.01, 1000.0),
    ratio=st.floats(0.1, 1.0), x=st.floats(0.0, 1.0), reversed_=st.booleans(),
)
def test_fraction_native_fraction_round_trips(first: float, span: float, radius: float, ratio: float, x: float, reversed_: bool) -> None:
    """fraction -> native -> fraction: exact to 4 ulp on circles (closed form), 1e-12 on ellipses (certified length)."""
    for geom, tolerance in ((Geom_Circle(FRAME, radius), 4 * EPS), (Geom_Ellipse(FRAME, radius, radius * ratio), 1e-12)):
        edge = edge_on(geom, first, first + span)
        if reversed_:
            edge = edge.Reversed()
        y = 0.0 if x > 0.5 else 1.0  # far from x: positions an ulp apart may share a parameter
        a, _ = positions.native_parameters(edge, x, y, by="fraction")
        start = first + span if reversed_ else first
        if isinstance(geom, Geom_Circle):
            back = abs(a - start) / span
        else:
            back = _length_between(edge, start, a) / _length_between(edge, first, first + span)
        assert abs(back - x) <= tolerance + 4 * math.ulp(max(abs(first), abs(first + span))) / span


def test_from_occt_and_bezier_pieces_follow_the_orientation_on_request() -> None:
    edge = make_edge("bspline", reversed_=True)
    forward, oriented = polarcad.from_occt(edge), polarcad.from_occt(edge, oriented=True)
    assert oriented.points.tobytes() == forward.reverse().points.tobytes()
    pieces = polarcad.occt.bezier_pieces(edge, oriented=True)
    assert pieces[0].points[0].tobytes() == oriented.points[0].tobytes()
    assert pieces[-1].points[-1].tobytes() == forward.points[0].tobytes()
    for left, right in zip(pieces[:-1], pieces[1:], strict=True):
        assert left.points[-1].tobytes() == right.points[0].tobytes()


@pytest.mark.parametrize("kind", list(KINDS))
def test_mirrored_locations_keep_the_maps_exact(kind: str) -> None:
    """A Location with a negative determinant (a mirror, as in build123d issue 1180's mirrored parts)."""
    from polarcad.occt import compat

    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt, gp_Trsf
    from OCP.TopLoc import TopLoc_Location

    mirror = gp_Trsf()
    mirror.SetMirror(gp_Ax2(gp_Pnt(1.0, 0.0, 0.0), gp_Dir(1.0, 0.2, 0.0)))
    edge = compat.as_edge(make_edge(kind, reversed_=True).Moved(TopLoc_Location(mirror)))
    first, last = _range(edge)
    us = np.linspace(first, last, 21)
    found = positions.edge_curve(edge, oriented=True)
    assert np.abs(found.at_native(us) - np.array([value(edge, u) for u in us])).max() <= EVALUATION_ULPS * math.ulp(part_size(edge))
    a, _ = positions.native_parameters(edge, 0.0, 0.5, by="fraction")
    assert a == last  # the mirrored edge still starts where its orientation says
