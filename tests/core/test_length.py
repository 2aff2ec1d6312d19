"""Arc length with a certified bound, and its inverse (issue 11, part H2).

Every length is checked against a closed form (circle arcs r theta, lines, parabolas
through asinh, a cusp cubic) or a long-double reference (composite Gauss-Legendre
in x87 extended precision, converged to its own stated uncertainty), in units of
eps times the length: |computed - true| <= bound, always; and the bound is not
absurdly loose (its size in eps * L is asserted per family and the ratio
bound / error reported).
"""

from __future__ import annotations

import math
from fractions import Fraction as Fr

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import polarcad
from polarcad.core.kernels import quadrature

EPS = 2.0**-52
U = EPS / 2
LD = np.longdouble
EXTENDED = float(np.finfo(LD).eps) < 1e-18
needs_extended = pytest.mark.skipif(not EXTENDED, reason="the reference needs an extended-precision long double (x86)")


# ---------------------------------------------------------------------- the reference
def _ld(value: object) -> LD:
    fraction = Fr(value)  # type: ignore[arg-type]
    return LD(fraction.numerator) / LD(fraction.denominator)


def _casteljau(coefficients: np.ndarray, t: np.ndarray) -> np.ndarray:
    stage = np.broadcast_to(coefficients, (t.shape[0],) + coefficients.shape).copy()
    for _ in range(coefficients.shape[0] - 1):
        stage = (1 - t)[:, None, None] * stage[:, :-1] + t[:, None, None] * stage[:, 1:]
    return stage[:, 0]


def _speed(points: np.ndarray, weights: np.ndarray | None, t: np.ndarray) -> np.ndarray:
    d = points.shape[0] - 1
    if d == 0:
        return np.zeros(t.shape[0], dtype=LD)
    if weights is None:
        value = _casteljau(d * (points[1:] - points[:-1]), t)
        return np.sqrt(np.sum(value * value, axis=-1))
    a = points * weights[:, None]
    value, weight = _casteljau(a, t), _casteljau(weights[:, None], t)[:, 0]
    da = _casteljau(d * (a[1:] - a[:-1]), t)
    dw = _casteljau(d * (weights[1:] - weights[:-1])[:, None], t)[:, 0]
    numerator = da * weight[:, None] - value * dw[:, None]
    return np.sqrt(np.sum(numerator * numerator, axis=-1)) / weight**2


def _rule(m: int) -> tuple[np.ndarray, np.ndarray]:
    nodes, weights = quadrature._decimal_rule(m)
    return np.array([LD(str(x)) for x in nodes]), np.array([LD(str(w)) for w in weights])


def reference(points: object, weights: object, a: object = 0, b: object = 1, breaks: tuple = ()) -> tuple[float, float]:
    """(length, uncertainty) of a Bezier curve on [a, b] (a <= b), composite 24-point Gauss-Legendre in long double.

    Breaks (cusps) split the integral. The uncertainty is the difference of two
    resolutions plus 1e-18 relative; resolutions double until it is below
    1e-17 of the length or 512 pieces.
    """
    p = np.vectorize(_ld, otypes=[object])(np.asarray(points, dtype=object)).astype(LD)
    w = None if weights is None else np.vectorize(_ld, otypes=[object])(np.asarray(weights, dtype=object)).astype(LD)
    lo, hi = _ld(a), _ld(b)
    nodes, rule = _rule(24)
    edges = sorted({lo, hi, *(_ld(x) for x in breaks if a < x < b)})

    def run(k: int) -> LD:
        total = LD(0)
        for left, right in zip(edges[:-1], edges[1:], strict=True):
            grid = left + (right - left) * np.arange(k + 1, dtype=LD) / k
            t = (grid[:-1, None] + (grid[1:] - grid[:-1])[:, None] * nodes[None, :]).ravel()
            total += np.sum((_speed(p, w, t).reshape(k, 24) @ rule) * (grid[1:] - grid[:-1]))
        return total

    k, previous = 4, run(4)
    while True:
        current = run(2 * k)
        uncertainty = abs(current - previous) + abs(current) * LD(1e-18)
        if uncertainty <= abs(current) * LD(1e-17) or k >= 256:
            return float(current), float(uncertainty)
        k, previous = 2 * k, current


