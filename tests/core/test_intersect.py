"""Intersections of two curves and self-intersections: closed forms, exact Fraction references, dhermes/bezier's cases.

Bounds (polarcad.core.intersect): transversal points within
16 (d + 1) eps S / sin(theta) of the exact point, parameters within that over
the speed; tangential points within 8 sqrt(tau S); every reported point within
tau of both curves.
"""

from __future__ import annotations

import math
from fractions import Fraction as Fr

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import polarcad
from polarcad.core.intersect import TANGENTIAL_SINE, Intersection, intersect

EPS = 2.0**-52


def _fractions(rows: list[list[str | int]]) -> list[list[Fr]]:
    return [[Fr(value) for value in row] for row in rows]


def _scale(*curves: polarcad.BezierCurve | polarcad.BSplineCurve) -> float:
    scale = 0.0
    for curve in curves:
        points = np.abs(np.asarray(curve.points, dtype=np.float64)).max()
        ratio = 1.0 if curve.weights is None else float(max(curve.weights) / min(curve.weights))
        scale = max(scale, float(points) * ratio)
    return scale


def _default_tau(*curves: polarcad.BezierCurve | polarcad.BSplineCurve) -> float:
    return 2.0**10 * EPS * _scale(*curves)


def _sine(a: polarcad.BezierCurve | polarcad.BSplineCurve, b: polarcad.BezierCurve | polarcad.BSplineCurve, hit: Intersection) -> float:
    da = a.to_float().derivatives([hit.s], 1)[0, 1]
    db = b.to_float().derivatives([hit.t], 1)[0, 1]
    cross = np.linalg.norm(np.cross(np.append(da, 0)[:3], np.append(db, 0)[:3]))
    return float(cross / (np.linalg.norm(da) * np.linalg.norm(db)))


def _check_transversal(a, b, hit: Intersection, s: Fr, t: Fr) -> None:
    """The documented transversal bound against the exact (Fraction) parameters s, t."""
    exact_point = np.array([float(x) for x in a.to_exact()(s)])
    degree = max(a.degree, b.degree)
    sine = _sine(a, b, hit)
    assert sine > TANGENTIAL_SINE and not hit.tangential
    bound = 16 * (degree + 1) * EPS * _scale(a, b) / sine
    assert np.linalg.norm(hit.point - exact_point) <= bound
    speed_a = np.linalg.norm(a.to_float().derivatives([float(s)], 1)[0, 1])
    speed_b = np.linalg.norm(b.to_float().derivatives([float(t)], 1)[0, 1])
    assert abs(hit.s - float(s)) <= bound / speed_a
    assert abs(hit.t - float(t)) <= bound / speed_b


# ---------------------------------------------------------------------- closed forms
def test_two_parabolas_meet_at_their_exact_quarter_parameters() -> None:
    # y = x^2 and y = 2 - x^2 on x in [-2, 2]: x = -2 + 4 s, meeting at x = -1, 1 (s = 1/4, 3/4), y = 1
    up = polarcad.BezierCurve(_fractions([[-2, 4], [0, -4], [2, 4]]))
    down = polarcad.BezierCurve(_fractions([[-2, -2], [0, 6], [2, -2]]))
    hits = intersect(up, down)
    assert len(hits) == 2
    for hit, value in zip(hits, (Fr(1, 4), Fr(3, 4)), strict=True):
        _check_transversal(up, down, hit, value, value)
        assert isinstance(hit.s, float) and hit.point.dtype == np.float64


def _quarter(radius: int = 1, flip: bool = False, shift: int = 0) -> polarcad.BezierCurve:
    """The quarter circle ((1 - u^2), 2u) / (1 + u^2) (weights 1, 1, 2: rational), scaled, mirrored in x, shifted."""
    sign = -1 if flip else 1
    points = [[shift + sign * radius, 0], [shift + sign * radius, radius], [shift, radius]]
    return polarcad.BezierCurve(_fractions(points), weights=[Fr(1), Fr(1), Fr(2)])


