"""The Bernstein root finder and the exact Bernstein products (polarcad.core.kernels.roots)."""

from __future__ import annotations

import time
from fractions import Fraction
from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from polarcad.core.kernels.roots import (
    EPS,
    bernstein_product,
    bernstein_roots,
    bernstein_roots_batch,
    quotient_derivative_numerator,
)


def value(coefficients, t):
    """p(t) = sum c_i C(n, i) (1 - t)^(n-i) t^i, exactly for Fractions (an independent formula, not de Casteljau)."""
    n = len(coefficients) - 1
    return sum(c * comb(n, i) * (1 - t) ** (n - i) * t**i for i, c in enumerate(coefficients))


def derivative_value(coefficients, t):
    n = len(coefficients) - 1
    return sum(n * (coefficients[i + 1] - coefficients[i]) * comb(n - 1, i) * (1 - t) ** (n - 1 - i) * t**i for i in range(n))


def from_roots(roots, exact=True):
    """Bernstein coefficients of prod (t - r)."""
    coefficients = np.array([Fraction(1)], dtype=object)
    for r in roots:
        factor = np.array([-Fraction(r), 1 - Fraction(r)], dtype=object)
        coefficients = bernstein_product(coefficients, factor)
    return coefficients if exact else coefficients.astype(np.float64)


fractions = st.fractions(min_value=-4, max_value=4, max_denominator=50)


@given(st.lists(fractions, min_size=1, max_size=6), st.lists(fractions, min_size=1, max_size=6), st.fractions(0, 1, max_denominator=97))
@settings(max_examples=60, deadline=None)
def test_product_is_the_product_exactly(a, b, t):
    a, b = np.array(a, dtype=object), np.array(b, dtype=object)
    assert value(list(bernstein_product(a, b)), t) == value(list(a), t) * value(list(b), t)


@given(st.integers(1, 5).flatmap(lambda d: st.tuples(st.lists(fractions, min_size=d + 1, max_size=d + 1),
                                                     st.lists(st.fractions(1, 4, max_denominator=20), min_size=d + 1, max_size=d + 1))),
       st.fractions(0, 1, max_denominator=97))
@settings(max_examples=60, deadline=None)
def test_quotient_derivative_numerator_is_a_prime_w_minus_a_w_prime(pair, t):
    a, w = pair
    numerator = quotient_derivative_numerator(np.array(a, dtype=object), np.array(w, dtype=object))
    assert numerator.shape == (2 * len(a) - 3,)
    expected = derivative_value(a, t) * value(w, t) - value(a, t) * derivative_value(w, t)
    assert value(list(numerator), t) == expected


def test_quotient_derivative_numerator_absolute_bounds_the_float_error():
    rng = np.random.default_rng(3)
    for _ in range(50):
        a, w = rng.normal(size=6), rng.uniform(0.5, 2, 6)
        computed = quotient_derivative_numerator(a, w)
        exact_a, exact_w = (np.array([Fraction(x) for x in values], dtype=object) for values in (a, w))
        exact = quotient_derivative_numerator(exact_a, exact_w)
        scale = quotient_derivative_numerator(a, w, absolute=True)
        for k in range(computed.shape[0]):
            assert abs(Fraction(computed[k]) - exact[k]) <= (2 * 5 + 3) * Fraction(EPS) * Fraction(scale[k])


def test_known_simple_roots_float_residual_and_enclosure():
    roots = [Fraction(k, 10) for k in range(1, 10)]
    exact = from_roots(roots)
    found = bernstein_roots(exact.astype(np.float64))
    assert found.ts.shape == (9,) and not found.multiple.any()
    scale = max(abs(c) for c in exact)
    for t, lower, upper, r in zip(found.ts, found.lower, found.upper, roots, strict=True):
        assert lower <= t <= upper
        assert Fraction(lower) <= r <= Fraction(upper)  # the coefficients' rounding moves roots by far less than the enclosure
        # backward error: the exact polynomial at the computed t is within the evaluation bound
        residual = abs(value(list(exact), Fraction(t)))
        slope = abs(derivative_value(list(exact), Fraction(t)))
        assert residual <= 8 * 11 * Fraction(EPS) * scale + slope * 2 * Fraction(float(np.spacing(t)))


def test_exact_roots_at_split_points_and_ends_are_exact():
    found = bernstein_roots(from_roots([Fraction(0), Fraction(1, 4), Fraction(1, 2), Fraction(1)]))
    assert list(found.ts) == [0, Fraction(1, 4), Fraction(1, 2), 1]
    assert list(found.lower) == list(found.ts) == list(found.upper)


def test_exact_irrational_root_enclosed_to_max_depth():
    found = bernstein_roots(np.array([Fraction(-2), Fraction(-2), Fraction(2)], dtype=object))  # 4 t^2 - 2 on its own basis
    # p(t) = -2 (1-t)^2 - 4 t (1-t) + 2 t^2 = 4 t^2 - 2: root 1/sqrt(2)
    assert found.ts.shape == (1,)
    lower, upper = found.lower[0], found.upper[0]
    assert lower ** 2 * 2 <= 1 <= upper**2 * 2 and upper - lower <= Fraction(1, 2**52)