def _random_bezier(rng: np.random.Generator, degree: int, dim: int, rational: bool) -> polarcad.BezierCurve:
    points = rng.uniform(-1, 1, (degree + 1, dim)) * 10.0 ** int(rng.integers(-3, 4)) + rng.uniform(-5, 5, dim)
    weights = rng.uniform(0.5, 2.0, degree + 1) if rational else None
    return polarcad.BezierCurve(points, weights)


# ---------------------------------------------------------------------- peer cases
# dhermes/bezier tests/unit/hazmat/test_curve_helpers.py, Test_compute_length: (nodes as rows, expected, tolerance)
DHERMES_CASES = [
    ([[0.0, 0.0]], 0.0, 0.0),                                              # test_degree_zero: assertEqual
    ([[0.0, 0.0], [3.0, 4.0]], 5.0, 0.0),                                  # test_linear: assertEqual
    ([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]], math.sqrt(5.0) + 0.5 * math.asinh(2.0), 1e-15),  # test_quadratic: < 1e-15
]


@pytest.mark.parametrize(("nodes", "expected", "tolerance"), DHERMES_CASES)
def test_dhermes_bezier_compute_length_cases(nodes: list, expected: float, tolerance: float) -> None:
    length, bound = polarcad.BezierCurve(nodes).length(with_bound=True)
    assert abs(length - expected) <= tolerance
    assert bound <= 64 * EPS * max(expected, 1.0)


# ---------------------------------------------------------------------- closed forms
def _exact_arc(tau: Fr, radius: Fr) -> tuple[polarcad.BezierCurve, float]:
    """A circle arc with rational data: tan(theta / 2) = tau, weights (1, 1, 1 + tau^2) (shape factor cos^2(theta / 2))."""
    cos, sin = (1 - tau * tau) / (1 + tau * tau), 2 * tau / (1 + tau * tau)
    points = [[radius, Fr(0)], [radius, radius * tau], [radius * cos, radius * sin]]
    return polarcad.BezierCurve(points, [Fr(1), Fr(1), 1 + tau * tau]), float(radius) * 2 * math.atan(float(tau))


@pytest.mark.parametrize("radius", [Fr(1, 1000), Fr(3, 7), Fr(1), Fr(250), Fr(10**6)])
def test_circle_arcs_are_r_theta_within_the_bound(radius: Fr) -> None:
    for tau in [Fr(1, 10**6), Fr(1, 1000), Fr(1, 7), Fr(1, 3), Fr(1, 2), Fr(5, 7), Fr(1), Fr(7, 5), Fr(3), Fr(40)]:
        arc, expected = _exact_arc(tau, radius)
        length, bound = arc.length(with_bound=True)
        assert abs(length - expected) <= bound + 2 * U * expected  # the closed form's own rounding: 2 u
        # theta up to 143 degrees: a few dozen eps; 177 degrees (weights 1, 1, 1601) costs more
        assert bound <= (200 if tau <= 3 else 5000) * EPS * expected


def test_float_circle_arcs_many_angles() -> None:
    """The usual float arc (weight cos(theta / 2)): r theta within the bound plus the inputs' rounding (8 eps r theta)."""
    for theta in np.linspace(0.01, 3.1, 40):
        for radius in (1e-3, 1.0, 1e3):
            half = theta / 2
            points = radius * np.array([[1.0, 0.0], [1.0, math.tan(half)], [math.cos(theta), math.sin(theta)]])
            arc = polarcad.BezierCurve(points, [1.0, math.cos(half), 1.0])
            length, bound = arc.length(with_bound=True)
            assert abs(length - radius * theta) <= bound + 8 * EPS * radius * theta
            assert bound <= (400 if theta <= 2.5 else 5000) * EPS * radius * theta  # small middle weights cost more


def _exact_circle() -> polarcad.BSplineCurve:
    """The full unit circle, four rational quarter arcs with weights (1, 1, 2) scaled to chain: exact data."""
    points = [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]]
    weights = [1, 1, 2, 2, 4, 4, 8, 8, 16]
    knots = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
    return polarcad.BSplineCurve([[Fr(x), Fr(y)] for x, y in points], [Fr(k) for k in knots], [Fr(w) for w in weights])