def test_a_line_crosses_a_rational_circle_at_its_exact_point() -> None:
    arc = _quarter()
    line = polarcad.BezierCurve(_fractions([[0, 0], ["6/5", "8/5"]]))  # through (3/5, 4/5) = arc(1/2) at t = 1/2
    (hit,) = intersect(arc, line)
    _check_transversal(arc, line, hit, Fr(1, 2), Fr(1, 2))


def test_a_tangent_line_is_flagged_tangential_within_its_bound() -> None:
    arc = _quarter()
    tangent = polarcad.BezierCurve(_fractions([["7/5", "1/5"], ["-1/5", "7/5"]]))  # touches at (3/5, 4/5)
    hits = intersect(arc, tangent)
    assert len(hits) == 1 and hits[0].tangential
    tau = _default_tau(arc, tangent)
    bound = 8 * math.sqrt(tau * _scale(arc, tangent))
    assert np.linalg.norm(hits[0].point - [0.6, 0.8]) <= bound
    assert abs(hits[0].s - 0.5) <= bound and abs(hits[0].t - 0.5) <= bound
    assert hits[0].distance <= tau


def test_two_circles_of_radius_five_meet_at_3_4() -> None:
    left, right = _quarter(5), _quarter(5, flip=True, shift=6)
    (hit,) = intersect(left, right)
    _check_transversal(left, right, hit, Fr(1, 2), Fr(1, 2))
    np.testing.assert_array_max_ulp(hit.point, np.array([3.0, 4.0]), 16)


def _circle(radius: int, centre: int) -> polarcad.BSplineCurve:
    """A full circle as a B-spline of four rational quarters (knots 0, 1, 2, 3, 4)."""
    quarters = []
    for turn in range(4):
        c, s = [(1, 0), (0, 1), (-1, 0), (0, -1)][turn]
        points = [[centre + radius * (c * x - s * y), radius * (s * x + c * y)] for x, y in ((1, 0), (1, 1), (0, 1))]
        scale = Fr(2) ** turn  # the same quarter with weights scaled so consecutive pieces join (weights 2^k, 2^k, 2^(k+1))
        quarters.append(polarcad.BezierCurve(_fractions(points), weights=[scale, scale, 2 * scale]))
    return polarcad.BSplineCurve.from_bezier_pieces(quarters, [0, 1, 2, 3, 4])


def test_two_full_circles_meet_twice_once_each_and_swapping_swaps() -> None:
    a, b = _circle(5, 0), _circle(5, 6)
    hits = intersect(a, b)
    assert [(round(h.s, 12), round(h.t, 12)) for h in hits] == [(0.5, round(4 / 3, 12)), (round(10 / 3, 12), 2.5)]
    np.testing.assert_allclose([h.point for h in hits], [[3.0, 4.0], [3.0, -4.0]], rtol=0, atol=64 * EPS * 10)
    swapped = intersect(b, a)
    assert sorted((h.t, h.s) for h in swapped) == sorted((h.s, h.t) for h in hits)


def test_an_intersection_at_a_knot_is_reported_once() -> None:
    circle = _circle(1, 0)
    axis = polarcad.BezierCurve([[0.0, -2.0], [0.0, 2.0]])  # meets the circle at knots 1 and 3
    hits = intersect(circle, axis)
    assert [round(h.s, 12) for h in hits] == [1.0, 3.0]
    assert [round(h.t, 12) for h in hits] == [0.75, 0.25]


def test_exact_and_float_curves_give_the_same_records() -> None:
    up = polarcad.BezierCurve(_fractions([[-2, 4], [0, -4], [2, 4]]))
    down = polarcad.BezierCurve(_fractions([[-2, -2], [0, 6], [2, -2]]))
    exact = intersect(up, down)
    floating = intersect(up.to_float(), down.to_float())
    assert [(h.s, h.t) for h in exact] == [(h.s, h.t) for h in floating]


