"""bounding_box, closest_point, closest_points and locate (polarcad.core.locate) on both curve classes.

References: closed forms (circles, parabolas), exact Fraction minimisation through the power
form (an independent route: exact sign changes on a grid, then exact bisection), dense
sampling, and dhermes/bezier's published locate cases (tests/unit/test_curve.py and
tests/unit/test__py_curve_helpers.py, their inputs and expected values, ported as data).
"""

from __future__ import annotations

from fractions import Fraction
from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from polarcad import BezierCurve, BSplineCurve, InvalidParameterError
from polarcad.core.kernels.extrema import distance_equations, span_derivatives

EPS = 2.0**-52
R2 = 2.0**-0.5


def circle(radius: float = 1.0, center=(0.0, 0.0)) -> BSplineCurve:
    """The full circle as a rational quadratic B-spline of four quarter arcs (closed form: center +- radius)."""
    cx, cy = center
    square = [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]]
    points = [[cx + radius * x, cy + radius * y] for x, y in square]
    knots = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
    return BSplineCurve(points, knots, weights=[1, R2, 1, R2, 1, R2, 1, R2, 1])


def power_value(coefficients, t):
    return sum(c * t**k for k, c in enumerate(coefficients))


def power_derivative(coefficients):
    return [k * c for k, c in enumerate(coefficients)][1:]


def power_multiply(p, q):
    out = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return out


def exact_critical(f, grid=400, steps=70):
    """Exact brackets of the sign changes (and zeros) of a power-form polynomial on [0, 1]."""
    ts = [Fraction(k, grid) for k in range(grid + 1)]
    values = [power_value(f, t) for t in ts]
    found = [t for t, v in zip(ts, values, strict=True) if v == 0]
    for (a, fa), (b, fb) in zip(zip(ts, values, strict=True), zip(ts[1:], values[1:], strict=True), strict=False):
        if fa * fb < 0:
            for _ in range(steps):
                m = (a + b) / 2
                fm = power_value(f, m)
                if fm == 0:
                    a = b = m
                    break
                a, b = (m, b) if fm * fa > 0 else (a, m)
            found.append((a + b) / 2)
    return found


def exact_closest_distance(curve: BezierCurve, point) -> float:
    """min |C(t) - p| over [0, 1] for a polynomial Bezier curve, exactly through its power form."""
    exact = curve.to_exact()
    coefficients = exact.to_power()
    p = [Fraction(x) for x in point]
    coordinates = [[coefficients[k, c] - (p[c] if k == 0 else 0) for k in range(coefficients.shape[0])] for c in range(curve.dim)]
    f = [Fraction(0)] * (2 * curve.degree)
    for poly in coordinates:
        for k, v in enumerate(power_multiply(poly, power_derivative(poly))):
            f[k] += v
    candidates = [Fraction(0), Fraction(1), *exact_critical(f)]
    squared = min(sum(power_value(poly, t) ** 2 for poly in coordinates) for t in candidates)
    return float(squared) ** 0.5


def exact_box(curve: BezierCurve) -> tuple[np.ndarray, np.ndarray]:
    """The box of a polynomial Bezier curve, exactly (power form, exact critical points)."""
    coefficients = curve.to_exact().to_power()
    lower, upper = [], []
    for c in range(curve.dim):
        poly = list(coefficients[:, c])
        values = [power_value(poly, t) for t in [Fraction(0), Fraction(1), *exact_critical(power_derivative(poly))]]
        lower.append(float(min(values)))
        upper.append(float(max(values)))
    return np.array(lower), np.array(upper)


def random_curve(rng, degree, dim, rational=False):
    points = rng.uniform(-1, 1, (degree + 1, dim)) * 10.0 ** rng.integers(-2, 3)
    return BezierCurve(points, rng.uniform(0.5, 2.0, degree + 1) if rational else None)


def random_spline(rng, spans=100, degree=3, dim=3, rational=False):
    interior = np.sort(rng.uniform(0.0, 1.0, spans - 1))
    knots = np.concatenate([[0.0] * (degree + 1), interior, [1.0] * (degree + 1)])
    count = len(knots) - degree - 1
    return BSplineCurve(rng.normal(size=(count, dim)), knots, rng.uniform(0.5, 2.0, count) if rational else None)