def test_full_circle_as_a_rational_bspline() -> None:
    circle = _exact_circle()
    length, bound = circle.length(with_bound=True)
    assert abs(length - 2 * math.pi) <= bound + 2 * U * 2 * math.pi
    assert bound <= 300 * EPS * 2 * math.pi
    quarter, quarter_bound = circle.length(1, 2, with_bound=True)
    assert abs(quarter - math.pi / 2) <= quarter_bound + U * math.pi
    s = np.sqrt(0.5)  # the usual float circle: 9 points, weights 1, 1/sqrt(2), ...
    floats = polarcad.BSplineCurve(
        [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
        [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], [1, s, 1, s, 1, s, 1, s, 1],
    )
    length, bound = floats.length(with_bound=True)
    assert abs(length - 2 * math.pi) <= bound + 8 * EPS * 2 * math.pi
    assert bound <= 1000 * EPS * 2 * math.pi


def test_line_segments_are_exact_within_a_few_eps() -> None:
    rng = np.random.default_rng(11)
    for _ in range(300):
        p0, p1 = rng.uniform(-100, 100, (2, 3))
        a, b = rng.uniform(0, 1, 2)
        line = polarcad.BezierCurve([p0, p1])
        length, bound = line.length(a, b, with_bound=True)
        expected = float(abs(Fr(b) - Fr(a))) * math.dist(p0, p1)  # within 2 u of the true length
        assert abs(length - expected) <= 4 * EPS * expected
        assert abs(length - expected) <= bound + 2 * U * expected
    assert polarcad.BezierCurve([[0.0, 0.0], [3.0, 4.0]]).length() == 5.0


def test_elevated_line_is_the_chord() -> None:
    line = polarcad.BezierCurve([[Fr(0), Fr(0)], [Fr(1), Fr(2)], [Fr(2), Fr(4)], [Fr(3), Fr(6)]])  # evenly spaced: speed constant
    length, bound = line.length(with_bound=True)
    assert abs(length - 3 * math.sqrt(5)) <= min(bound, 4 * EPS * 3 * math.sqrt(5)) + U * 3 * math.sqrt(5)


@pytest.mark.parametrize("c", [Fr(1, 1000), Fr(1, 10), Fr(1, 2), Fr(1), Fr(3), Fr(17, 2), Fr(100)])
def test_parabola_arcs_have_the_asinh_closed_form(c: Fr) -> None:
    """y = c x^2 on [0, 1] (control points (0, 0), (1/2, 0), (1, c)): L = sqrt(1 + 4c^2) / 2 + asinh(2c) / (4c)."""
    parabola = polarcad.BezierCurve([[Fr(0), Fr(0)], [Fr(1, 2), Fr(0)], [Fr(1), c]])
    cc = _ld(c)
    expected = float(np.sqrt(1 + 4 * cc * cc) / 2 + np.arcsinh(2 * cc) / (4 * cc))
    length, bound = parabola.length(with_bound=True)
    assert abs(length - expected) <= bound + U * expected
    assert bound <= 128 * EPS * expected
    half, half_bound = parabola.length(0, Fr(1, 2), with_bound=True)  # x in [0, 1/2]
    expected_half = float(np.sqrt(1 + cc * cc) / 4 + np.arcsinh(cc) / (4 * cc))
    assert abs(half - expected_half) <= half_bound + U * expected_half


def _cusp_length(u: float) -> LD:
    """Integral_0^|u| |v| sqrt(4 + 9 v^2) dv for C(t) = ((t - t0)^2, (t - t0)^3), u = t - t0."""
    v = LD(u)
    return ((4 + 9 * v * v) ** LD(1.5) - 8) / 27


@pytest.mark.parametrize("t0", [Fr(1, 2), Fr(3, 10), Fr(1, 7), Fr(0), Fr(99, 100)])
def test_cusp_cubic_gets_a_correct_certified_bound(t0: Fr) -> None:
    """Speed 0 inside (or at an end): the bound still holds, and stays a few hundred eps of the length."""
    # C(t) = ((t - t0)^2, (t - t0)^3) in power form
    x = [t0 * t0, -2 * t0, Fr(1), Fr(0)]
    y = [-t0**3, 3 * t0 * t0, -3 * t0, Fr(1)]
    cusp = polarcad.BezierCurve.from_power([[a, b] for a, b in zip(x, y, strict=True)])
    expected = float(_cusp_length(float(t0)) + _cusp_length(float(1 - t0)))
    length, bound = cusp.length(with_bound=True)
    assert abs(length - expected) <= bound + U * expected
    assert bound <= 400 * EPS * expected
    if 0 < t0 < 1:  # the parameter of the cusp from its length
        t, t_bound = cusp.parameter_at_length(float(_cusp_length(float(t0))), with_bound=True)
        assert abs(t - float(t0)) <= t_bound + U
        floats = cusp.to_float()
        assert abs(floats.length() - expected) <= floats.length(with_bound=True)[1] + U * expected


@needs_extended
def test_very_short_pieces() -> None:
    rng = np.random.default_rng(5)
    for _ in range(40):
        curve = _random_bezier(rng, 3, 3, bool(rng.integers(0, 2)))
        t = float(rng.uniform(0, 0.9))
        for width in (1e-4, 1e-9, 1e-13):
            length, bound = curve.length(t, t + width, with_bound=True)
            expected, uncertainty = reference(curve.points, curve.weights, t, t + width)
            assert abs(length - expected) <= bound + uncertainty
            assert bound <= 1000 * EPS * expected  # measured: up to about 350


@needs_extended
@pytest.mark.parametrize("rational", [False, True])
def test_degree_25(rational: bool) -> None:
    rng = np.random.default_rng(25 + rational)
    for _ in range(4):
        curve = _random_bezier(rng, 25, 3, rational)
        length, bound = curve.length(with_bound=True)
        expected, uncertainty = reference(curve.points, curve.weights)
        assert abs(length - expected) <= bound + uncertainty
        assert bound <= (20000 if rational else 6000) * EPS * expected


# ---------------------------------------------------------------------- thousands of cases
@needs_extended
def test_the_bound_is_never_exceeded_on_random_curves() -> None:
    """1200 random Bezier curves (degree 1..25, 2D/3D, rational or not, random intervals): 0 violations.

    Also the looseness: the median of bound / error (cases with a nonzero error)
    and the median bound in eps * L per degree class.
    """
    rng = np.random.default_rng(2026)
    ratios, sizes = [], {}
    for case in range(1200):
        degree = int(rng.choice([1, 2, 3, 3, 3, 4, 5, 7, 10, 15, 25]))
        rational = bool(rng.integers(0, 2))
        curve = _random_bezier(rng, degree, int(rng.integers(2, 4)), rational)
        a, b = (0.0, 1.0) if case % 4 == 0 else sorted(float(x) for x in rng.uniform(0, 1, 2))
        length, bound = curve.length(a, b, with_bound=True)
        expected, uncertainty = reference(curve.points, curve.weights, a, b)
        if uncertainty > 1e-3 * bound:  # a near-cusp the reference has not resolved: its check says nothing
            continue
        error = abs(length - expected)
        assert error <= bound + uncertainty, (case, degree, rational, error, bound)
        if error > uncertainty:
            ratios.append(bound / error)
        sizes.setdefault((degree <= 5, rational), []).append(bound / (EPS * expected))
    assert len(ratios) > 300
    print(f"\nbound / error: median {np.median(ratios):.0f}, worst (smallest) {min(ratios):.1f}")
    for key, values in sorted(sizes.items()):
        print(f"degree <= 5: {key[0]}, rational: {key[1]}: median bound {np.median(values):.0f} eps L, max {max(values):.0f}")
    assert np.median(sizes[(True, False)]) <= 100 and np.median(sizes[(True, True)]) <= 600


@needs_extended
def test_bsplines_against_the_reference() -> None:
    rng = np.random.default_rng(7)
    for case in range(120):
        degree, spans = int(rng.integers(1, 6)), int(rng.integers(1, 9))
        inner = np.sort(rng.uniform(0, 2, spans - 1))
        knots = np.concatenate([[0.0] * (degree + 1), inner, [2.0] * (degree + 1)])
        count = len(knots) - degree - 1
        rational = bool(case % 2)
        spline = polarcad.BSplineCurve(rng.uniform(-3, 3, (count, 3)), knots, rng.uniform(0.5, 2, count) if rational else None)
        a, b = sorted(float(x) for x in rng.uniform(0, 2, 2))
        length, bound = spline.length(a, b, with_bound=True)
        expected, uncertainty = 0.0, 0.0
        exact = spline.to_exact()
        for piece, (left, right) in zip(exact.bezier_pieces(), _span_bounds(exact), strict=True):
            lo, hi = max(Fr(a), left), min(Fr(b), right)
            if lo < hi:
                value, error = reference(piece.points, piece.weights, (lo - left) / (right - left), (hi - left) / (right - left))
                expected, uncertainty = expected + value, uncertainty + error
        assert abs(length - expected) <= bound + uncertainty + U * expected, (case, length, expected, bound)


def _span_bounds(spline: polarcad.BSplineCurve) -> list[tuple[Fr, Fr]]:
    return [(spline.knots[k], spline.knots[k + 1]) for k in spline.spans]


# ---------------------------------------------------------------------- properties
def _curves(draw: st.DrawFn, exact: bool = False) -> polarcad.BezierCurve:
    degree = draw(st.integers(1, 6))
    coordinate = st.integers(-50, 50)
    points = [[Fr(draw(coordinate), 7), Fr(draw(coordinate), 7)] for _ in range(degree + 1)]
    weights = [Fr(draw(st.integers(4, 16)), 8) for _ in range(degree + 1)] if draw(st.booleans()) else None
    curve = polarcad.BezierCurve(points, weights)
    return curve if exact else curve.to_float()


curves = st.composite(_curves)
fractions = st.integers(0, 1024).map(lambda k: k / 1024)  # dyadic: 1 - x is exact


@settings(max_examples=60, deadline=None)
@given(curves(), fractions, fractions, fractions)
def test_length_is_additive_over_splits(curve: polarcad.BezierCurve, a: float, b: float, c: float) -> None:
    a, b, c = sorted((a, b, c))
    whole, whole_bound = curve.length(a, c, with_bound=True)
    left, left_bound = curve.length(a, b, with_bound=True)
    right, right_bound = curve.length(b, c, with_bound=True)
    assert abs(whole - (left + right)) <= whole_bound + left_bound + right_bound + U * (left + right)


@settings(max_examples=60, deadline=None)
@given(curves(), fractions, fractions)
def test_length_is_invariant_under_reversal(curve: polarcad.BezierCurve, a: float, b: float) -> None:
    forward, forward_bound = curve.length(a, b, with_bound=True)
    backward, backward_bound = curve.reverse().length(1 - a, 1 - b, with_bound=True)  # 1 - x is exact for these x
    assert abs(forward - backward) <= forward_bound + backward_bound
    assert curve.length(b, a) == forward  # a > b measures the same piece


@settings(max_examples=40, deadline=None)
@given(curves(exact=True), st.integers(-20, 20), st.integers(-20, 20), st.booleans())
def test_length_is_invariant_under_rigid_motions(curve: polarcad.BezierCurve, dx: int, dy: int, mirror: bool) -> None:
    cos, sin = Fr(3, 5), Fr(4, 5)  # an exact rotation (3-4-5), a translation, maybe a reflection
    sign = -1 if mirror else 1
    moved = [[cos * x - sin * y + dx, sign * (sin * x + cos * y) + dy] for x, y in curve.points]
    image = polarcad.BezierCurve(moved, curve.weights)
    length, bound = curve.length(with_bound=True)
    image_length, image_bound = image.length(with_bound=True)
    assert abs(length - image_length) <= bound + image_bound


@settings(max_examples=60, deadline=None)
@given(curves())
def test_length_lies_between_chord_and_control_polygon(curve: polarcad.BezierCurve) -> None:
    length, bound = curve.length(with_bound=True)
    points = curve.points
    polygon = float(np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)))
    chord = float(np.linalg.norm(points[-1] - points[0]))
    slack = (curve.degree + 3) * U * polygon  # the float polygon's and chord's own rounding
    assert chord - slack - bound <= length <= polygon + slack + bound


