"""Exact references for the tests, written independently of polarcad's NLI.

The control points of curve((1 - s) a + s b) are Q_i = sum_j M_ij P_j, where
row i of M holds the coefficients of x^j in ((1 - a) + a x)^(d - i) ((1 - b) + b x)^i
(the blossom of the Bernstein basis). Computed with Fractions, it is exact.
The running-error scale S_i is the same sum with |1 - a|, |a|, |1 - b|, |b|
and |P_j|, which equals the NLI on |P| with absolute weights.
"""

from __future__ import annotations

from fractions import Fraction
from math import comb

import numpy as np

EPS = Fraction(1, 2**52)


def _multiply(p: list[Fraction], q: list[Fraction]) -> list[Fraction]:
    result = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, x in enumerate(p):
        for j, y in enumerate(q):
            result[i + j] += x * y
    return result


def _powers(p: list[Fraction], k: int) -> list[list[Fraction]]:
    """[p^0, p^1, .., p^k] as coefficient lists."""
    result = [[Fraction(1)]]
    for _ in range(k):
        result.append(_multiply(result[-1], p))
    return result


def segment_matrix(degree: int, a: Fraction, b: Fraction, absolute: bool = False, rows: range | None = None) -> list[list[Fraction]]:
    """M(a, b) with Q = M P; with ``absolute`` the |.| version that gives S = M |P|."""
    left = [1 - a, a]
    right = [1 - b, b]
    if absolute:
        left = [abs(x) for x in left]
        right = [abs(x) for x in right]
    left_powers = _powers(left, degree)
    right_powers = _powers(right, degree)
    return [_multiply(left_powers[degree - i], right_powers[i]) for i in (rows or range(degree + 1))]


def exact(values) -> list[list[Fraction]]:
    """Each float converted exactly to a Fraction."""
    return [[Fraction(x) for x in row] for row in np.asarray(values, dtype=object).tolist()]


def apply(matrix: list[list[Fraction]], points: list[list[Fraction]], absolute: bool = False) -> list[list[Fraction]]:
    """matrix @ points in Fractions (of |points| with ``absolute``)."""
    dim = len(points[0])
    rows = []
    for row in matrix:
        terms = [[m * (abs(p[k]) if absolute else p[k]) for m, p in zip(row, points, strict=True)] for k in range(dim)]
        rows.append([sum(column, Fraction(0)) for column in terms])
    return rows


def homogeneous(points: list[list[Fraction]], weights: list[Fraction]) -> list[list[Fraction]]:
    """(w P, w) exactly."""
    return [[w * x for x in p] + [w] for p, w in zip(points, weights, strict=True)]


def segment(points: list[list[Fraction]], a: Fraction, b: Fraction) -> list[list[Fraction]]:
    """The exact control points of the piece on [a, b]."""
    return apply(segment_matrix(len(points) - 1, a, b), points)


def scale(points: list[list[Fraction]], a: Fraction, b: Fraction) -> list[list[Fraction]]:
    """The exact running-error scale S of the piece on [a, b]."""
    return apply(segment_matrix(len(points) - 1, a, b, absolute=True), points, absolute=True)


def value_and_scale(points: list[list[Fraction]], t: Fraction) -> tuple[list[Fraction], list[Fraction]]:
    """curve(t) = sum_i C(d, i) (1 - t)^(d - i) t^i P_i exactly, and its running-error scale."""
    d = len(points) - 1
    dim = len(points[0])
    basis = [comb(d, i) * (1 - t) ** (d - i) * t**i for i in range(d + 1)]
    value = [sum((c * p[k] for c, p in zip(basis, points, strict=True)), Fraction(0)) for k in range(dim)]
    magnitude = [comb(d, i) * abs(1 - t) ** (d - i) * abs(t) ** i for i in range(d + 1)]
    scale_ = [sum((c * abs(p[k]) for c, p in zip(magnitude, points, strict=True)), Fraction(0)) for k in range(dim)]
    return value, scale_


def ulps_of_scale(computed: float, reference: Fraction, scale_value: Fraction) -> Fraction:
    """|computed - reference| in units of eps * scale (0 when both are 0)."""
    error = abs(Fraction(computed) - reference)
    if error == 0:
        return Fraction(0)
    if scale_value == 0:
        return Fraction(10**30)
    return error / (EPS * scale_value)


def bspline_basis(knots: list[Fraction], degree: int, t: Fraction) -> list[Fraction]:
    """Cox-de Boor basis values N_(i, d)(t) for i = 0 .. n, exactly (right-continuous; the last span closed).

    Outside the domain the first or last span's polynomials extend (t is
    moved into the span for the indicator, the recursion uses t itself).
    """
    n = len(knots) - degree - 2
    domain_start, domain_end = knots[degree], knots[n + 1]
    spans = [k for k in range(degree, n + 1) if knots[k] < knots[k + 1]]
    if t < domain_start:
        span = spans[0]
    elif t >= domain_end:
        span = spans[-1]
    else:
        span = max(k for k in spans if knots[k] <= t)
    basis = [Fraction(1) if i == span else Fraction(0) for i in range(len(knots) - 1)]
    for p in range(1, degree + 1):
        new = []
        for i in range(len(knots) - 1 - p):
            value = Fraction(0)
            if knots[i + p] != knots[i]:
                value += (t - knots[i]) / (knots[i + p] - knots[i]) * basis[i]
            if knots[i + p + 1] != knots[i + 1]:
                value += (knots[i + p + 1] - t) / (knots[i + p + 1] - knots[i + 1]) * basis[i + 1]
            new.append(value)
        basis = new
    return basis


def bspline_value_and_scale(points, knots, degree, t, weights=None):
    """curve(t) exactly by Cox-de Boor, and the scale sum |N_i| |w_i P_i| / |w(t)| (|.| of w(t) too)."""
    basis = bspline_basis(knots, degree, t)
    weights = weights or [Fraction(1)] * len(points)
    dim = len(points[0])
    w = sum((b * wi for b, wi in zip(basis, weights, strict=True)), Fraction(0))
    value = [sum((b * wi * p[k] for b, wi, p in zip(basis, weights, points, strict=True)), Fraction(0)) / w for k in range(dim)]
    scale_w = sum((abs(b) * wi for b, wi in zip(basis, weights, strict=True)), Fraction(0))
    scale = [
        (sum((abs(b) * wi * abs(p[k]) for b, wi, p in zip(basis, weights, points, strict=True)), Fraction(0)) + abs(value[k]) * scale_w)
        / abs(w)
        for k in range(dim)
    ]
    return value, scale