def samples(curve, count=20001):
    if isinstance(curve, BezierCurve):
        return curve.evaluate(np.linspace(0.0, 1.0, count))
    start, end = curve.domain
    return curve.evaluate(np.linspace(start, end, count))


# ---------------------------------------------------------------------------------------- box
@pytest.mark.parametrize(("radius", "center"), [(1.0, (0.0, 0.0)), (2.5, (3.0, -7.0)), (1e-3, (10.0, 10.0)), (1e4, (-5.0, 2.0))])
def test_circle_box_is_center_plus_minus_radius(radius, center):
    curve = circle(radius, center)
    lower, upper = curve.bounding_box()
    bound = curve.box_bound()
    expected_lower, expected_upper = np.array(center) - radius, np.array(center) + radius
    assert np.all(np.abs(lower - expected_lower) <= bound) and np.all(np.abs(upper - expected_upper) <= bound)


def test_rational_arc_box_from_the_derivative_roots():
    # the arc of the unit circle from 0 to 135 degrees: one rational quadratic (tangents meet at the apex)
    theta = 3 * np.pi / 4
    half = theta / 2
    apex = [np.cos(half) / np.cos(half), np.sin(half) / np.cos(half)]
    arc = BezierCurve([[1.0, 0.0], apex, [np.cos(theta), np.sin(theta)]], weights=[1.0, np.cos(half), 1.0])
    lower, upper = arc.bounding_box()
    bound = arc.box_bound()
    assert abs(upper[1] - 1.0) <= bound  # the top of the circle at 90 degrees is inside the arc
    assert abs(lower[0] - np.cos(theta)) <= bound and abs(upper[0] - 1.0) <= bound and abs(lower[1]) <= bound


def test_parabola_box():
    lower, upper = BezierCurve([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]]).bounding_box()
    assert lower.tolist() == [-1.0, 0.0] and upper.tolist() == [1.0, 1.0]


@pytest.mark.parametrize("seed", range(12))
def test_polynomial_box_against_the_exact_box(seed):
    rng = np.random.default_rng(seed)
    curve = random_curve(rng, int(rng.integers(2, 6)), int(rng.integers(1, 4)))
    lower, upper = curve.bounding_box()
    exact_lower, exact_upper = exact_box(curve)
    bound = curve.box_bound()
    assert np.all(np.abs(lower - exact_lower) <= bound) and np.all(np.abs(upper - exact_upper) <= bound)
    assert np.all(np.abs(lower - exact_lower) <= 2 * curve.degree * EPS * np.abs(curve.points).max() + 0)


@given(st.integers(0, 10**6), st.integers(1, 7), st.integers(1, 3), st.booleans())
@settings(max_examples=60, deadline=None)
def test_box_holds_the_curve_and_lies_in_the_polygon_box(seed, degree, dim, rational):
    curve = random_curve(np.random.default_rng(seed), degree, dim, rational)
    lower, upper = curve.bounding_box()
    bound = curve.box_bound()
    sampled = samples(curve, 2001)
    assert np.all(sampled >= lower - bound) and np.all(sampled <= upper + bound)
    assert np.all(lower >= curve.points.min(axis=0)) and np.all(upper <= curve.points.max(axis=0))
    # the faces are attained: some sample is near each face (within the sampling step's reach)
    step = np.abs(np.diff(sampled, axis=0)).max(axis=0)
    assert np.all(sampled.min(axis=0) - lower <= step + bound) and np.all(upper - sampled.max(axis=0) <= step + bound)


@pytest.mark.parametrize("rational", [False, True])
def test_spline_box_100_spans(rational):
    curve = random_spline(np.random.default_rng(11), rational=rational)
    lower, upper = curve.bounding_box()
    sampled = samples(curve, 100001)
    bound = curve.box_bound()
    assert np.all(sampled >= lower - bound) and np.all(sampled <= upper + bound)
    step = np.abs(np.diff(sampled, axis=0)).max(axis=0)  # the faces are attained: a sample within one step of each
    assert np.all(sampled.min(axis=0) - lower <= step) and np.all(upper - sampled.max(axis=0) <= step)