def test_double_roots_are_flagged():
    for exact in (True, False):
        found = bernstein_roots(from_roots([Fraction(1, 3), Fraction(1, 3), Fraction(4, 5)], exact))
        assert found.multiple.tolist() == [True, False]
        assert found.lower[0] <= Fraction(1, 3) <= found.upper[0] if exact else found.lower[0] <= 1 / 3 <= found.upper[0]
        # float: the band of a double root is about sqrt(2 band / |p''|), band ~ (depth + 1) n eps max |c| ~ 1e-14, |p''| ~ 0.9
        assert found.upper[0] - found.lower[0] <= (Fraction(1, 2**20) if exact else 4 * (2 * 1e-14 / 0.9) ** 0.5)


def test_tangential_double_root_at_a_dyadic_point_is_exact():
    found = bernstein_roots(from_roots([Fraction(1, 2), Fraction(1, 2)]))
    assert list(found.ts) == [Fraction(1, 2)]


def test_identically_zero_and_constants():
    for zero in (np.zeros(4), np.array([Fraction(0)] * 3, dtype=object)):
        found = bernstein_roots(zero)
        assert found.identically_zero and found.ts.size == 0
    assert bernstein_roots(np.array([2.0])).ts.size == 0
    assert bernstein_roots(np.array([1.0, 2.0, 1.0])).ts.size == 0


def test_noise_makes_a_near_touch_a_root():
    touching = np.array([1.0, -1.0 + 1e-12, 1.0])  # p(1/2) = 1e-12 / 2: a near touch
    assert bernstein_roots(touching).ts.size == 0
    found = bernstein_roots(touching, noise=1e-9)
    assert found.ts.size == 1 and found.multiple[0] and found.lower[0] <= 0.5 <= found.upper[0]


def test_work_is_bounded_on_noise_like_input():
    rng = np.random.default_rng(5)
    start = time.perf_counter()
    for _ in range(5):
        coefficients = rng.normal(size=31) * 1e-300
        found = bernstein_roots(coefficients, noise=1e-300)
        assert found.ts.size <= 31 or found.multiple.any()
    assert time.perf_counter() - start < 20


def test_batch_equals_single():
    rng = np.random.default_rng(7)
    rows = rng.normal(size=(40, 6))
    batch = bernstein_roots_batch(rows)
    for k in range(40):
        single = bernstein_roots(rows[k])
        assert batch.ts[batch.owner == k].tolist() == single.ts.tolist()


@given(st.lists(st.fractions(0, 1, max_denominator=1000), min_size=1, max_size=6, unique=True))
@settings(max_examples=60, deadline=None)
def test_every_root_found_float_and_exact(roots):
    roots = sorted(roots)
    if any(b - a < Fraction(1, 500) for a, b in zip(roots, roots[1:], strict=False)):
        return
    exact = from_roots(roots)
    found = bernstein_roots(exact)
    assert len(found.ts) == len(roots)
    for lower, upper, r in zip(found.lower, found.upper, roots, strict=True):
        assert lower <= r <= upper
    floats = bernstein_roots(exact.astype(np.float64))
    assert len(floats.ts) == len(roots)
    for t, r in zip(floats.ts, roots, strict=True):
        slope = abs(derivative_value(list(exact), r))
        assert abs(Fraction(t) - r) * slope <= 64 * len(roots) * Fraction(EPS) * max(abs(c) for c in exact) + slope * Fraction(2**-50)


@pytest.mark.parametrize("n", [1, 2, 5, 12])
def test_roots_in_the_open_interval_outside_ignored(n):
    rng = np.random.default_rng(n)
    outside = list(rng.uniform(1.5, 3.0, n))
    assert bernstein_roots(from_roots([Fraction(x) for x in outside], exact=False)).ts.size == 0


@pytest.mark.parametrize("seed", range(6))
def test_the_python_float_search_equals_the_vectorised_one_bit_for_bit(seed, monkeypatch):
    from polarcad.core.kernels import roots

    rng = np.random.default_rng(seed)
    cases = [from_roots([Fraction(1, 3)] * 2 + [Fraction(4, 5)], False), from_roots([Fraction(k, 10) for k in range(1, 10)], False),
             np.array([1.0, -1.0 + 1e-12, 1.0]), np.zeros(4), np.array([0.0, 1.0, -1.0, 0.0])]
    for trial in range(40):
        rows = rng.normal(size=(int(rng.integers(1, 7)), int(rng.integers(1, 10))))
        assert rows.size <= roots.SMALL
        if trial % 3 == 0:
            rows[:, 0] = 0.0
        cases.append(np.round(rows, 1) if trial % 5 == 0 else rows)
    for case in cases:
        rows = case if case.ndim == 2 else case[None]
        for noise in (0.0, 1e-12, 1e-3):
            small = bernstein_roots_batch(rows, noise)
            with monkeypatch.context() as patch:
                patch.setattr(roots, "SMALL", 0)
                vectorised = bernstein_roots_batch(rows, noise)
            assert all(np.array_equal(a, b) for a, b in zip(small, vectorised, strict=True))