# ---------------------------------------------------------------------- dhermes/bezier
# From dhermes/bezier tests/functional/curves.json and curve_intersections.json (their
# case ids), expected parameters exact as published; compared with polarcad's bounds.
DHERMES_CURVES = {
    "1": [[0, "1/2", 1], [0, 1, 0]],
    "3": [[0, "3/2", 3], [0, 3, 0]],
    "4": [[3, "21/8", "-3/4"], ["3/2", "-29/32", "39/16"]],
    "5": [[0, "1/2", 1], ["3/4", "-1/4", "3/4"]],
    "6": [[0, "1/2", 1], [1, 0, 1]],
    "8": [[0, 1], ["3/8", "3/8"]],
    "9": [["1/2", "1/2"], [0, "3/4"]],
    "10": [[0, "9/2", 9], [0, 9, 0]],
    "11": [[0, 6], [8, 0]],
    "14": [[0, "3/8", "3/4"], [0, "3/4", "3/8"]],
    "15": [["1/4", "5/8", 1], ["5/8", "1/4", 1]],
    "16": [["1/4", "5/8", 1], ["9/16", "3/16", "15/16"]],
    "17": [[11, 7, 3], [8, 10, 4]],
    "18": [[1, "3/2", 2], [0, -1, 0]],
    "19": [[2, "3/2", 1], [0, 1, 0]],
    "23": [[3, 8], ["9/2", "9/2"]],
    "28": [[0, "-1/2", 1], [0, "3/2", 1]],
    "29": [[-1, "1/2", 0], [1, "1/2", 2]],
    "30": [["1/2", "-1/4"], ["1/2", "5/4"]],
    "31": [["1/4", "49/4"], ["67/4", "3/4"]],
    "32": [["-1/4", "3/16", "5/8"], ["-1/4", "-1/4", "-1/4"]],
    "33": [["-1/8", "1/16", 0], [0, "-1/2", -1]],
    "34": [["1/2", "1/2"], ["15/8", "21/8"]],
    "35": [["5/8", "-5/8"], ["21/8", "21/8"]],
    "36": [["1/2", 0], ["-3/8", "-3/4"]],
    "37": [["-1/2", "5/4"], ["-7/8", 0]],
    "38": [["1/2", "5/4", 2], ["1/8", "-1/4", "1/2"]],
    "39": [["1/2", 1, "3/2"], ["-1/8", "1/8", "-1/8"]],
}
# (id, curve1, curve2, type, curve1_params, curve2_params)
DHERMES_CASES = [
    (2, "3", "4", "standard", ["1/4", "7/8"], ["3/4", "1/4"]),
    (3, "1", "5", "standard", ["1/4", "3/4"], ["1/4", "3/4"]),
    (4, "1", "6", "tangent", ["1/2"], ["1/2"]),
    (6, "1", "8", "standard", ["1/4", "3/4"], ["1/4", "3/4"]),
    (7, "1", "9", "standard", ["1/2"], ["2/3"]),
    (8, "10", "11", "standard", ["1/3"], ["1/2"]),
    (9, "8", "9", "standard", ["1/2"], ["1/2"]),
    (11, "14", "15", "tangent", ["2/3"], ["1/3"]),
    (12, "14", "16", "standard", ["1/2", "5/6"], ["1/6", "1/2"]),
    (13, "10", "17", "standard", ["1/3"], [1]),
    (14, "1", "18", "tangent", [1], [0]),
    (15, "1", "19", "standard", [1], [1]),
    (19, "10", "23", "tangent", ["1/2"], ["3/10"]),
    (24, "28", "29", "tangent", ["1/2"], ["1/2"]),
    (25, "29", "30", "standard", ["1/2"], ["2/3"]),
    (26, "8", "23", "no-intersection", [], []),
    (27, "11", "31", "no-intersection", [], []),
    (28, "32", "33", "standard", ["13/56"], ["1/4"]),
    (29, "34", "35", "standard", [1], ["1/10"]),
    (30, "36", "37", "standard", [0], ["4/7"]),
    (31, "38", "39", "tangent", ["1/3"], ["1/2"]),
]