@settings(max_examples=40, deadline=None)
@given(curves(), fractions)
def test_parameter_at_length_inverts_length(curve: polarcad.BezierCurve, t: float) -> None:
    """t^ = parameter_at_length(L~(0, t)): |L~(0, t^) - L~(0, t)| <= max speed * beta + 2 B(0, t) + B(0, t^)."""
    s, s_bound = curve.length(0, t, with_bound=True)
    total = curve.length()
    if total == 0:
        return
    if s > total:  # L~(0, t) may round past L~(0, 1) by its bounds
        s = total
    t_hat, beta = curve.parameter_at_length(s, with_bound=True)
    back, back_bound = curve.length(0, t_hat, with_bound=True)
    values = curve.homogeneous_points if curve.is_rational else curve.points
    weights = curve.weights if curve.is_rational else np.ones(len(values))
    speed = 4 * curve.degree * np.max(weights) / np.min(weights) * np.max(np.linalg.norm(curve.points - curve.points[0], axis=1))
    assert abs(back - s) <= speed * beta + 2 * s_bound + back_bound + 4 * U * total


# ---------------------------------------------------------------------- the inverse
def test_parameter_at_length_on_a_line_and_an_arc() -> None:
    line = polarcad.BezierCurve([[0.0, 0.0], [3.0, 4.0]])
    assert line.parameter_at_length([0.0, 1.25, 2.5, 5.0]).tolist() == [0.0, 0.25, 0.5, 1.0]
    arc, theta = _exact_arc(Fr(1, 2), Fr(2))
    fractions = np.linspace(0, 1, 1001)
    t, bound = arc.parameter_at_length(fractions, fraction=True, with_bound=True)
    assert np.all(np.diff(t) > 0) and t[0] == 0.0 and t[-1] == 1.0
    x, y = arc.to_float().evaluate(t).T
    angles = np.arctan2(y, x)
    # |C'| <= 2 r theta (|C'| of this arc, t in [0, 1]), angle error = length error / r
    assert np.all(np.abs(angles - fractions * theta / 2) <= 2 * theta * bound + 8 * EPS)
    assert np.max(bound) <= 1e-12


