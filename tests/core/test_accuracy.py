"""The numerical promise of the core, against exact Fraction references.

For every control point of ``segment(a, b)``: |computed - exact| <= 4 d eps S_i,
S_i the running-error scale (tests/reference.py), on random curves of degree
1..25, 2D and 3D, polynomial and rational, and on intervals inside [0, 1],
reversed, extrapolated and tiny.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import polarcad
from tests import reference

INTERVAL_KINDS = ["inside", "reversed", "extrapolated", "tiny"]


def _interval(rng: np.random.Generator, kind: str) -> tuple[float, float]:
    if kind == "inside":
        a, b = sorted(rng.uniform(0, 1, 2))
    elif kind == "reversed":
        b, a = sorted(rng.uniform(0, 1, 2))
    elif kind == "extrapolated":
        a, b = rng.uniform(-1.5, 0.0), rng.uniform(1.0, 2.5)
    else:
        a = rng.uniform(0, 1)
        b = a + rng.uniform(1e-12, 1e-9)
    return float(a), float(b)


def _random_curve(rng: np.random.Generator, degree: int, dim: int, rational: bool) -> polarcad.BezierCurve:
    points = rng.uniform(-1, 1, (degree + 1, dim)) * 10.0 ** rng.integers(-3, 4)
    weights = rng.uniform(0.5, 2.0, degree + 1) if rational else None
    return polarcad.BezierCurve(points, weights)


def _worst_polynomial(curve: polarcad.BezierCurve, a: float, b: float, computed: np.ndarray) -> Fraction:
    """The largest |error| / (eps S_i) over the piece's control points."""
    points = reference.exact(curve.points)
    exact = reference.segment(points, Fraction(a), Fraction(b))
    scale = reference.scale(points, Fraction(a), Fraction(b))
    return max(
        reference.ulps_of_scale(computed[i, k], exact[i][k], scale[i][k])
        for i in range(curve.degree + 1)
        for k in range(curve.dim)
    )


def check_segment_bound(
    curve: polarcad.BezierCurve, a: float, b: float, pieces: list[tuple[np.ndarray, np.ndarray | None]] | None = None
) -> None:
    """Assert the documented bound of BezierCurve.segment on one interval.

    ``pieces``, a list of (points, weights), checks those (e.g. a row of
    ``curve.segments`` beside ``curve.segment``) against the same exact
    reference instead of ``curve.segment(a, b)``; their weights must have one
    sign.
    """
    d = curve.degree
    if not curve.is_rational:
        for points in [curve.segment(a, b).points] if pieces is None else [points for points, _ in pieces]:
            worst = _worst_polynomial(curve, a, b, points)
            assert worst <= 4 * d, f"degree {d} on [{a!r}, {b!r}]: error {float(worst):.3g} eps S, bound {4 * d}"
        return
    # Rational: the bound holds for the homogeneous points (w_i Q_i, w_i), and
    # the projected points are within 4 (d + 1) eps (S_i + |Q_i| S^w_i) / w_i.
    points = reference.exact(curve.points)
    weights = [Fraction(w) for w in curve.weights]
    homogeneous = reference.homogeneous(points, weights)
    exact = reference.segment(homogeneous, Fraction(a), Fraction(b))
    scale = reference.scale(homogeneous, Fraction(a), Fraction(b))
    exact_weights = [row[-1] for row in exact]
    if not (all(w > 0 for w in exact_weights) or all(w < 0 for w in exact_weights)):
        assert pieces is None, "a batch row needs an interval where the piece's weights have one sign"
        with pytest.raises(polarcad.InvalidCurveError, match="positive weights"):
            curve.segment(a, b)
        return
    if pieces is None:
        single = curve.segment(a, b)
        pieces = [(single.points, single.weights)]
    sign = 1 if exact_weights[0] > 0 else -1
    for piece_points, piece_weights in pieces:
        for i in range(d + 1):
            w_exact = sign * exact_weights[i]
            weight_ulps = reference.ulps_of_scale(piece_weights[i], w_exact, scale[i][-1])
            assert weight_ulps <= 4 * d, f"weight {i}: {float(weight_ulps):.3g} eps S, bound {4 * d}"
            for k in range(curve.dim):
                q_exact = exact[i][k] / exact[i][-1]
                point_scale = (scale[i][k] + abs(q_exact) * scale[i][-1]) / abs(w_exact)
                ulps = reference.ulps_of_scale(piece_points[i, k], q_exact, point_scale)
                assert ulps <= 4 * (d + 1), f"point {i}, coordinate {k}: {float(ulps):.3g} eps S, bound {4 * (d + 1)}"