def _dhermes(key: str) -> polarcad.BezierCurve:
    xs, ys = DHERMES_CURVES[key]
    return polarcad.BezierCurve([[Fr(x), Fr(y)] for x, y in zip(xs, ys, strict=True)])


@pytest.mark.parametrize(
    ("case", "first", "second", "kind", "params_1", "params_2"), DHERMES_CASES, ids=[f"case{c[0]}" for c in DHERMES_CASES]
)
def test_dhermes_bezier_curve_intersections(case: int, first: str, second: str, kind: str, params_1: list, params_2: list) -> None:
    a, b = _dhermes(first), _dhermes(second)
    hits = intersect(a, b)
    expected = sorted(zip(map(Fr, params_1), map(Fr, params_2), strict=True))
    assert len(hits) == len(expected)
    tau = _default_tau(a, b)
    for hit, (s, t) in zip(hits, expected, strict=True):
        if kind == "tangent":
            assert hit.tangential
            bound = 8 * math.sqrt(tau * _scale(a, b))
            exact_point = np.array([float(x) for x in a.to_exact()(s)])
            assert np.linalg.norm(hit.point - exact_point) <= bound
        else:
            _check_transversal(a, b, hit, s, t)


def test_dhermes_coincident_case_20_raises_naming_the_intervals() -> None:
    # case 20: curve1([1/4, 1]) == curve24([0, 3/4])
    one = _dhermes("1")
    twenty_four = polarcad.BezierCurve(_fractions([["1/4", "3/8"], ["3/4", "7/8"], ["5/4", "-5/8"]]))
    with pytest.raises(polarcad.UnsupportedOperationError, match=r"overlap .*s in \[0\.2[0-9]*, .*\] on the first curve"):
        intersect(one, twenty_four)


# ---------------------------------------------------------------------- self-intersections
def _nodal_cubic() -> polarcad.BezierCurve:
    """(t^2, t^3 - t), t = 3u - 3/2: crosses itself at u = 1/6 and 5/6, at (1, 0)."""
    return polarcad.BezierCurve.from_power(_fractions([["9/4", "-15/8"], [-9, "69/4"], [9, "-81/2"], [0, 27]]))


def test_a_cubic_loop_crosses_itself_once_at_its_node() -> None:
    loop = _nodal_cubic()
    (hit,) = loop.self_intersections()
    assert hit.s < hit.t
    bound = 16 * 4 * EPS * _scale(loop) / _sine(loop, loop, hit)
    np.testing.assert_allclose(hit.point, [1.0, 0.0], rtol=0, atol=bound)
    assert abs(hit.s - 1 / 6) <= bound and abs(hit.t - 5 / 6) <= bound


def _gerono() -> polarcad.BezierCurve:
    """Gerono's lemniscate (cos a, sin a cos a) through u = tan(a / 2) = 5/2 v - 5/4, rational, elevated to positive weights."""

    def compose(coefficients: list[int]) -> list[Fr]:
        result = [Fr(0)]
        for value in reversed(coefficients):
            shifted = [Fr(0)] * (len(result) + 1)
            for i, r in enumerate(result):
                shifted[i] += r * Fr(-5, 4)
                shifted[i + 1] += r * Fr(5, 2)
            shifted[0] += value
            result = shifted
        return result[:5]

    x, y, w = compose([1, 0, 0, 0, -1]), compose([0, 2, 0, -2, 0]), compose([1, 0, 2, 0, 1])
    homogeneous = polarcad.BezierCurve.from_power([[x[i], y[i], w[i]] for i in range(5)]).elevate(2).points
    return polarcad.BezierCurve(homogeneous[:, :2] / homogeneous[:, 2:], weights=homogeneous[:, 2])