def test_parameter_at_length_is_vectorised_and_monotone_on_a_bspline() -> None:
    rng = np.random.default_rng(3)
    inner = np.sort(rng.uniform(0, 1, 49))
    spline = polarcad.BSplineCurve(rng.normal(size=(53, 3)), np.concatenate([[0.0] * 4, inner, [1.0] * 4]))
    total, total_bound = spline.length(with_bound=True)
    s = np.sort(rng.uniform(0, total, 1000))
    t, bound = spline.parameter_at_length(s, with_bound=True)
    assert np.all(np.diff(t) >= 0)
    for index in range(0, 1000, 97):  # the length back to each parameter
        back, back_bound = spline.length(0, t[index], with_bound=True)
        near = np.linspace(t[index] - bound[index], t[index] + bound[index], 3).clip(0, 1)
        speed = float(np.max(np.linalg.norm(spline.derivatives(near, 1)[:, 1], axis=1)))
        assert abs(back - s[index]) <= back_bound + total_bound + 2 * speed * bound[index] + 4 * U * total


def test_parameter_at_length_refuses_lengths_outside_the_curve() -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]])
    total = curve.length()
    with pytest.raises(polarcad.InvalidParameterError, match=r"lengths must lie in \[0, .*\], got -0.5 at index 0"):
        curve.parameter_at_length(-0.5)
    with pytest.raises(polarcad.InvalidParameterError, match="at index 1"):
        curve.parameter_at_length([0.0, total * 1.01])
    with pytest.raises(polarcad.InvalidParameterError, match=r"fractions of the length must lie in \[0, 1.0\]"):
        curve.parameter_at_length(1.5, fraction=True)
    with pytest.raises(polarcad.InvalidParameterError, match=r"the lengths s\[0\] must be a finite real number, got nan"):
        curve.parameter_at_length([float("nan")])
    with pytest.raises(polarcad.InvalidParameterError, match="a curve of positive length, got a curve of length 0"):
        polarcad.BezierCurve([[1.0, 1.0], [1.0, 1.0]]).parameter_at_length(0.0)
    assert curve.parameter_at_length(total) == 1.0 and curve.parameter_at_length(1.0, fraction=True) == 1.0