def test_exact_curve_box_is_the_float_curves():
    rows = [[0, 0], [1, 3], [2, -1], [3, Fraction(1, 3)]]
    curve = BezierCurve([[Fraction(x) for x in row] for row in rows])
    lower, upper = curve.bounding_box()
    float_lower, float_upper = curve.to_float().bounding_box()
    assert lower.tobytes() == float_lower.tobytes() and upper.tobytes() == float_upper.tobytes()


# ---------------------------------------------------------------------------------------- closest point
def test_closest_point_closed_forms():
    parabola = BezierCurve([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]])
    assert parabola.closest_point([0.0, -1.0]) == (0.5, 1.0)
    ring = circle(2.0, (1.0, 1.0))
    for point in ([4.0, 5.0], [1.5, 1.0], [-30.0, 1.0]):
        t, distance = ring.closest_point(point)
        expected = abs(np.hypot(point[0] - 1.0, point[1] - 1.0) - 2.0)
        assert abs(distance - expected) <= ring.distance_bound(point)
        assert abs(np.hypot(*(ring(t) - np.array(point))) - distance) <= ring.distance_bound(point)


def test_center_of_a_circle_every_parameter_ties():
    ring = circle(3.0)
    t, distance = ring.closest_point([0.0, 0.0])
    assert abs(distance - 3.0) <= ring.distance_bound([0.0, 0.0]) and t == 0.0


def test_closed_curve_both_ends_tie():
    closed = BezierCurve([[0.0, 0.0], [1.0, 1.0], [-1.0, 1.0], [0.0, 0.0]])
    assert closed.closest_point([0.0, -1.0]) == (0.0, 1.0)
    ts, distance = closed.closest_point([0.0, -1.0], every=True)
    assert ts.tolist() == [0.0, 1.0] and distance == 1.0
    ring = circle()
    ts, distance = ring.closest_point([2.0, 0.0], every=True)
    assert ts.tolist() == [0.0, 4.0] and distance == 1.0


def test_cusp():
    # (u^2, u^3) on u in [-1, 1] (u = 2t - 1) has a cusp at t = 1/2, the origin
    power = [[Fraction(1), Fraction(-1)], [Fraction(-4), Fraction(6)], [Fraction(4), Fraction(-12)], [Fraction(0), Fraction(8)]]
    cusp = BezierCurve.from_power(power).to_float()
    tip = cusp(0.5)
    assert np.abs(tip).max() <= 4 * 3 * EPS * 12
    t, distance = cusp.closest_point([-0.01, 0.0])
    # the distance grows like 0.02 u^2 away from the cusp: t to about sqrt(bound / 0.08)
    assert abs(t - 0.5) <= 1e-6 and abs(distance - np.hypot(-0.01 - tip[0], tip[1])) <= cusp.distance_bound([-0.01, 0.0])


@pytest.mark.parametrize("seed", range(10))
def test_closest_distance_against_exact_minimisation(seed):
    rng = np.random.default_rng(seed)
    curve = random_curve(rng, int(rng.integers(1, 5)), int(rng.integers(2, 4)))
    point = rng.uniform(-1, 1, curve.dim) * np.abs(curve.points).max() * 2
    _, distance = curve.closest_point(point)
    assert abs(distance - exact_closest_distance(curve, point)) <= curve.distance_bound(point)


@given(st.integers(0, 10**6), st.integers(1, 6), st.integers(2, 3), st.booleans(), st.floats(0, 1))
@settings(max_examples=80, deadline=None)
def test_a_point_on_the_curve_is_found(seed, degree, dim, rational, t0):
    curve = random_curve(np.random.default_rng(seed), degree, dim, rational)
    point = curve(t0)
    t, distance = curve.closest_point(point)
    bound = curve.distance_bound(point)
    assert distance <= bound
    assert np.sqrt(((curve(t) - point) ** 2).sum()) <= bound
    # the branch through t0 is located, its parameter within 4 bound / |C'(t0)| (first order: the distance grows like |C'| |t - t0|)
    _, speed, _ = span_derivatives(curve._values()[None], np.array([0]), np.array([t0]), rational)
    speed_norm = float(np.sqrt((speed**2).sum()))
    if speed_norm > 1e-6 * np.abs(curve.points).max():
        assert any(abs(s - t0) <= 4 * bound / speed_norm for s in curve.locate(point))


