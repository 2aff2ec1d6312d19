"""Derivatives and differential geometry (issue 11, H1): exact references, closed forms, bounds in eps * scale."""

from __future__ import annotations

from fractions import Fraction
from math import comb, factorial

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from polarcad import (
    BezierCurve,
    BSplineCurve,
    DegenerateCurveError,
    InvalidCurveError,
    InvalidParameterError,
    UnsupportedOperationError,
)
from polarcad.core.kernels import derivatives as kernels
from polarcad.core.pieces import bezier_spans

EPS = 2.0**-52


# --------------------------------------------------------------------------- exact, independent references
def _power_derivatives(coefficients: np.ndarray, t: Fraction, order: int) -> list[list[Fraction]]:
    """Derivatives 0 .. order of sum_k a_k t^k (exact), by differentiating the power form."""
    degree = coefficients.shape[0] - 1
    rows = []
    for m in range(order + 1):
        value = [Fraction(0)] * coefficients.shape[1]
        for k in range(m, degree + 1):
            factor = Fraction(factorial(k), factorial(k - m)) * t ** (k - m)
            value = [v + factor * a for v, a in zip(value, coefficients[k], strict=True)]
        rows.append(value)
    return rows


def _series_quotient(numerator: list[list[Fraction]], weight: list[Fraction]) -> list[list[Fraction]]:
    """Derivatives of A / w from those of A and w by power-series division (Taylor coefficients)."""
    order = len(weight) - 1
    a = [[x / factorial(m) for x in row] for m, row in enumerate(numerator)]
    w = [x / factorial(m) for m, x in enumerate(weight)]
    c: list[list[Fraction]] = []
    for m in range(order + 1):
        row = list(a[m])
        for i in range(1, m + 1):
            row = [r - w[i] * x for r, x in zip(row, c[m - i], strict=True)]
        c.append([r / w[0] for r in row])
    return [[x * factorial(m) for x in row] for m, row in enumerate(c)]


def _bezier_reference(curve: BezierCurve, t: Fraction, order: int, u_scale: Fraction = Fraction(1)) -> list[list[Fraction]]:
    """Exact derivatives of a Bezier curve (rational too) at t, each divided by u_scale^m (a span's width)."""
    exact = curve.to_exact()
    if exact.weights is None:
        rows = _power_derivatives(exact.to_power(), t, order)
    else:
        homogeneous = BezierCurve(exact.homogeneous_points)
        rows_h = _power_derivatives(homogeneous.to_power(), t, order)
        rows = _series_quotient([row[:-1] for row in rows_h], [row[-1] for row in rows_h])
    return [[x / u_scale**m for x in row] for m, row in enumerate(rows)]


def _spline_reference(curve: BSplineCurve, t: Fraction, order: int) -> list[list[Fraction]]:
    """Exact derivatives of a B-spline at t from its (exact) Bezier piece on the right-hand span."""
    spans = bezier_spans(curve.to_exact())
    span = next((s for s in spans if s.start <= t < s.end), spans[-1] if t >= spans[-1].start else spans[0])
    width = span.end - span.start
    return _bezier_reference(span.piece, (t - span.start) / width, order, width)


def _ratio(computed: np.ndarray, exact: list[list[Fraction]], scale: np.ndarray) -> float:
    """max over entries of |computed - exact| / (eps * scale); an exact zero error counts 0 whatever the scale."""
    worst = 0.0
    for m, row in enumerate(exact):
        for j, value in enumerate(row):
            error = abs(Fraction(float(computed[m, j])) - value)
            if error:
                assert scale[m, j] > 0, f"error {float(error)} with a zero scale at order {m}"
                worst = max(worst, float(error / Fraction(EPS * float(scale[m, j]))))
    return worst


def _random_curve(rng: np.random.Generator, degree: int, dim: int, rational: bool) -> BezierCurve:
    points = rng.uniform(-1, 1, (degree + 1, dim))
    weights = rng.uniform(0.5, 2.0, degree + 1) if rational else None
    return BezierCurve(points, weights)


# --------------------------------------------------------------------------- derivatives(ts, order)
@pytest.mark.parametrize("degree", range(1, 26))
def test_bezier_derivatives_within_the_bound(degree: int) -> None:
    rng = np.random.default_rng(degree)
    curve = _random_curve(rng, degree, 3, False)
    order = min(degree + 1, 4)
    ts = np.concatenate([rng.uniform(-0.25, 1.25, 12), [0.0, 1.0]])
    computed = curve.derivatives(ts, order)
    scales = kernels.bezier_error_scales(curve.points, ts, order)
    worst = max(_ratio(computed[n], _bezier_reference(curve, Fraction(t), order), scales[n]) for n, t in enumerate(ts))
    assert worst <= 4 * degree, worst