# ---------------------------------------------------------------------- options and errors
def test_tolerance_steers_the_work_and_the_bound_holds() -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 3.0], [2.0, -3.0], [3.0, 0.0]])
    tight, tight_bound = curve.length(with_bound=True)
    loose, loose_bound = curve.length(tolerance=1e-6, with_bound=True)
    assert loose_bound <= 1e-6 and tight_bound <= 200 * EPS * tight
    assert abs(tight - loose) <= tight_bound + loose_bound


def test_exact_curves_are_measured_in_float_from_their_exact_data() -> None:
    exact = polarcad.BezierCurve([[Fr(0), Fr(0)], [Fr(1, 3), Fr(2)], [Fr(3), Fr(1, 7)], [Fr(4), Fr(0)]])
    length, bound = exact.length(Fr(1, 3), Fr(2, 3), with_bound=True)
    assert isinstance(length, float) and isinstance(bound, float)
    floats, float_bound = exact.to_float().length(1 / 3, 2 / 3, with_bound=True)
    # the float curve and interval are within u of the exact ones: their lengths within the bounds plus that
    assert abs(length - floats) <= bound + float_bound + 64 * EPS * length


def test_bspline_domain_and_extrapolation() -> None:
    spline = polarcad.BSplineCurve([[0.0, 0.0], [1.0, 0.0], [3.0, 0.0], [4.0, 0.0]], [0, 0, 0, 0.5, 1, 1, 1])
    assert spline.length() == 4.0
    with pytest.raises(polarcad.InvalidParameterError, match=r"the interval end b must lie in the domain \[0.0, 1.0\], got 1.5"):
        spline.length(0, 1.5)
    extended, bound = spline.length(0, 1.5, extrapolate=True, with_bound=True)
    assert abs(extended - float(spline.evaluate([1.5], extrapolate=True)[0, 0])) <= bound + 4 * EPS * extended
    with pytest.raises(polarcad.InvalidParameterError, match=r"the interval start a must lie in the domain \[0.0, 1.0\], got -0.25"):
        polarcad.BezierCurve([[0.0], [1.0]]).length(-0.25, 1)
    assert polarcad.BezierCurve([[0.0], [1.0]]).length(-1, 2, extrapolate=True) == 3.0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"a": float("nan")}, "the interval start a must be a finite real number, got nan"),
        ({"b": "1"}, r"the interval end b must be a finite real number, got '1' \(str\)"),
        ({"tolerance": 0.0}, "tolerance must be a positive finite number or None, got 0.0"),
        ({"tolerance": float("inf")}, "tolerance must be a positive finite number or None, got inf"),
        ({"tolerance": True}, "tolerance must be a positive finite number or None, got True"),
    ],
)
def test_length_refuses_bad_input(kwargs: dict, message: str) -> None:
    with pytest.raises(polarcad.InvalidParameterError, match=message):
        polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0]]).length(**kwargs)