@given(st.integers(0, 10**6), st.integers(1, 6), st.integers(2, 3), st.booleans())
@settings(max_examples=60, deadline=None)
def test_never_farther_than_a_dense_sample_and_rigid_invariant(seed, degree, dim, rational):
    rng = np.random.default_rng(seed)
    curve = random_curve(rng, degree, dim, rational)
    point = rng.normal(size=dim) * np.abs(curve.points).max() * 1.5
    _, distance = curve.closest_point(point)
    sampled = samples(curve, 4001)
    assert distance <= np.sqrt(((sampled - point) ** 2).sum(axis=1)).min() + curve.distance_bound(point)
    rotation, _ = np.linalg.qr(rng.normal(size=(dim, dim)))
    shift = rng.normal(size=dim)
    moved = BezierCurve(curve.points @ rotation.T + shift, curve.weights)
    moved_point = rotation @ point + shift
    _, moved_distance = moved.closest_point(moved_point)
    rounding = 4 * dim * EPS * (np.abs(moved.points).max() + np.abs(moved_point).max())  # of the motion itself
    allowed = curve.distance_bound(point) + moved.distance_bound(moved_point) + rounding
    assert abs(moved_distance - distance) <= allowed


@pytest.mark.parametrize("rational", [False, True])
def test_spline_many_points_vectorised_equals_one_by_one(rational):
    rng = np.random.default_rng(4)
    curve = random_spline(rng, spans=40, rational=rational)
    targets = rng.normal(size=(60, 3)) * 1.2
    ts, distances = curve.closest_points(targets)
    sampled = samples(curve, 40001)
    for k, target in enumerate(targets):
        t, distance = curve.closest_point(target)
        assert (t, distance) == (ts[k], distances[k])
        assert distance <= np.sqrt(((sampled - target) ** 2).sum(axis=1)).min() + curve.distance_bound(target)
        assert abs(np.sqrt(((curve(t) - target) ** 2).sum()) - distance) <= curve.distance_bound(target)


def test_far_away_and_1d():
    curve = BezierCurve([[0.0, 0.0], [1.0, 3.0], [2.0, -3.0], [3.0, 0.0]])
    t, distance = curve.closest_point([1e6, 1e6])
    exact = exact_closest_distance(curve, [1e6, 1e6])
    assert abs(distance - exact) <= curve.distance_bound([1e6, 1e6])
    line = BezierCurve([[0.0], [4.0]])
    assert line.closest_point([5.0]) == (1.0, 1.0) and line.closest_point([1.0]) == (0.25, 0.0)


def test_bad_points_are_refused():
    curve = BezierCurve([[0.0, 0.0], [1.0, 1.0]])
    with pytest.raises(InvalidParameterError, match=r"shape \(dim,\) with dim = 2 \(the curve's\), got shape \(3,\)"):
        curve.closest_point([0.0, 1.0, 2.0])
    with pytest.raises(InvalidParameterError, match="must be finite"):
        curve.closest_point([float("nan"), 1.0])
    with pytest.raises(InvalidParameterError, match="real numbers"):
        curve.locate(["a", 1.0])
    with pytest.raises(InvalidParameterError, match=r"shape \(number of points, dim\)"):
        curve.closest_points([0.0, 1.0])
    for bad in (-1.0, float("inf"), True, "1e-9"):
        with pytest.raises(InvalidParameterError, match="tolerance must be a finite non-negative distance"):
            curve.locate([0.0, 0.0], tolerance=bad)
    assert curve.locate([0.5, 0.5], tolerance=Fraction(1, 10**9)).tolist() == [0.5]
    ts, distances = curve.closest_points(np.zeros((0, 2)))
    assert ts.shape == distances.shape == (0,)