@pytest.mark.parametrize("degree", [1, 2, 3, 5, 8, 13, 25])
def test_rational_bezier_derivatives_within_the_bound(degree: int) -> None:
    rng = np.random.default_rng(100 + degree)
    curve = _random_curve(rng, degree, 2, True)
    order = 3
    ts = rng.uniform(0, 1, 10)
    computed = curve.derivatives(ts, order)
    homogeneous = curve.homogeneous_points
    raw = kernels.bezier_derivatives(homogeneous, ts, order)
    scales = kernels.projected_error_scales(raw, kernels.bezier_error_scales(homogeneous, ts, order), computed)
    for m in range(order + 1):
        worst = max(
            _ratio(computed[n, m : m + 1], _bezier_reference(curve, Fraction(t), order)[m : m + 1], scales[n, m : m + 1])
            for n, t in enumerate(ts)
        )
        assert worst <= 4 * (degree + m + 1), (m, worst)


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 7])
def test_bspline_derivatives_within_the_bound(degree: int) -> None:
    rng = np.random.default_rng(200 + degree)
    count = degree + 6
    inner = np.sort(rng.uniform(0, 1, count - degree - 1))
    if degree > 1:
        inner[2] = inner[1]  # a double knot
    knots = np.concatenate([[0.0] * (degree + 1), inner, [1.0] * (degree + 1)])
    curve = BSplineCurve(rng.uniform(-1, 1, (count, 2)), knots, rng.uniform(0.5, 2, count) if degree % 2 else None)
    order = degree + 1
    ts = np.concatenate([rng.uniform(0, 1, 10), inner[:3], [0.0, 1.0]])
    computed = curve.derivatives(ts, order)
    from polarcad.core.kernels import knots as knot_kernels

    spans = knot_kernels.span_indices(*curve._span_table(), ts)
    raw = kernels.spline_derivatives(curve._values(), curve.knots, degree, spans, ts, order)
    scales = kernels.spline_error_scales(curve._values(), curve.knots, degree, spans, ts, order)
    if curve.is_rational:
        scales = kernels.projected_error_scales(raw, scales, computed)
    for n, t in enumerate(ts):
        reference = _spline_reference(curve, Fraction(t), order)
        for m in range(order + 1):
            bound = 4 * (degree + m + 1) if curve.is_rational else 4 * degree
            assert _ratio(computed[n, m : m + 1], reference[m : m + 1], scales[n, m : m + 1]) <= bound, (t, m)


def test_exact_mode_is_exact() -> None:
    curve = BezierCurve([[Fraction(1), Fraction(0)], [Fraction(1), Fraction(1)], [Fraction(0), Fraction(1)]], [2, 1, 1])
    for t in (Fraction(0), Fraction(1, 3), Fraction(5, 4)):
        assert curve.derivatives([t], 4)[0].tolist() == _bezier_reference(curve, t, 4)
    spline = BSplineCurve([[Fraction(k * k)] for k in range(6)], [0, 0, 0, 0, 1, 2, 3, 3, 3, 3], [1, 2, 1, 3, 1, 1])
    spline = spline.to_exact()
    for t in (Fraction(0), Fraction(1), Fraction(5, 2), Fraction(3)):
        assert spline.derivatives([t], 4)[0].tolist() == _spline_reference(spline, t, 4)


def test_shapes_orders_and_zero_orders() -> None:
    curve = BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    assert curve.derivatives([0.1, 0.2, 0.3], 0).shape == (3, 1, 2)
    assert curve.derivatives([], 2).shape == (0, 3, 2)
    high = curve.derivatives([0.3], 6)[0]
    assert high.shape == (7, 2) and (high[3:] == 0).all()
    np.testing.assert_array_equal(curve.derivatives([0.25, 0.75], 0)[:, 0], curve.evaluate([0.25, 0.75]))
    point = BezierCurve([[3.0, 4.0]])
    np.testing.assert_array_equal(point.derivatives([0.5], 2)[0], [[3.0, 4.0], [0.0, 0.0], [0.0, 0.0]])


def test_bspline_right_hand_span_and_domain() -> None:
    spline = BSplineCurve([[0.0], [0.0], [1.0], [0.0], [0.0]], [0, 0, 0, 1, 2, 3, 3, 3])  # C1 quadratic, kinks in C''
    right = spline.derivatives([1.0], 2)[0, 2, 0]
    left_span = spline.derivatives([0.5], 2)[0, 2, 0]
    right_span = spline.derivatives([1.5], 2)[0, 2, 0]
    assert right == right_span != left_span
    assert spline.derivatives([3.0], 2)[0, 2, 0] == spline.derivatives([2.5], 2)[0, 2, 0]  # the last span at the end
    with pytest.raises(InvalidParameterError, match="domain"):
        spline.derivatives([3.5])
    assert spline.derivatives([3.5], 1, extrapolate=True).shape == (1, 2, 1)


@pytest.mark.parametrize("bad", [[np.nan], [np.inf], [[0.5]]])
def test_bad_parameters(bad) -> None:
    with pytest.raises(InvalidParameterError):
        BezierCurve([[0.0], [1.0]]).derivatives(bad)