def test_a_rational_figure_eight_crosses_itself_at_the_origin() -> None:
    eight = _gerono()
    (hit,) = eight.self_intersections()
    bound = 16 * 7 * EPS * _scale(eight) / _sine(eight, eight, hit)
    assert np.linalg.norm(hit.point) <= bound
    speed = np.linalg.norm(eight.to_float().derivatives([0.1], 1)[0, 1])
    assert abs(hit.s - 0.1) <= bound / speed and abs(hit.t - 0.9) <= bound / speed
    assert (hit.s, hit.t) == pytest.approx((0.1, 0.9), abs=bound / speed)


def test_a_cusp_a_closed_circle_and_a_simple_curve_do_not_cross_themselves() -> None:
    cusp = polarcad.BezierCurve.from_power(_fractions([[1, -1], [-4, 3], [4, -3], [0, 1]]))  # (t^2, t^3), t = 2u - 1
    assert cusp.self_intersections() == ()
    assert _circle(3, 1).self_intersections() == ()
    assert polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, -1.0], [4.0, 1.0]]).self_intersections() == ()


def test_a_b_spline_that_crosses_itself_across_spans() -> None:
    loop = polarcad.BSplineCurve.from_bezier(_nodal_cubic(), (2, 5)).insert_knot(3).insert_knot(Fr(7, 2))
    (hit,) = loop.self_intersections()
    bound = 16 * 4 * EPS * _scale(loop) * 3 / _sine(loop, loop, hit)
    assert abs(hit.s - 2.5) <= bound and abs(hit.t - 4.5) <= bound


# ---------------------------------------------------------------------- 3D, errors, edges
def test_3d_near_misses_count_within_the_tolerance_only() -> None:
    a = polarcad.BezierCurve([[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    b = polarcad.BezierCurve([[1.0, -1.0, 1e-9], [1.0, 1.0, 1e-9]])
    assert intersect(a, b) == ()
    (hit,) = intersect(a, b, tolerance=2e-9)
    assert (hit.s, hit.t) == (0.5, 0.5)
    np.testing.assert_array_max_ulp(np.array([hit.distance]), np.array([1e-9]), 2)
    np.testing.assert_array_equal(hit.point, [1.0, 0.0, 5e-10])


def test_disjoint_curves_give_no_intersection() -> None:
    a = polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
    assert intersect(a, polarcad.BezierCurve([[0.0, 2.0], [1.0, 3.0], [2.0, 2.0]])) == ()
    assert intersect(a, polarcad.BezierCurve([[0.0, 0.5 + 1e-12], [2.0, 0.5 + 1e-12]])) == ()


def test_errors_say_what_was_expected() -> None:
    plane = polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0]])
    space = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]])
    with pytest.raises(polarcad.InvalidCurveError, match="same dimension, got dim 2 and dim 3"):
        intersect(plane, space)
    with pytest.raises(polarcad.UnsupportedCurveError, match="curve_b must be a polarcad BezierCurve or BSplineCurve, got list"):
        intersect(plane, [[0.0, 0.0]])  # type: ignore[arg-type]
    for bad in (float("nan"), -1.0, float("inf"), "0.1"):
        with pytest.raises(polarcad.InvalidParameterError, match="tolerance must be a non-negative finite distance"):
            intersect(plane, plane.reverse(), tolerance=bad)  # type: ignore[arg-type]
    with pytest.raises(polarcad.UnsupportedOperationError, match="overlap"):
        intersect(plane, plane)
    point = polarcad.BezierCurve([[1.0, 2.0], [1.0, 2.0]])
    with pytest.raises(polarcad.DegenerateCurveError, match="curve_a is a single point"):
        intersect(point, plane)
    with pytest.raises(polarcad.DegenerateCurveError, match="the curve is a single point"):
        point.self_intersections()