# ---------------------------------------------------------------------------------------- locate
DHERMES_LOCATE = [
    # (nodes as rows, point, expected parameters): dhermes/bezier tests/unit/test__py_curve_helpers.py
    # Test_locate_point and tests/unit/test_curve.py test_locate; its expected values are exact (assertEqual)
    ([[0.0, 0.0, 0.0], [3.0, 0.0, -1.0], [1.0, 1.0, 3.0]], [43.0 / 64, 1.0 / 64, -11.0 / 64], [0.125]),
    ([[0.0, 0.0], [0.5, 1.0], [1.0, 0.0]], [0.5, 0.5], [0.5]),
    ([[0.0, 0.0], [0.5, 1.0], [1.0, 0.0]], [0.5, 2.0], []),  # test_no_match: None there
    ([[0.0, 0.0], [1.0, 1.0], [2.0, -1.0], [5.0, 1.0]], "C(0.75)", [0.75]),
]


@pytest.mark.parametrize(("nodes", "point", "expected"), DHERMES_LOCATE)
def test_dhermes_locate_cases(nodes, point, expected):
    curve = BezierCurve(nodes)
    target = curve(0.75) if point == "C(0.75)" else point
    assert curve.locate(target).tolist() == expected


def test_dhermes_self_intersection_gives_both_parameters():
    # dhermes/bezier test_failure_on_invalid: the curve passes twice through the point, bezier raises ValueError
    curve = BezierCurve([[0.0, 2.0], [-1.0, 0.0], [1.0, 1.0], [-0.75, 1.625]])
    found = curve.locate([-0.25, 1.375])
    assert found.shape == (2,)
    for t in found:
        assert np.sqrt(((curve(t) - [-0.25, 1.375]) ** 2).sum()) <= curve.distance_bound([-0.25, 1.375])


def test_locate_tolerance_and_spline_joins():
    curve = BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, -1.0], [5.0, 1.0]])
    near = curve(0.3) + np.array([0.0, 2.0**-20])
    assert curve.locate(near).size == 0
    assert curve.locate(near, tolerance=2.0**-19).size == 1
    spline = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
    assert spline.locate([2.0]).tolist() == [0.5]  # the join of two spans: one parameter
    assert spline.locate([4.0]).tolist() == [1.0]


# ---------------------------------------------------------------------------------------- parameters and kinds
def test_native_parameters_of_a_spline_on_its_domain():
    spline = BSplineCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], [2, 2, 2, 5, 7, 7, 7])
    t, distance = spline.closest_point(spline(6.0))
    assert abs(t - 6.0) <= 1e-9 and distance <= spline.distance_bound(spline(6.0))
    assert spline.locate(spline(2.0)).tolist() == [2.0] and spline.locate(spline(7.0)).tolist() == [7.0]
    assert spline.closest_point([-10.0, 0.0])[0] == 2.0


def test_unclamped_spline_box_and_closest_point():
    spline = BSplineCurve([[0.0, 0.0], [1.0, 3.0], [3.0, -2.0], [4.0, 1.0], [6.0, 0.0]], [0, 1, 2, 3, 4, 5, 6, 7, 8])
    lower, upper = spline.bounding_box()
    sampled = samples(spline, 20001)
    step = np.abs(np.diff(sampled, axis=0)).max(axis=0)
    assert np.all(sampled >= lower - spline.box_bound()) and np.all(sampled <= upper + spline.box_bound())
    assert np.all(sampled.min(axis=0) - lower <= step) and np.all(upper - sampled.max(axis=0) <= step)
    start, end = spline.domain
    t, _ = spline.closest_point([100.0, 0.0])
    assert t == end and spline.closest_point([-100.0, 0.0])[0] == start


def test_exact_curves_are_searched_in_float():
    exact = BezierCurve([[Fraction(0), Fraction(0)], [Fraction(1), Fraction(2)], [Fraction(3), Fraction(-1)]])
    assert exact.closest_point([1.0, 1.0]) == exact.to_float().closest_point([1.0, 1.0])
    assert exact.locate([Fraction(0), Fraction(0)]).tolist() == [0.0]


def test_point_curves_and_lines():
    point = BezierCurve([[1.0, 2.0]])
    assert point.closest_point([4.0, 6.0]) == (0.0, 5.0)
    assert [a.tolist() for a in point.bounding_box()] == [[1.0, 2.0], [1.0, 2.0]]
    line = BezierCurve([[0.0, 0.0, 0.0], [2.0, 2.0, 2.0]])
    assert [a.tolist() for a in line.bounding_box()] == [[0.0, 0.0, 0.0], [2.0, 2.0, 2.0]]
    assert line.locate([1.0, 1.0, 1.0]).tolist() == [0.5]