@pytest.mark.parametrize("order", [-1, 1.5, True, "2"])
def test_bad_orders(order) -> None:
    with pytest.raises(InvalidParameterError, match="order"):
        BezierCurve([[0.0], [1.0]]).derivatives([0.5], order)


@pytest.mark.parametrize("order", [65, 10**9])
def test_orders_past_the_cap_are_refused_before_any_allocation(order) -> None:
    spline = BSplineCurve([[0.0], [1.0], [3.0]], [0, 0, 0, 1, 1, 1], weights=[1, 2, 1])
    for call in (lambda: spline.derivatives([0.5], order), lambda: spline.derivative(order)):
        with pytest.raises(InvalidParameterError, match=rf"order must be at most 64 \(MAX_ORDER\), got {order}"):
            call()
    assert spline.derivatives([0.5], 64).shape == (1, 65, 1)  # the cap itself is allowed


def test_zero_weight_is_named() -> None:
    # weights 1 and 3 give w(t) = 1 + 2t, zero at t = -1/2 (an extrapolated parameter)
    curve = BezierCurve([[Fraction(0)], [Fraction(1)]], [1, 3])
    with pytest.raises(InvalidCurveError, match="weight function is 0 at parameter -1/2"):
        curve.derivatives([Fraction(-1, 2)])


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 6), st.integers(0, 2**32 - 1))
def test_derivatives_of_a_split_piece_scale_by_the_width(degree: int, seed: int) -> None:
    """Property (exact): the piece on [a, b] has derivatives (b - a)^m C^(m)(a + (b - a) s)."""
    rng = np.random.default_rng(seed)
    curve = BezierCurve([[Fraction(int(x), 7) for x in row] for row in rng.integers(-20, 20, (degree + 1, 2))])
    a, b, s = Fraction(int(rng.integers(0, 5)), 8), Fraction(int(rng.integers(5, 9)), 8), Fraction(int(rng.integers(0, 9)), 8)
    piece = curve.segment(a, b).derivatives([s], degree + 1)[0]
    whole = curve.derivatives([a + (b - a) * s], degree + 1)[0]
    assert piece.tolist() == [[x * (b - a) ** m for x in row] for m, row in enumerate(whole.tolist())]


def test_binomial_factor_above_2_53_is_rounded_once() -> None:
    assert kernels.falling_factorial(25, 25) == factorial(25) and comb(25, 3) == 2300


# --------------------------------------------------------------------------- derivative(order): the derivative curve
def test_bezier_derivative_curves_are_the_derivatives_exactly() -> None:
    rng = np.random.default_rng(3)
    for degree in (1, 2, 5):
        for rational in (False, True):
            curve = _random_curve(rng, degree, 2, rational).to_exact()
            for order in range(0, degree + 2):
                derived = curve.derivative(order)
                if rational and 0 < order <= degree:
                    assert derived.is_rational and derived.degree == (order + 1) * degree
                for t in (Fraction(0), Fraction(2, 7), Fraction(1), Fraction(3, 2)):
                    assert derived(t).tolist() == curve.derivatives([t], order)[0, order].tolist(), (degree, order, t)
    assert BezierCurve([[1.0, 2.0]]).derivative().points.tolist() == [[0.0, 0.0]]
    assert BezierCurve([[1.0], [2.0]], [1.0, 2.0]).derivative(2).degree == 3  # (m + 1) d


@pytest.mark.parametrize("degree", [1, 2, 3, 8, 15, 25])
def test_float_derivative_curves_within_their_bounds(degree: int) -> None:
    rng = np.random.default_rng(300 + degree)
    curve = _random_curve(rng, degree, 2, False)
    exact = curve.to_exact()
    for order in (1, 2, 3):
        if order > degree:
            continue
        magnitudes = np.abs(curve.points)
        for _ in range(order):
            magnitudes = magnitudes[1:] + magnitudes[:-1]
        scale = kernels.falling_factorial(degree, order) * magnitudes
        computed, reference = curve.derivative(order).points, exact.derivative(order).points
        assert _ratio(computed, reference.tolist(), scale) <= order + 1
    rational = _random_curve(rng, min(degree, 12), 2, True)
    for order in (1, 2):
        d = rational.degree
        numerator, weights = kernels.rational_derivative(rational.homogeneous_points, order)
        exact_numerator, exact_weights = kernels.rational_derivative(rational.to_exact().homogeneous_points, order)
        scale_n, scale_w = kernels.rational_derivative(rational.homogeneous_points, order, absolute=True)
        bound = 4 * (order + 1) * (d + 1)
        assert _ratio(numerator, exact_numerator.tolist(), scale_n) <= bound
        assert _ratio(weights[:, None], exact_weights[:, None].tolist(), scale_w[:, None]) <= bound