def test_work_is_bounded_on_a_curve_against_itself() -> None:
    curve = polarcad.BSplineCurve(np.random.default_rng(3).normal(size=(40, 2)), np.r_[[0.0] * 4, np.linspace(0, 1, 38)[1:-1], [1.0] * 4])
    with pytest.raises(polarcad.UnsupportedOperationError, match="overlap"):
        intersect(curve, curve)


def test_two_crossings_close_together_are_both_found_in_any_position() -> None:
    # found by Hypothesis: crossings 0.006 apart in s, at a small angle (one flat piece pair held both)
    first = np.array([(2.344, 0.0), (-2.531, -3.836), (2.938, -1.938), (0.0, -4.0)])
    second = np.array([(-1.109, 0.0), (0.047, -2.859), (3.172, -0.328), (-0.922, 0.0)])
    rotation = np.array([[math.cos(2.5), -math.sin(2.5)], [math.sin(2.5), math.cos(2.5)]])
    for a, b in ((first, second), (first @ rotation.T, second @ rotation.T)):
        hits = intersect(polarcad.BezierCurve(a), polarcad.BezierCurve(b))
        assert [(round(h.s, 9), round(h.t, 9)) for h in hits] == [(0.11733352, 0.532285895), (0.123323147, 0.509952689)]


def test_a_contact_of_high_order_is_one_tangential_record_both_ways() -> None:
    # found by Hypothesis: x = t^3 along the segment x = 0 (parametrized by s^3): within tau for t < 1e-4
    segment = polarcad.BezierCurve([(0.0, 0.0), (0.0, 0.0), (0.0, 0.0), (0.0, 3.0)])
    contact = polarcad.BezierCurve([(0.0, 2.75), (0.0, 2.5), (0.0, 0.0), (1.0, 0.0)])
    (hit,) = intersect(segment, contact)
    (other,) = intersect(contact, segment)
    bound = 8 * math.sqrt(_default_tau(segment, contact) * _scale(segment, contact))  # the tangential bound
    assert hit.tangential and other.tangential and abs(hit.s - other.t) <= bound
    assert abs(hit.s - (2.75 / 3) ** (1 / 3)) <= bound and hit.t <= 1e-4
    assert np.linalg.norm(hit.point - [0.0, 2.75]) <= bound and np.linalg.norm(other.point - [0.0, 2.75]) <= bound


def test_a_touch_where_one_curve_has_speed_zero_is_found_both_ways() -> None:
    segment = polarcad.BezierCurve([(0.0, 0.0), (0.0, 0.0), (0.0, 0.0), (0.0, 1.562)])  # speed 0 at s = 0
    touching = polarcad.BezierCurve([(1.0, 0.0), (0.0, 0.0), (0.0, 0.5), (0.0, 0.5)])  # ends on it, tangent, speed 0
    (hit,) = intersect(segment, touching)
    (other,) = intersect(touching, segment)
    assert hit.tangential and other.tangential and (hit.t, other.s) == (1.0, 1.0)
    assert abs(hit.s - other.t) <= 2.0**-26 and abs(hit.s - (0.5 / 1.562) ** (1 / 3)) <= 2.0**-26


def test_self_intersections_across_a_cut_are_the_intersections_of_the_two_halves() -> None:
    rng = np.random.default_rng(5)
    spline = polarcad.BSplineCurve(rng.normal(size=(23, 2)), np.r_[[0.0] * 4, np.linspace(0, 1, 21)[1:-1], [1.0] * 4])
    cut = 0.505  # inside a span: both halves' end spans are pieces of one polynomial (no overlap)
    crossing = [(h.s, h.t) for h in spline.self_intersections() if h.s < cut < h.t]
    halves = [(h.s, h.t) for h in intersect(spline.trim(0, cut), spline.trim(cut, 1)) if (h.s, h.t) != (cut, cut)]
    assert len(crossing) == len(halves) > 5
    np.testing.assert_allclose(crossing, halves, rtol=0, atol=2.0**-30)