def test_many_points_at_once_match_dense_sampling():
    rng = np.random.default_rng(21)
    curve = random_curve(rng, 5, 3, rational=True)
    targets = rng.normal(size=(2000, 3)) * np.abs(curve.points).max()
    ts, distances = curve.closest_points(targets)
    assert ts.shape == distances.shape == (2000,)
    sampled = samples(curve, 20001)
    dense = np.sqrt(((targets[:, None, :] - sampled[None, ::10]) ** 2).sum(axis=-1)).min(axis=1)
    bounds = 16 * (5 + 3) * EPS * (np.abs(curve.points).max() + np.sqrt((targets**2).sum(axis=1)))
    assert np.all(distances <= dense + bounds)
    assert np.all(np.abs(np.sqrt(((curve.evaluate(ts) - targets) ** 2).sum(axis=1)) - distances) <= bounds)


def exact_rational_box(curve: BezierCurve) -> tuple[np.ndarray, np.ndarray]:
    """The box of a rational Bezier curve, exactly: critical points of A_c / w from A_c' w - A_c w' in power form."""
    exact = curve.to_exact()
    homogeneous = BezierCurve(exact.homogeneous_points).to_power()
    w = list(homogeneous[:, -1])
    lower, upper = [], []
    for c in range(curve.dim):
        a = list(homogeneous[:, c])
        left, right = power_multiply(power_derivative(a), w), power_multiply(a, power_derivative(w))
        numerator = [x - y for x, y in zip(left, right, strict=True)]
        ts = [Fraction(0), Fraction(1), *exact_critical(numerator)]
        values = [power_value(a, t) / power_value(w, t) for t in ts]
        lower.append(float(min(values)))
        upper.append(float(max(values)))
    return np.array(lower), np.array(upper)


@pytest.mark.parametrize("seed", range(10))
def test_rational_box_against_the_exact_box(seed):
    rng = np.random.default_rng(100 + seed)
    curve = random_curve(rng, int(rng.integers(2, 5)), 2, rational=True)
    lower, upper = curve.bounding_box()
    exact_lower, exact_upper = exact_rational_box(curve)
    bound = curve.box_bound()
    assert np.all(np.abs(lower - exact_lower) <= bound) and np.all(np.abs(upper - exact_upper) <= bound)


def test_center_of_curvature_of_a_parabola_vertex():
    # y = x^2 at its vertex has curvature radius 1/2: from (0, 1/2) the distance is flat to fourth order (a triple root)
    parabola = BezierCurve([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]])
    t, distance = parabola.closest_point([0.0, 0.5])
    assert abs(distance - 0.5) <= parabola.distance_bound([0.0, 0.5])
    assert abs(t - 0.5) <= 1e-3  # distance - 1/2 grows like x^4: t is determined only to about bound^(1/4)


@pytest.mark.parametrize("end", [0.0, 1.0])
def test_points_beyond_the_ends_along_the_tangent(end):
    curve = BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    tangent = curve.points[1] - curve.points[0] if end == 0 else curve.points[-1] - curve.points[-2]
    for reach in (1e-12, 1e-6, 1.0, 1e6):
        target = curve(end) + (-1 if end == 0 else 1) * reach * tangent
        t, distance = curve.closest_point(target)
        assert t == end and abs(distance - reach * np.hypot(*tangent)) <= curve.distance_bound(target)


@given(st.integers(0, 10**6), st.booleans(), st.floats(0, 1))
@settings(max_examples=40, deadline=None)
def test_a_point_on_a_spline_is_found(seed, rational, fraction):
    rng = np.random.default_rng(seed)
    spline = random_spline(rng, spans=int(rng.integers(1, 12)), degree=int(rng.integers(1, 5)), dim=3, rational=rational)
    start, end = spline.domain
    t0 = start + (end - start) * fraction
    point = spline(min(max(t0, start), end))
    t, distance = spline.closest_point(point)
    assert distance <= spline.distance_bound(point)
    assert start <= t <= end and np.sqrt(((spline(t) - point) ** 2).sum()) <= spline.distance_bound(point)