def test_the_derivative_bound_check_can_fail() -> None:
    curve = BezierCurve([[0.1], [0.7], [0.3]])
    wrong = np.array(curve.derivative().points) * (1 + 2**-40)
    scale = 2 * (np.abs(curve.points[1:]) + np.abs(curve.points[:-1]))
    assert _ratio(wrong, curve.to_exact().derivative().points.tolist(), scale) > 2


def test_bspline_derivative_curve() -> None:
    knots = [0, 0, 0, 0, 1, 2, Fraction(5, 2), 3, 3, 3, 3]
    spline = BSplineCurve([[Fraction(k * k % 7), Fraction(k)] for k in range(7)], knots)
    for order in (1, 2):
        derived = spline.derivative(order)
        assert derived.domain == spline.domain and derived.degree == 3 - order
        for t in (Fraction(0), Fraction(1, 2), Fraction(1), Fraction(2), Fraction(11, 4), Fraction(3)):
            assert derived(t).tolist() == spline.derivatives([t], order)[0, order].tolist(), (order, t)
    with pytest.raises(UnsupportedOperationError, match="order 3 jumps at the knot 1 "):
        spline.derivative(3)  # a cubic with simple knots is C2, not C3
    double = BSplineCurve(spline.points, [0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 3])
    assert double.derivative().knots.tolist() == [0, 0, 0, 1, 2, 2, 3, 3, 3]
    with pytest.raises(UnsupportedOperationError, match="order 2 jumps at the knot 2 "):
        double.derivative(2)  # C1 at the double knot


def test_bspline_derivative_merges_a_smooth_c0_knot_and_refuses_a_corner() -> None:
    curve = BezierCurve([[Fraction(0), Fraction(0)], [Fraction(1), Fraction(3)], [Fraction(3), Fraction(1)], [Fraction(4), Fraction(2)]])
    left, right = curve.split(Fraction(1, 3))
    spline = BSplineCurve.from_bezier_pieces([left, right], [0, Fraction(1, 3), 1])  # knot 1/3 of multiplicity 3 = d
    derived = spline.derivative()
    assert derived.degree == 2 and derived.knots.tolist().count(Fraction(1, 3)) == 2
    assert derived(Fraction(1, 5)).tolist() == curve.derivative()(Fraction(1, 5)).tolist()
    float_left, float_right = curve.to_float().split(0.3)
    float_spline = BSplineCurve.from_bezier_pieces([float_left, float_right], [0.0, 0.3, 1.0])
    assert float_spline.derivative().degree == 2  # the rounding of the stored points is not a corner
    corner = BSplineCurve([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], [0, 0, 1, 2, 2])
    with pytest.raises(UnsupportedOperationError, match="jumps at the knot 1.0"):
        corner.derivative()
    line = BSplineCurve([[0.0], [1.0], [2.0]], [0, 0, 1, 2, 2])  # degree 1, constant derivative
    assert line.derivative().points.tolist() == [[1.0], [1.0]] and line.derivative().degree == 1
    assert line.derivative(2).points.tolist() == [[0.0], [0.0]]


def test_rational_bspline_derivative_curve() -> None:
    weights = [1, Fraction(1, 2), 1, Fraction(1, 2), 1]
    points = [[Fraction(x), Fraction(y)] for x, y in [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0)]]
    spline = BSplineCurve(points, [0, 0, 0, 1, 2, 3, 3, 3], weights)
    derived = spline.derivative()
    assert derived.is_rational and derived.degree == 4
    for t in (Fraction(0), Fraction(1, 2), Fraction(1), Fraction(9, 4), Fraction(3)):
        assert derived(t).tolist() == spline.derivatives([t])[0, 1].tolist(), t
    with pytest.raises(UnsupportedOperationError, match="order 2 jumps at the knot 1 "):
        spline.derivative(2)  # a quadratic with simple knots is C1
    floats = spline.to_float()
    derived = floats.derivative()
    ts = np.linspace(0, 3, 31)
    expected = floats.derivatives(ts)[:, 1]
    scale = np.abs(expected).max()
    assert np.abs(derived.evaluate(ts) - expected).max() <= 64 * 2 * 2 * EPS * scale
    corner = BSplineCurve([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]], [0, 0, 1, 2, 2], [1.0, 2.0, 1.0])
    with pytest.raises(UnsupportedOperationError, match="jumps at the knot 1.0"):
        corner.derivative()


# --------------------------------------------------------------------------- tangent, normal, binormal, curvature, torsion
def _bound_norms(curve: BezierCurve, ts: np.ndarray, order: int) -> np.ndarray:
    """E_m per parameter: the Euclidean norm of the componentwise bound of derivatives() (polynomial Bezier)."""
    scales = kernels.bezier_error_scales(curve.points, ts, order)
    return 4 * curve.degree * EPS * np.sqrt((scales**2).sum(axis=2))