def test_extrapolated_rational_piece_needs_positive_weights() -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 4.0, 1.0])
    with pytest.raises(polarcad.InvalidParameterError, match="the weight function must stay positive on the interval"):
        curve.length(0, 3, extrapolate=True)


def test_zero_length_pieces() -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]])
    assert curve.length(0.3, 0.3, with_bound=True) == (0.0, 0.0)
    assert polarcad.BezierCurve([[2.0, 1.0], [2.0, 1.0], [2.0, 1.0]]).length(with_bound=True) == (0.0, 0.0)


@pytest.mark.parametrize("power", [-1000, -600, 600, 1000])
@pytest.mark.parametrize("rational", [False, True])
def test_any_coordinate_size_neither_overflows_nor_underflows(power: int, rational: bool) -> None:
    """Lengths scale with the points: a power of 2 times the points gives that power times the length and bound."""
    points = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0], [4.0, 4.0]])
    weights = [1.0, 2.0, 1.0, 1.0] if rational else None
    factor = 2.0**power
    for curve, scaled in [
        (polarcad.BezierCurve(points, weights), polarcad.BezierCurve(points * factor, weights)),
        (polarcad.BSplineCurve(points, [0, 0, 0, 0.5, 1, 1, 1], weights),
         polarcad.BSplineCurve(points * factor, [0, 0, 0, 0.5, 1, 1, 1], weights)),
    ]:
        length, bound = curve.length(with_bound=True)
        big, big_bound = scaled.length(with_bound=True)
        assert big == length * factor and big_bound <= 2 * bound * factor
        assert scaled.parameter_at_length(0.5, fraction=True) == curve.parameter_at_length(0.5, fraction=True)