# ---------------------------------------------------------------------- properties
coordinates = st.floats(-4.0, 4.0, allow_nan=False).map(lambda x: round(x, 3))
cubic = st.lists(st.tuples(coordinates, coordinates), min_size=4, max_size=4)


def _on_both(a, b, hit: Intersection, tau: float) -> None:
    pa, pb = a.evaluate([hit.s])[0], b.evaluate([hit.t])[0]
    assert np.linalg.norm(pa - pb) <= tau
    assert np.linalg.norm(hit.point - pa) <= tau and np.linalg.norm(hit.point - pb) <= tau


@settings(max_examples=60, deadline=None)
@given(cubic, cubic)
def test_points_lie_on_both_curves_and_swapping_swaps(first: list, second: list) -> None:
    a, b = polarcad.BezierCurve(first), polarcad.BezierCurve(second)
    try:
        hits = intersect(a, b)
    except (polarcad.UnsupportedOperationError, polarcad.DegenerateCurveError):
        return  # coincident pieces, or a point
    tau = max(_default_tau(a, b), 16 * 4 * EPS * _scale(a, b))
    for hit in hits:
        _on_both(a, b, hit, tau)
    swapped = intersect(b, a)
    assert len(swapped) == len(hits)
    crossings = [(h.s, h.t) for h in hits if not h.tangential]
    swapped_crossings = [(h.t, h.s) for h in swapped if not h.tangential]
    assert len(crossings) == len(swapped_crossings)
    for mine, theirs in ((crossings, swapped_crossings), (swapped_crossings, crossings)):
        for s, t in mine:  # matched as sets: records with equal s (a point where t is tied) may sort either way
            assert any(abs(s - other_s) <= 2.0**-30 and abs(t - other_t) <= 2.0**-30 for other_s, other_t in theirs)
    # tangential contacts: accurate to sqrt(tau S) only, so matched by count
    assert sum(h.tangential for h in hits) == sum(h.tangential for h in swapped)


@settings(max_examples=40, deadline=None)
@given(cubic, cubic, st.floats(0.0, 2 * math.pi), st.floats(-3.0, 3.0))
def test_invariant_under_rigid_motions_and_reparametrization(first: list, second: list, angle: float, shift: float) -> None:
    a, b = polarcad.BezierCurve(first), polarcad.BezierCurve(second)
    try:
        hits = [h for h in intersect(a, b) if not h.tangential and _sine(a, b, h) > 2.0**-8]
    except (polarcad.UnsupportedOperationError, polarcad.DegenerateCurveError):
        return
    rotation = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    moved_a = polarcad.BezierCurve(np.asarray(first) @ rotation.T + shift)
    moved_b = polarcad.BezierCurve(np.asarray(second) @ rotation.T + shift)
    spline_b = polarcad.BSplineCurve.from_bezier(b.reverse(), (1, 3))  # t -> 1 + 2 (1 - t)
    moved = intersect(moved_a, moved_b)
    reparametrized = intersect(a, spline_b)
    for hit in hits:
        bound = 2.0**-30
        assert any(abs(h.s - hit.s) <= bound and abs(h.t - hit.t) <= bound for h in moved)
        assert any(abs(h.s - hit.s) <= bound and abs(h.t - (3 - 2 * hit.t)) <= 2 * bound for h in reparametrized)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(coordinates, coordinates), min_size=5, max_size=7))
def test_self_intersection_points_lie_on_the_curve_twice(points: list) -> None:
    curve = polarcad.BezierCurve(points)
    try:
        hits = curve.self_intersections()
    except (polarcad.UnsupportedOperationError, polarcad.DegenerateCurveError):
        return
    tau = max(_default_tau(curve), 16 * 7 * EPS * _scale(curve))
    for hit in hits:
        assert hit.s < hit.t
        _on_both(curve, curve, hit, tau)