def test_parabola_curvature_closed_form() -> None:
    """y = a x^2 as (t, a t^2) on [-2, 2]: kappa = 2a / (1 + 4 a^2 t^2)^(3/2), within the documented first-order bound."""
    a = 0.75
    curve = BezierCurve([[-2.0, 4 * a], [0.0, -4 * a], [2.0, 4 * a]])  # C(s) = (4s - 2, a (4s - 2)^2)
    s = np.linspace(0, 1, 101)
    x = 4 * s - 2
    exact = 2 * a / (1 + 4 * a * a * x * x) ** 1.5
    kappa = curve.curvature(s)
    table = curve.derivatives(s, 2)
    speed = np.linalg.norm(table[:, 1], axis=1)
    errors = _bound_norms(curve, s, 2)
    bound = errors[:, 2] / speed**2 + 3 * kappa * errors[:, 1] / speed + 8 * EPS * kappa + 4 * EPS * exact  # + closed form's rounding
    assert (np.abs(kappa - exact) <= bound).all()
    exact_curve = curve.to_exact()
    for t in (Fraction(0), Fraction(1, 3), Fraction(1)):
        x = 4 * t - 2
        reference = 2 * Fraction(a) / 1  # kappa^2 exactly, rounded once, one sqrt: 1.5 eps relative
        squared = reference**2 / (1 + 4 * Fraction(a) ** 2 * x * x) ** 3
        value = exact_curve.curvature([t])[0]
        assert abs(Fraction(value) ** 2 - squared) <= 4 * EPS * squared


@pytest.mark.parametrize("radius", [1.0, 2.5, 1e-3, 1e4])
def test_circle_arc_curvature_normal_torsion(radius: float) -> None:
    arc = BezierCurve([[radius, 0.0, 0.0], [radius, radius, 0.0], [0.0, radius, 0.0]], weights=[1.0, 2**-0.5, 1.0])
    ts = np.linspace(0, 1, 33)
    kappa = arc.curvature(ts)
    assert np.abs(kappa * radius - 1).max() <= 64 * EPS  # first-order bound of the rational quarter circle, measured < 8
    points = arc.evaluate(ts)
    normal = arc.normal(ts)
    np.testing.assert_allclose(normal, -points / radius, rtol=0, atol=64 * EPS)
    assert (arc.torsion(ts) == 0).all()  # a curve in the plane z = 0: the triple product is exactly 0
    np.testing.assert_array_equal(arc.binormal(ts), np.broadcast_to([0.0, 0.0, 1.0], (33, 3)))


def test_twisted_cubic_torsion_and_curvature_exact_and_float() -> None:
    """(t, t^2, t^3): tau = 3 / (9 t^4 + 9 t^2 + 1), kappa = 2 sqrt(9 t^4 + 9 t^2 + 1) / (1 + 4 t^2 + 9 t^4)^(3/2)."""
    zero, one = Fraction(0), Fraction(1)
    cubic = BezierCurve.from_power([[zero] * 3, [one, zero, zero], [zero, one, zero], [zero, zero, one]])
    ts = [Fraction(k, 8) for k in range(-8, 9)]
    for t, tau in zip(ts, cubic.torsion(ts), strict=True):
        exact = Fraction(3) / (9 * t**4 + 9 * t**2 + 1)
        assert abs(Fraction(tau) - exact) <= EPS / 2 * exact  # exact, rounded once
    for t, kappa in zip(ts, cubic.curvature(ts), strict=True):
        squared = 4 * (9 * t**4 + 9 * t**2 + 1) / (1 + 4 * t**2 + 9 * t**4) ** 3
        assert abs(Fraction(kappa) ** 2 - squared) <= 4 * EPS * squared
    floats = cubic.to_float()
    float_ts = np.array([float(t) for t in ts])
    tau = floats.torsion(float_ts)
    exact = np.array([float(Fraction(3) / (9 * t**4 + 9 * t**2 + 1)) for t in ts])
    assert (np.abs(tau - exact) <= 64 * EPS * exact).all()