PEER_INVERSION = [
    # (control points, knots, parameter, the peer's tolerance on the parameter), ported as data:
    # stpotter16/PySplineFit tests/test_parameterize.py test_curve_inversion (atol 1e-2)
    ([[0, 0, 0], [1, 2, 0], [2, 2, 0], [3, 0, 0]], [0, 0, 0, 0, 1, 1, 1, 1], 0.25, 1e-2),
    ([[0, 0, 0], [1, 2, 0], [2, 2, 0], [3, 0, 0]], [0, 0, 0, 0, 1, 1, 1, 1], 0.5, 1e-2),
    ([[0, 0, 0], [1, 2, 0], [2, 2, 0], [3, 0, 0]], [0, 0, 0, 0, 1, 1, 1, 1], 0.75, 1e-2),
    # a Julia NURBS package's "Point inversion on curve" test (abs(u_found - u_test) < 1e-6)
    ([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0, 1, 1, 1, 1], 0.4, 1e-6),
]


@pytest.mark.parametrize(("points", "knots", "parameter", "tolerance"), PEER_INVERSION)
def test_peer_point_inversion_cases(points, knots, parameter, tolerance):
    spline = BSplineCurve(np.array(points, dtype=float), np.array(knots, dtype=float))
    point = spline(parameter)
    t, distance = spline.closest_point(point)
    assert abs(t - parameter) < tolerance and distance <= spline.distance_bound(point)
    assert spline.locate(point).tolist() == [t]
    # polarcad's own promise is much tighter than the peers': the parameter to a few ulps here (C' is not small)
    assert abs(t - parameter) <= 2.0**-40


# ---------------------------------------------------------------------------------------- the span equations, exactly
@given(st.integers(1, 4), st.integers(1, 3), st.booleans(), st.integers(0, 10**6))
@settings(max_examples=40, deadline=None)
def test_distance_equation_is_the_dot_product_exactly(degree, dim, rational, seed):
    rng = np.random.default_rng(seed)
    points = [[Fraction(int(x), 7) for x in row] for row in rng.integers(-20, 20, (degree + 1, dim))]
    weights = [Fraction(int(w), 5) for w in rng.integers(2, 12, degree + 1)] if rational else None
    curve = BezierCurve(points, weights)
    target = [Fraction(int(x), 3) for x in rng.integers(-9, 9, dim)]
    t = Fraction(int(rng.integers(0, 97)), 97)
    a, b, _, _ = distance_equations(curve._values(), rational)
    f = a - b @ np.array(target, dtype=object)
    value = sum(c * comb(len(f) - 1, i) * (1 - t) ** (len(f) - 1 - i) * t**i for i, c in enumerate(f))
    # the exact reference through the power form of the homogeneous curve: (C - p) . C' times w^3
    weight_column = [[Fraction(1)]] + [[Fraction(0)]] * degree  # w = 1 for a polynomial curve
    power = BezierCurve(curve.homogeneous_points).to_power() if rational else np.hstack([curve.to_power(), weight_column])
    h = [power_value(list(power[:, c]), t) for c in range(dim + 1)]
    h1 = [power_value(power_derivative(list(power[:, c])), t) if degree else Fraction(0) for c in range(dim + 1)]
    w, w1 = h[-1], h1[-1]
    expected = sum((h[c] / w - target[c]) * (h1[c] * w - h[c] * w1) / w**2 for c in range(dim)) * (w**3 if rational else 1)
    assert value == expected


def test_every_tie_once_per_contact():
    # a symmetric parabola y = x^2 seen from (0, 2): two feet at x = +-sqrt(3/2), both at the same distance
    parabola = BezierCurve([[-2.0, 4.0], [0.0, -4.0], [2.0, 4.0]])
    ts, distance = parabola.closest_point([0.0, 2.0], every=True)
    assert ts.shape == (2,) and abs(ts[0] + ts[1] - 1.0) <= 1e-12
    assert abs(distance - np.sqrt(7.0) / 2) <= parabola.distance_bound([0.0, 2.0])
    ring = circle(2.0)
    ts, distance = ring.closest_point([0.0, 0.0], every=True)  # all of the circle: one contact
    assert ts.shape == (1,) and abs(distance - 2.0) <= ring.distance_bound([0.0, 0.0])