@pytest.mark.parametrize("rational", [False, True], ids=["polynomial", "rational"])
@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("degree", range(1, 26))
def test_segment_within_the_backward_stability_bound(degree: int, dim: int, rational: bool) -> None:
    rng = np.random.default_rng(1000 * degree + 10 * dim + rational)
    curve = _random_curve(rng, degree, dim, rational)
    for kind in INTERVAL_KINDS:
        check_segment_bound(curve, *_interval(rng, kind))


ANY_INTERVAL = {
    "degree": st.integers(1, 25),
    "seed": st.integers(0, 2**32 - 1),
    "a": st.floats(-3, 3),
    "b": st.floats(-3, 3),
    "rational": st.booleans(),
}
"""Hypothesis arguments: a random curve (degree, seed, rational) and any interval [a, b] of [-3, 3]."""


@settings(max_examples=60)
@given(**ANY_INTERVAL)
def test_segment_bound_on_any_interval(degree: int, seed: int, a: float, b: float, rational: bool) -> None:
    curve = _random_curve(np.random.default_rng(seed), degree, 3, rational)
    check_segment_bound(curve, a, b)


@pytest.mark.parametrize("degree", [1, 7, 25])
def test_batch_segments_and_segment_are_both_within_the_bound(degree: int) -> None:
    """segments() runs the O(d^2) kernel of polarcad.core.batch, segment() the NLI: both keep the bound.

    The rows may differ from segment() in the last bits (different rounding
    paths); each is checked on its own against the exact reference, with the
    same bound as check_segment_bound (weights and projected points for a
    rational curve).
    """
    rng = np.random.default_rng(degree)
    for rational in (False, True):
        curve = _random_curve(rng, degree, 3, rational)
        intervals = np.stack([_interval(rng, kind) for kind in INTERVAL_KINDS * 2])
        if rational:
            intervals = np.clip(intervals, 0, 1)  # stay where the weights are positive
        batch = curve.segments(intervals)
        points = batch.points if rational else batch
        assert points.shape == (len(intervals), degree + 1, 3)
        for row, (a, b) in enumerate(intervals):
            single = curve.segment(a, b)
            rows = (points[row], batch.weights[row] if rational else None)
            check_segment_bound(curve, a, b, [rows, (single.points, single.weights)])


@pytest.mark.parametrize("degree", [1, 5, 25])
def test_evaluate_within_the_bound(degree: int) -> None:
    rng = np.random.default_rng(degree + 7)
    curve = _random_curve(rng, degree, 2, False)
    ts = np.concatenate([rng.uniform(0, 1, 20), rng.uniform(-2, 3, 20)])
    values = curve.evaluate(ts)
    points = reference.exact(curve.points)
    for t, value in zip(ts, values, strict=True):
        exact, scale = reference.value_and_scale(points, Fraction(t))
        for k in range(2):  # evaluate() (the Bernstein basis kernel) and curve(t) (de Casteljau), each
            assert reference.ulps_of_scale(value[k], exact[k], scale[k]) <= 4 * degree
            assert reference.ulps_of_scale(curve(t)[k], exact[k], scale[k]) <= 4 * degree


def _power_basis_segment(curve: polarcad.BezierCurve, a: float, b: float) -> np.ndarray:
    """What OCCT does: convert to power form, substitute u = a + (b - a) s, convert back."""
    coefficients = curve.to_power()
    d = curve.degree
    shifted = np.zeros_like(coefficients)
    line = np.array([a, b - a])
    power = np.array([1.0])
    for k in range(d + 1):
        shifted[: len(power)] += np.outer(power, coefficients[k])
        power = np.convolve(power, line)
    return polarcad.BezierCurve.from_power(shifted).points


def test_the_bound_tells_a_power_basis_route_apart() -> None:
    """The test above can fail: the power-basis route misses the bound at degree 20."""
    rng = np.random.default_rng(20)
    curve = _random_curve(rng, 20, 2, False)
    a, b = 0.23, 0.71
    worst = _worst_polynomial(curve, a, b, _power_basis_segment(curve, a, b))
    assert worst > 1000 * 4 * 20
    assert _worst_polynomial(curve, a, b, curve.segment(a, b).points) <= 4 * 20