def test_tangent_limits_and_degenerate_cases() -> None:
    half = Fraction(1, 2)  # the semicubical cusp ((t - 1/2)^2, (t - 1/2)^3): C'(1/2) = 0, C''(1/2) = (2, 0)
    cusp = BezierCurve.from_power([[half**2, -(half**3)], [-1, 3 * half**2], [Fraction(1), -3 * half], [Fraction(0), Fraction(1)]])
    np.testing.assert_array_equal(cusp.tangent([half, Fraction(1)]), [[1.0, 0.0], [0.8, 0.6]])  # C'(1) = (1, 3/4)
    pinched = BezierCurve([[0.0, 0.0], [0.0, 0.0], [3.0, 4.0]])
    np.testing.assert_array_equal(pinched.tangent([0.0]), [[0.6, 0.8]])  # the limit tangent, from C''
    with pytest.raises(DegenerateCurveError, match="curvature is undefined: the first derivative is 0 at parameter 0.0"):
        pinched.curvature([0.5, 0.0])
    with pytest.raises(DegenerateCurveError, match="every derivative of the curve is 0"):
        BezierCurve([[1.0, 2.0], [1.0, 2.0]]).tangent([0.3])
    line = BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]])
    assert (line.curvature([0.1, 0.9]) == 0).all()
    with pytest.raises(DegenerateCurveError, match="normal is undefined"):
        line.normal([0.5])
    with pytest.raises(DegenerateCurveError, match="binormal is undefined"):
        line.binormal([0.5])
    with pytest.raises(DegenerateCurveError, match="torsion is undefined"):
        line.torsion([0.5])
    planar = BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    with pytest.raises(UnsupportedOperationError, match="binormal needs a 3D curve, got dim = 2"):
        planar.binormal([0.5])
    with pytest.raises(UnsupportedOperationError, match="torsion needs a 3D curve"):
        planar.torsion([0.5])
    np.testing.assert_array_equal(planar.normal([0.5]), [[0.0, -1.0]])  # turns right: the principal normal
    assert BezierCurve([[0.0], [1.0], [3.0]]).curvature([0.5]).tolist() == [0.0]  # 1D


def test_bspline_geometry_and_domain() -> None:
    spline = BSplineCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], [0, 0, 0, 1, 2, 2, 2])
    pieces = bezier_spans(spline)
    np.testing.assert_array_equal(spline.tangent([0.5]), pieces[0].piece.tangent([0.5]))
    assert abs(spline.curvature([1.5])[0] - pieces[1].piece.curvature([0.5])[0]) <= 8 * EPS * spline.curvature([1.5])[0]
    with pytest.raises(InvalidParameterError, match="domain"):
        spline.curvature([2.5])


finite = st.floats(-4, 4, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(st.integers(2, 6), st.integers(0, 2**32 - 1), st.floats(0, 6.28), finite, finite, finite)
def test_frenet_properties_and_curvature_invariance(degree: int, seed: int, angle: float, dx: float, dy: float, dz: float) -> None:
    rng = np.random.default_rng(seed)
    points = rng.uniform(-1, 1, (degree + 1, 3))
    curve = BezierCurve(points)
    ts = rng.uniform(0.05, 0.95, 8)
    speed = np.linalg.norm(curve.derivatives(ts, 1)[:, 1], axis=1)
    if speed.min() < 1e-3 or curve.curvature(ts).min() < 1e-3:
        return  # near-degenerate frames amplify rounding; the properties are about regular points
    tangent, normal, binormal = curve.tangent(ts), curve.normal(ts), curve.binormal(ts)
    assert np.abs(np.linalg.norm(tangent, axis=1) - 1).max() <= 4 * EPS
    assert np.abs(np.einsum("nc,nc->n", tangent, normal)).max() <= 1e3 * EPS
    np.testing.assert_allclose(binormal, np.cross(tangent, normal), rtol=0, atol=1e3 * EPS)
    c, s = np.cos(angle), np.sin(angle)
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    moved = BezierCurve(points @ rotation.T + [dx, dy, dz])
    np.testing.assert_allclose(moved.curvature(ts), curve.curvature(ts), rtol=1e4 * EPS)
    np.testing.assert_allclose(moved.torsion(ts), curve.torsion(ts), rtol=1e5 * EPS, atol=1e5 * EPS)
    spline = curve.reparametrize(-3.0, 5.0)  # a different speed, the same geometry
    np.testing.assert_allclose(spline.curvature(-3.0 + 8.0 * ts), curve.curvature(ts), rtol=1e4 * EPS)


# --------------------------------------------------------------------------- reparametrize
def test_reparametrize_bezier_and_bspline() -> None:
    curve = BezierCurve([[Fraction(0)], [Fraction(1)], [Fraction(4)]], [1, 2, 1])
    spline = curve.reparametrize(Fraction(2), Fraction(7, 2))
    assert spline.domain == (2, Fraction(7, 2)) and spline.points.tolist() == curve.points.tolist()
    for t in (Fraction(0), Fraction(1, 3), Fraction(1)):
        assert spline(2 + Fraction(3, 2) * t).tolist() == curve(t).tolist()
    backwards = curve.reparametrize(Fraction(1), Fraction(-1))
    assert backwards.domain == (-1, 1)
    for t in (Fraction(0), Fraction(1, 3), Fraction(1)):
        assert backwards(1 - 2 * t).tolist() == curve(t).tolist()
    knotted = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0.0, 0.0, 0.0, 0.3, 1.0, 1.0, 1.0])
    moved = knotted.reparametrize(10, 20)
    assert moved.knots.tolist() == [10.0, 10.0, 10.0, 13.0, 20.0, 20.0, 20.0]
    np.testing.assert_array_equal(moved.points, knotted.points)
    unclamped = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    assert unclamped.reparametrize(0, 1).domain == (0.0, 1.0)
    assert knotted.reparametrize(0, 1) is knotted
    assert BezierCurve([[2.0]]).reparametrize(0, 1).degree == 1
    with pytest.raises(InvalidParameterError, match="a != b"):
        knotted.reparametrize(1, 1)
    with pytest.raises(InvalidParameterError):
        knotted.reparametrize(0, np.inf)


# --------------------------------------------------------------------------- peer cases, ported as data
# dhermes/bezier tests/unit/test__py_curve_helpers.py (Test_evaluate_hodograph, Test_get_curvature): exact equality.
BEZIER_HODOGRAPHS = [
    ([[0.0, 0.0], [1.0, 1.0]], [0.25, 0.75], lambda s: (1.0, 1.0)),
    ([[0.0, 0.0], [0.5, 1.0], [1.25, 0.25]], [0.0, 0.25, 0.5, 0.625, 0.875], lambda s: ((2.0 + s) / 2.0, (4.0 - 7.0 * s) / 2.0)),
    (
        [[0.0, 0.0], [0.25, 1.0], [0.75, 0.5], [1.25, 1.0]],
        [0.125, 0.5, 0.75, 1.0, 1.125],
        lambda s: (3.0 * (1.0 + 2.0 * s - s * s) / 4.0, 3.0 * (5.0 * s * s - 6.0 * s + 2.0) / 2.0),
    ),
]
BEZIER_CURVATURES = [  # bezier returns the signed curvature; polarcad's is |kappa| (convention)
    ([[0.0, 0.0], [1.0, 1.0]], 0.5, 0.0),
    ([[0.0, 0.0], [0.5, 0.5], [1.0, 1.0]], 0.25, 0.0),
    ([[0.0, 0.0], [0.5, 1.0], [1.0, 0.0]], 0.5, 4.0),
]


@pytest.mark.parametrize(("nodes", "ss", "expected"), BEZIER_HODOGRAPHS)
def test_dhermes_bezier_evaluate_hodograph_cases(nodes, ss, expected) -> None:
    derivatives = BezierCurve(nodes).derivatives(ss, 1)[:, 1]
    for s, row in zip(ss, derivatives, strict=True):
        assert tuple(row.tolist()) == expected(s)


@pytest.mark.parametrize(("nodes", "s", "expected"), BEZIER_CURVATURES)
def test_dhermes_bezier_get_curvature_cases(nodes, s, expected) -> None:
    assert BezierCurve(nodes).curvature([s]).tolist() == [expected]


# geomdl tests/test_curve.py (test_nurbs_curve2d_deriv), GEOMDL_DELTA = 0.001 per component.
GEOMDL_NURBS = (
    [[5.0, 5.0], [10.0, 10.0], [20.0, 15.0], [35.0, 15.0], [45.0, 10.0], [50.0, 5.0]],
    [0.0, 0.0, 0.0, 0.0, 0.33, 0.66, 1.0, 1.0, 1.0, 1.0],
    [0.5, 1.0, 0.75, 1.0, 0.25, 1.0],
)
GEOMDL_NURBS_DERIVATIVES = [
    (0.0, 1, ((5.0, 5.0), (90.9090, 90.9090))),
    (0.2, 2, ((13.8181, 11.5103), (40.0602, 17.3878), (104.4062, -29.3672))),
    (0.5, 3, ((28.1775, 14.7858), (39.7272, 2.2562), (-116.9254, -49.7367), (125.5276, 196.8865))),
    (0.95, 1, ((48.7837, 6.0022), (39.5178, -29.9962))),
]


@pytest.mark.parametrize(("u", "order", "expected"), GEOMDL_NURBS_DERIVATIVES)
def test_geomdl_nurbs_derivative_cases(u: float, order: int, expected) -> None:
    curve = BSplineCurve(*GEOMDL_NURBS)
    computed = curve.derivatives([u], order)[0]
    assert np.abs(computed - np.array(expected)).max() < 0.001


def test_geomdl_frenet_angle_cases() -> None:
    """geomdl tests/test_curve.py (test_bspline_curve3d_{tn,tb,nb}_vector): 90 degrees between T, N, B at u = 0.5."""
    points = [[5.0, 5.0, 1.0], [10.0, 10.0, 1.0], [20.0, 15.0, 1.0], [35.0, 15.0, 1.0], [45.0, 10.0, 1.0], [50.0, 5.0, 1.0]]
    curve = BSplineCurve(points, [0.0, 0.0, 0.0, 0.0, 0.33, 0.66, 1.0, 1.0, 1.0, 1.0])
    t, n, b = curve.tangent([0.5])[0], curve.normal([0.5])[0], curve.binormal([0.5])[0]
    for u, v in ((t, n), (t, b), (n, b)):
        assert float(np.degrees(np.arccos(np.dot(u, v)))) == 90.0  # geomdl asserts equality


def test_bspline_derivatives_across_chunks_are_the_rows_computed_alone() -> None:
    rng = np.random.default_rng(21)
    knots = np.concatenate([[0.0] * 4, np.sort(rng.uniform(0, 1, 40)), [1.0] * 4])
    spline = BSplineCurve(rng.normal(size=(len(knots) - 4, 3)), knots)
    ts = rng.uniform(0, 1, 10001)
    table = spline.derivatives(ts, 2)
    for row in (0, 4095, 4096, 8192, 10000):
        np.testing.assert_array_equal(table[row], spline.derivatives(ts[row : row + 1], 2)[0])


@pytest.mark.parametrize("scale", [2.0**700, 2.0**-700, 2.0**160])
def test_curvature_of_huge_and_tiny_curves(scale: float) -> None:
    """Scaling by a power of 2 is exact, so kappa scales by exactly 1 / scale up to the rounding of the formula."""
    rng = np.random.default_rng(4)
    points = rng.uniform(-1, 1, (4, 3))
    ts = rng.uniform(0, 1, 20)
    reference = BezierCurve(points).curvature(ts)
    scaled = BezierCurve(points * scale).curvature(ts) * scale
    assert np.isfinite(scaled).all()
    assert (np.abs(scaled - reference) <= 8 * EPS * reference).all()


def test_float_bspline_derivative_curve_within_its_bound() -> None:
    """Each Q_i = d (P_(i+1) - P_i) / width_i within 2 eps S_i, S_i = d (|P_i| + |P_(i+1)|) / width_i (one order)."""
    rng = np.random.default_rng(17)
    degree, count = 3, 12
    knots = np.concatenate([[0.0] * 4, np.sort(rng.uniform(0, 1, count - 4)), [1.0] * 4])
    spline = BSplineCurve(rng.uniform(-1, 1, (count, 2)), knots)
    computed = spline.derivative().points
    exact = spline.to_exact().derivative().points
    widths = knots[degree + 1 : degree + count] - knots[1:count]
    magnitudes = np.abs(spline.points)
    scale = degree * (magnitudes[1:] + magnitudes[:-1]) / widths[:, None]
    assert _ratio(computed, exact.tolist(), scale) <= 2


def test_tangent_within_its_bound() -> None:
    """|T - C'/|C'|| <= E_1 / |C'| + 3 eps per component (first order), the reference rounded once more (+ 2 eps)."""
    rng = np.random.default_rng(18)
    for degree in (2, 5, 13):
        curve = _random_curve(rng, degree, 3, False)
        ts = rng.uniform(0, 1, 30)
        tangent = curve.tangent(ts)
        exact = curve.to_exact().derivatives([Fraction(t) for t in ts], 1)[:, 1]
        lengths = np.sqrt([float(sum(x * x for x in row)) for row in exact])
        reference = np.array([[float(x) for x in row] for row in exact]) / lengths[:, None]
        errors = _bound_norms(curve, ts, 1)[:, 1]
        assert (np.abs(tangent - reference) <= (errors / lengths + 5 * EPS)[:, None]).all()


def test_reparametrized_knots_within_their_bound() -> None:
    rng = np.random.default_rng(19)
    knots = np.concatenate([[0.0] * 3, np.sort(rng.uniform(0, 1, 30)), [1.0] * 3])
    spline = BSplineCurve(rng.uniform(-1, 1, (len(knots) - 3, 2)), knots)
    a, b = 0.1, 7.3
    moved = spline.reparametrize(a, b)
    exact = [Fraction(a) + Fraction(k) * (Fraction(b) - Fraction(a)) for k in knots]  # domain [0, 1]
    bound = 2 * EPS * (abs(a) + abs(b - a))
    assert max(abs(Fraction(float(k)) - e) for k, e in zip(moved.knots, exact, strict=True)) <= bound
    np.testing.assert_array_equal(moved.points, spline.points)


def _norm(vector) -> float:
    return float(np.sqrt(float(sum(x * x for x in vector))))


def test_torsion_within_its_first_order_bound() -> None:
    rng = np.random.default_rng(23)
    for degree in (3, 6, 12):
        curve = _random_curve(rng, degree, 3, False)
        ts = rng.uniform(0, 1, 25)
        tau = curve.torsion(ts)
        exact_table = curve.to_exact().derivatives([Fraction(t) for t in ts], 3)
        errors = _bound_norms(curve, ts, 3)
        for n in range(ts.shape[0]):
            a, b, c = (exact_table[n, m] for m in (1, 2, 3))
            cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
            squares = sum(x * x for x in cross)
            exact = sum(x * y for x, y in zip(cross, c, strict=True)) / squares
            e1, e2, e3 = errors[n, 1], errors[n, 2], errors[n, 3]
            axb = float(np.sqrt(float(squares)))
            bound = (e3 * axb + 2 * (_norm(a) * e2 + _norm(b) * e1) * (_norm(c) + 2 * abs(float(exact)) * axb)) / axb**2
            assert abs(Fraction(float(tau[n])) - exact) <= Fraction(bound + 8 * EPS * abs(float(exact)))
