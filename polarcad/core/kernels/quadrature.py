"""Certified arc length of Bezier pieces: adaptive Gauss-Legendre with an a-priori bound.

The inverse (parameters at lengths) is :mod:`polarcad.core.kernels.arclength`.

The integrand
-------------
A piece (on [0, 1]) with homogeneous points (w_i P_i, w_i) has speed
f(u) = |N(u)| / W(u)^2, where W is the weight polynomial and N = A' W - A W'
(A the homogeneous numerator); a polynomial piece has W = 1 and N = its
hodograph. N and W are formed once per piece in Bernstein form
(:func:`speed_polynomials`: products of Bernstein polynomials,
(f g)_k = sum_(i+j=k) C(p, i) C(q, j) / C(p+q, k) f_i g_j) and every
sub-interval [a, a + h] of a piece carries its own coefficients (bisection by
de Casteljau at 1/2) and a bound on their rounding error. Its length is
h * integral_0^1 f~(v) dv, f~ = |N~| / W~^2 the sub-interval's speed.

The bound (each accepted interval gets the smaller of two)
-----------------------------------------------------------
1. *Gauss-Legendre, m points.* If f~ is analytic in the open Bernstein ellipse
   E_rho of [0, 1] (foci 0 and 1; on it |z| + |1 - z| = K = (rho + 1/rho) / 2)
   with |f~| <= M there, then
   ``|integral - rule| <= (32 / 15) M rho^(2 - 2m) / (rho^2 - 1)`` (m >= 2).
   Proof: on [-1, 1] the Chebyshev coefficients of F(x) = f~((1 + x) / 2) obey
   |a_k| <= 2 M rho^(-k); the m-point rule integrates T_k exactly for k < 2m
   and for odd k; for even k >= 2m >= 4, |I(T_k)| <= 2/15 and
   |rule(T_k)| <= 2 (positive weights summing to 2); summing over even k >= 2m
   gives (64/15) M rho^(2 - 2m) / (rho^2 - 1) on [-1, 1] (Trefethen, SIAM Review
   50 (2008), Thm 4.5, whose n is m - 1), and the map to [0, 1] halves it.
   M: for a Bernstein polynomial p of degree n, |p(z) - c| <= max_k |p_k - c| K^n
   inside E_rho (the Bernstein basis sums to (|z| + |1 - z|)^n). With
   G = N~ . N~ (degree 2n, no conjugate), g0 the mid-range of its coefficients
   and D >= max_k |G_k - g0| (plus the coefficients' rounding bound),
   D K^(2n) < g0 gives Re G > 0 on E_rho (sqrt analytic) and
   |sqrt G| <= sqrt(g0 + D K^(2n)); the same for W with w0, D_W:
   |W| >= w0 - D_W K^(deg W) > 0. Every interval tries a grid of rho below the
   largest allowed one and keeps the smallest bound.
2. *Bracket.* |mean_k N~_k| / max W~^2 <= integral <= mean_k |N~_k| / min W~^2
   (the integral of a Bernstein polynomial is its mean coefficient; the
   convex-hull property bounds W~); for a polynomial piece this is
   chord <= length <= control polygon. Used near cusps (speed 0), where no
   ellipse certifies.

Rounding (float64, u = eps / 2): coefficients carry a bound e on the 2-norm of
their error (formation, then n u max_k |c_k| per bisection); the rule's
nodes, weights and Bernstein basis values at the nodes are computed in
60-digit decimal and rounded once (relative error <= u each); a value
sum_k B_k c_k is within sum_k e_k B_k + (n + 3) u sum_k |c_k| B_k of the exact
value (e_k the coefficients' bounds, evaluated at every node); the norm and the quotient add (dim + 6) u relative; the
weighted sum (products, then explicit pairwise halving) adds (log2 m + 2) u
of its magnitude. All of it is added to each
interval's bound, and the total is summed with ``math.fsum`` (u of the sum).
The analysis assumes no underflow or overflow.
"""

from __future__ import annotations

import math
from decimal import Decimal, localcontext
from functools import cache
from math import comb
from typing import NamedTuple

import numpy as np

__all__ = [
    "EPS",
    "RULES",
    "Intervals",
    "Partition",
    "gauss_legendre",
    "bernstein_at_nodes",
    "speed_polynomials",
    "adaptive_length",
]

EPS = float(np.finfo(np.float64).eps)
U = EPS / 2
"""The unit roundoff of float64 (round to nearest)."""
RULES = (8, 16, 32, 64, 128)
"""The Gauss-Legendre orders an interval may use (the smallest that meets its share wins)."""

MAX_DEPTH = 52
"""Bisections of a piece at most (an interval 2**-52 of its piece is accepted with what it has)."""

MAX_INTERVALS = 1 << 18
"""Active intervals at most; beyond it every interval is accepted with its bound."""

_RHO_STEPS = np.array([0.02, 0.05, 0.1, 0.2, 0.3, 0.45, 0.6, 0.75, 0.9, 0.97])


# ---------------------------------------------------------------------- rules
@cache
def _decimal_rule(m: int) -> tuple[tuple[Decimal, ...], tuple[Decimal, ...]]:
    """Nodes and weights of the m-point rule on [0, 1], to 60 digits (Newton on P_m from numpy's nodes)."""
    start = np.polynomial.legendre.leggauss(m)[0]
    nodes, weights = [], []
    with localcontext() as context:
        context.prec = 60
        for guess in start:
            x = Decimal(float(guess))
            for _ in range(5):
                p_prev, p = Decimal(1), x
                for k in range(2, m + 1):
                    p_prev, p = p, ((2 * k - 1) * x * p - (k - 1) * p_prev) / k
                derivative = m * (x * p - p_prev) / (x * x - 1)
                x -= p / derivative
            nodes.append((1 + x) / 2)
            weights.append(1 / ((1 - x * x) * derivative * derivative))
    return tuple(nodes), tuple(weights)


@cache
def gauss_legendre(m: int) -> tuple[np.ndarray, np.ndarray]:
    """The m-point Gauss-Legendre rule on [0, 1]: nodes and weights, each correctly rounded to float64.

    >>> nodes, weights = gauss_legendre(2)
    >>> nodes.round(6).tolist(), weights.tolist()
    ([0.211325, 0.788675], [0.5, 0.5])
    """
    nodes, weights = _decimal_rule(m)
    result = np.array([float(x) for x in nodes]), np.array([float(w) for w in weights])
    for array in result:
        array.setflags(write=False)
    return result


@cache
def bernstein_at_nodes(degree: int, m: int) -> np.ndarray:
    """``(m, degree + 1)``: B_k(x_j) of degree ``degree`` at the m-point rule's nodes, each correctly rounded.

    >>> bernstein_at_nodes(1, 2).round(6).tolist()
    [[0.788675, 0.211325], [0.211325, 0.788675]]
    """
    nodes, _ = _decimal_rule(m)
    rows = []
    with localcontext() as context:
        context.prec = 60
        for x in nodes:
            rows.append([float(comb(degree, k) * x**k * (1 - x) ** (degree - k)) for k in range(degree + 1)])
    basis = np.array(rows)
    basis.setflags(write=False)
    return basis


@cache
def _product_matrix(p: int, q: int) -> np.ndarray:
    """``((p + 1) (q + 1), p + q + 1)``: the Bernstein product weights C(p, i) C(q, j) / C(p + q, i + j)."""
    matrix = np.zeros(((p + 1) * (q + 1), p + q + 1))
    for i in range(p + 1):
        for j in range(q + 1):
            matrix[i * (q + 1) + j, i + j] = comb(p, i) * comb(q, j) / comb(p + q, i + j)
    matrix.setflags(write=False)
    return matrix


def _product(f: np.ndarray, g: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of f * g for stacks ``(I, p + 1, c)`` and ``(I, q + 1, c)`` (componentwise)."""
    p, q = f.shape[1] - 1, g.shape[1] - 1
    count, c = f.shape[0], f.shape[2]
    outer = (f[:, :, None, :] * g[:, None, :, :]).reshape(count, -1, c).transpose(0, 2, 1).reshape(count * c, -1)
    return (outer @ _product_matrix(p, q)).reshape(count, c, p + q + 1).transpose(0, 2, 1)


def _at_nodes(basis: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
    """``(I, m, c)``: sum_k basis[j, k] coefficients[i, k] (a loop over the degree, not over the intervals)."""
    total = basis[None, :, 0, None] * coefficients[:, None, 0, :]
    for k in range(1, basis.shape[1]):
        total = total + basis[None, :, k, None] * coefficients[:, None, k, :]
    return total


def _pairwise_sum(terms: np.ndarray) -> np.ndarray:
    """Row sums of ``(I, m)``, m a power of 2, by explicit pairwise halving: log2(m) roundings per result."""
    while terms.shape[1] > 1:
        terms = terms[:, ::2] + terms[:, 1::2]
    return terms[:, 0]


def _norms(coefficients: np.ndarray) -> np.ndarray:
    """``(I,)``: the 2-norm of the coordinatewise maximum of |c_k| over k (bounds |p(x)| on [0, 1])."""
    return np.sqrt(np.sum(np.max(np.abs(coefficients), axis=1) ** 2, axis=-1))


# ---------------------------------------------------------------------- the speed
def speed_polynomials(values: np.ndarray, rational: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """N, W and their rounding bounds for stacked pieces ``(P, d + 1, c)`` (float64 or exact Fractions).

    Returns ``(N (P, n + 1, dim), W (P, deg W + 1), eN (P, n + 1), eW (P,))`` in float64,
    speed = |N| / W^2: a polynomial piece has N = d (P_(i+1) - P_i), W = 1; a
    rational one N = A' W - A W' of degree 2d - 1, W its weights. Exact input
    is formed exactly and rounded once (eN_k = u |N_k|); float input carries
    2 u |N_k| (polynomial: two roundings relative to the result) or (2 d + 12) u
    times the same formulas on absolute values (rational; translate the
    points near the origin first, so that this scales with the curve's size).

    >>> N, W, eN, eW = speed_polynomials(np.array([[[0.0, 0.0], [1.0, 0.0], [3.0, 0.0]]]), False)
    >>> N[0].tolist(), W.tolist(), eW.tolist()
    ([[2.0, 0.0], [4.0, 0.0]], [[1.0]], [0.0])
    """
    exact = values.dtype == object
    count, points, d = values.shape[0], values.shape[1], values.shape[1] - 1
    absolute: np.ndarray
    if not rational:
        numerator = d * (values[:, 1:] - values[:, :-1]) if d else values[:, :1] * 0
        absolute = np.abs(np.asarray(numerator, dtype=np.float64))
        weight, weight_error = np.ones((count, 1)), np.zeros(count)
        factor = EPS * (1 + EPS)  # d (P_(i+1) - P_i): two roundings, each relative to the result
    else:
        a, w = values[:, :, :-1], values[:, :, -1:]
        if d == 0:
            numerator, absolute = a * 0, np.zeros((count, 1, a.shape[2]))
        else:
            da, dw = d * (a[:, 1:] - a[:, :-1]), d * (w[:, 1:] - w[:, :-1])
            numerator = _exact_product(da, w, exact) - _exact_product(a, dw, exact)
            absolute_a = np.abs(np.asarray(a, dtype=np.float64))
            absolute_w = np.asarray(w, dtype=np.float64)
            absolute = _product(d * (absolute_a[:, 1:] + absolute_a[:, :-1]), absolute_w)
            absolute = absolute + _product(absolute_a, d * (absolute_w[:, 1:] + absolute_w[:, :-1]))
        weight = np.asarray(values[:, :, -1], dtype=np.float64).reshape(count, points)
        weight_error = 0.5 * EPS * np.max(weight, axis=1) if exact else np.zeros(count)  # float weights are exact
        factor = (2 * d + 12) * U  # w P, differences, d, products, product weights, d + 1 terms, the subtraction
    result = np.asarray(numerator, dtype=np.float64).reshape(count, -1, values.shape[2] - rational)
    if exact:
        return result, weight, U * np.linalg.norm(result, axis=-1), weight_error
    return result, weight, factor * np.linalg.norm(np.asarray(absolute, dtype=np.float64), axis=-1), weight_error


def _exact_product(f: np.ndarray, g: np.ndarray, exact: bool) -> np.ndarray:
    """:func:`_product`, in Fractions for object arrays (exact) and float64 otherwise."""
    if not exact:
        return _product(np.asarray(f, dtype=np.float64), np.asarray(g, dtype=np.float64))
    p, q = f.shape[1] - 1, g.shape[1] - 1
    from fractions import Fraction

    result = np.empty((f.shape[0], p + q + 1, f.shape[2]), dtype=object)
    result[...] = Fraction(0)
    for i in range(p + 1):
        for j in range(q + 1):
            result[:, i + j] += Fraction(comb(p, i) * comb(q, j), comb(p + q, i + j)) * f[:, i] * g[:, j]
    return result


# ---------------------------------------------------------------------- intervals
class Intervals(NamedTuple):
    """Sub-intervals [start, start + width] of pieces, with the speed's coefficients there and their error bounds."""

    piece: np.ndarray  # (I,) index of the piece
    start: np.ndarray  # (I,) in the piece's parameter [0, 1]
    width: np.ndarray  # (I,)
    N: np.ndarray  # (I, n + 1, dim)
    W: np.ndarray  # (I, deg W + 1)
    eN: np.ndarray  # (I, n + 1) bounds on |computed N_k - exact N_k|
    eW: np.ndarray  # (I,)
    depth: np.ndarray  # (I,) bisections so far


class Partition(NamedTuple):
    """The accepted intervals in parameter order, each with its length, its certified bound and what bounded it.

    ``rule`` is the Gauss-Legendre order used (0: the bracket); ``slow`` a lower
    bound of the speed |N~| / W~^2 on the interval (0 where none is known).
    """

    intervals: Intervals
    value: np.ndarray
    bound: np.ndarray
    rule: np.ndarray
    slow: np.ndarray
    total: float
    total_bound: float


def take(intervals: Intervals, mask: np.ndarray) -> Intervals:
    return Intervals(*(array[mask] for array in intervals))


def _join(parts: list[Intervals]) -> Intervals:
    return Intervals(*(np.concatenate(arrays) for arrays in zip(*parts, strict=True)))


def _halves(coefficients: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """De Casteljau at 1/2 on a stack ``(I, n + 1, ...)``: the left and right halves' coefficients."""
    n = coefficients.shape[1] - 1
    left, right = np.empty_like(coefficients), np.empty_like(coefficients)
    stage = coefficients
    left[:, 0], right[:, n] = stage[:, 0], stage[:, n]
    for r in range(1, n + 1):
        stage = 0.5 * (stage[:, :-1] + stage[:, 1:])
        left[:, r], right[:, n - r] = stage[:, 0], stage[:, -1]
    return left, right


def _bisect(intervals: Intervals) -> Intervals:
    """Both halves of every interval; each bisection adds n u max_k |c_k| to the error bounds (halving is exact)."""
    n, degree_w = intervals.N.shape[1] - 1, intervals.W.shape[1] - 1
    n_left, n_right = _halves(intervals.N)
    w_left, w_right = _halves(intervals.W)
    e_left, e_right = _halves(intervals.eN)
    size_left, size_right = _halves(np.linalg.norm(intervals.N, axis=-1))  # bounds of every stage value's size
    grow = 1 + 2 * (n + 1) * U  # the halving of the bounds themselves rounds
    e_left, e_right = (e_left + n * U * size_left) * grow, (e_right + n * U * size_right) * grow
    e_w = intervals.eW + degree_w * U * (1 + EPS) * np.max(np.abs(intervals.W), axis=1)
    half = 0.5 * intervals.width
    two = lambda array: np.concatenate([array, array])  # noqa: E731
    return Intervals(
        two(intervals.piece), np.concatenate([intervals.start, intervals.start + half]), two(half),
        np.concatenate([n_left, n_right]), np.concatenate([w_left, w_right]), np.concatenate([e_left, e_right]), two(e_w),
        two(intervals.depth + 1),
    )


class _Envelope(NamedTuple):
    nmax: np.ndarray  # (I,) bound of |N~| on [0, 1]
    e_value: np.ndarray  # (I,) bound of the error of a computed value of N~
    w_low: np.ndarray  # (I,) lower bound of W~ on [0, 1]
    w_high: np.ndarray
    ew_value: np.ndarray


def _envelope(intervals: Intervals) -> _Envelope:
    n, degree_w = intervals.N.shape[1] - 1, intervals.W.shape[1] - 1
    nmax = _norms(intervals.N)
    w_max = np.max(np.abs(intervals.W), axis=1)
    ew_value = intervals.eW + (degree_w + 3) * U * w_max * (degree_w > 0)
    return _Envelope(
        nmax, np.max(intervals.eN, axis=1) + (n + 3) * U * nmax,
        np.min(intervals.W, axis=1) - intervals.eW, w_max + intervals.eW, ew_value,
    )


# ---------------------------------------------------------------------- the two bounds
@np.errstate(over="ignore", invalid="ignore", divide="ignore")
def _truncation(intervals: Intervals, envelope: _Envelope) -> tuple[np.ndarray, np.ndarray]:
    """``(I, len(RULES))`` certified Gauss-Legendre truncation bounds (inf where no ellipse certifies), and the slow speed.

    See the module docstring (bound 1). The second result is a lower bound of
    the speed on [0, 1] (K = 1): sqrt(g0 - D) / max W~^2, 0 where unknown.
    """
    n, degree_w = intervals.N.shape[1] - 1, intervals.W.shape[1] - 1
    gram = _product(intervals.N, intervals.N).sum(axis=-1)  # (I, 2n + 1): G = N~ . N~
    nmax, e_n = envelope.nmax, np.max(intervals.eN, axis=1)
    g_error = 2 * nmax * e_n + e_n**2 + (2 * n + intervals.N.shape[2] + 6) * EPS * nmax**2
    g0 = 0.5 * (gram.max(axis=1) + gram.min(axis=1))
    dev_g = np.max(np.abs(gram - g0[:, None]), axis=1) + g_error
    w0 = 0.5 * (intervals.W.max(axis=1) + intervals.W.min(axis=1))
    dev_w = np.max(np.abs(intervals.W - w0[:, None]), axis=1) + intervals.eW + EPS * w0
    cap = np.full(g0.shape, 1e3)
    if n > 0:
        cap = np.minimum(cap, (g0 / dev_g) ** (1.0 / (2 * n)))
    if degree_w > 0:
        cap = np.minimum(cap, (w0 / dev_w) ** (1.0 / degree_w))
    usable = (g0 > dev_g) & (w0 > dev_w) & (cap > 1)
    k = 1 + (np.where(usable, cap, 1.0)[:, None] - 1) * _RHO_STEPS[None, :]  # (I, steps)
    rho = k + np.sqrt(k * k - 1)
    bound_m = np.sqrt(g0[:, None] + dev_g[:, None] * k ** (2 * n)) / (w0[:, None] - dev_w[:, None] * k**degree_w) ** 2
    orders = np.array(RULES, dtype=np.float64)[None, None, :]
    per_rho = (32 / 15) * (bound_m / (rho * rho - 1))[:, :, None] * rho[:, :, None] ** (2.0 - 2 * orders)  # (I, steps, rules)
    bounds = intervals.width[:, None] * np.min(np.where(np.isfinite(per_rho), per_rho, np.inf), axis=1)
    bounds *= 1 + 64 * EPS  # the bound's own evaluation in float64 (a few dozen roundings)
    bounds[~usable] = np.inf
    slow = np.sqrt(np.maximum(g0 - dev_g, 0.0)) / envelope.w_high**2
    return bounds, np.where(usable, slow, 0.0)


@np.errstate(over="ignore", invalid="ignore", divide="ignore")
def _bracket(intervals: Intervals, envelope: _Envelope) -> tuple[np.ndarray, np.ndarray]:
    """Bound 2 of the module docstring: the bracket's midpoint and half-width (inf where W~ is not bounded away from 0)."""
    n, dim = intervals.N.shape[1] - 1, intervals.N.shape[2]
    mean = np.sqrt(np.sum(intervals.N.mean(axis=1) ** 2, axis=-1))
    low = np.maximum(mean - envelope.e_value - (n + dim + 4) * EPS * envelope.nmax, 0.0) / envelope.w_high**2
    norms = np.sqrt(np.sum(intervals.N**2, axis=-1)).mean(axis=1)
    high = (norms * (1 + (n + dim + 6) * EPS) + np.mean(intervals.eN, axis=1)) / envelope.w_low**2 * (1 + 4 * EPS)
    half = 0.5 * (high - low) * (1 + 2 * EPS) + EPS * high
    value, bound = intervals.width * 0.5 * (low + high), intervals.width * half
    bad = ~(envelope.w_low > 0)
    return np.where(bad, 0.0, value), np.where(bad, np.inf, bound)


@np.errstate(over="ignore", invalid="ignore", divide="ignore")
def _gauss(intervals: Intervals, envelope: _Envelope, m: int) -> tuple[np.ndarray, np.ndarray]:
    """The m-point rule's value on every interval and the bound of its rounding (module docstring)."""
    n, degree_w, dim = intervals.N.shape[1] - 1, intervals.W.shape[1] - 1, intervals.N.shape[2]
    _, weights = gauss_legendre(m)
    basis = bernstein_at_nodes(n, m)
    both = _at_nodes(basis, np.concatenate([intervals.N, np.abs(intervals.N)], axis=2))  # (I, m, 2 dim)
    values, scale = both[:, :, :dim], np.sqrt(np.sum(both[:, :, dim:] ** 2, axis=-1))  # scale: sum_k |N_k| B_k
    norm = np.sqrt(np.sum(values * values, axis=-1))
    weight = intervals.W @ bernstein_at_nodes(degree_w, m).T  # (I, m)
    speed = norm / (weight * weight)
    e_n = (intervals.eN @ basis.T + (n + 3) * U * scale) * (1 + 4 * (n + 2) * U)
    e_w = intervals.eW[:, None] + (degree_w + 3) * U * weight * (degree_w > 0) * (1 + EPS)
    low = weight - e_w
    error = e_n / low**2 + (norm + e_n) * 2 * e_w / low**3 + (dim + 6) * U * speed
    if n == 0 and degree_w == 0:  # a constant speed: its value, not a rounded sum
        total = speed[:, 0]
    else:
        total = _pairwise_sum(speed * weights)
    rounding = (1 + EPS) * (error @ weights) + (int(np.log2(m)) + 2) * U * (1 + EPS) * total
    bad = ~np.all(low > 0, axis=1)
    return intervals.width * total, np.where(bad, np.inf, intervals.width * rounding * (1 + 2 * EPS))


# ---------------------------------------------------------------------- adaptive length
def _accept(intervals: Intervals, envelope: _Envelope, rule: np.ndarray, truncation: np.ndarray,
            bracket: tuple[np.ndarray, np.ndarray], slow: np.ndarray) -> tuple[Intervals, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Values and bounds of accepted intervals: ``rule[i]`` the column of RULES used, -1 for the bracket."""
    value, bound = bracket[0].copy(), bracket[1].copy()
    orders = np.zeros(rule.shape, dtype=np.intp)
    for column, m in enumerate(RULES):
        chosen = rule == column
        if chosen.any():
            gauss_value, rounding = _gauss(take(intervals, chosen), _take_envelope(envelope, chosen), m)
            value[chosen] = gauss_value
            bound[chosen] = truncation[chosen, column] + rounding
            orders[chosen] = m
    return intervals, value, bound, orders, np.where(rule >= 0, slow, 0.0)


def _estimate(intervals: Intervals) -> np.ndarray:
    """The 8-point rule's value on every interval (no bound: it only steers the work)."""
    n, degree_w = intervals.N.shape[1] - 1, intervals.W.shape[1] - 1
    values = _at_nodes(bernstein_at_nodes(n, 8), intervals.N)
    weight = intervals.W @ bernstein_at_nodes(degree_w, 8).T
    with np.errstate(divide="ignore", invalid="ignore"):
        speed = np.sqrt(np.sum(values * values, axis=-1)) / (weight * weight)
    return np.abs(np.nan_to_num(intervals.width * (speed @ gauss_legendre(8)[1])))


def _take_envelope(envelope: _Envelope, mask: np.ndarray) -> _Envelope:
    return _Envelope(*(array[mask] for array in envelope))


def _choose(truncation: np.ndarray, bracket_bound: np.ndarray, share: np.ndarray, final: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per interval: the rule column (-1 bracket) and whether it is accepted now."""
    meets = truncation <= share[:, None]
    first = np.argmax(meets, axis=1)
    best = np.argmin(truncation, axis=1)
    gauss_best = truncation[np.arange(truncation.shape[0]), best]
    rule = np.where(meets.any(axis=1), first, np.where(bracket_bound <= share, -1, np.where(gauss_best <= bracket_bound, best, -1)))
    accepted = meets.any(axis=1) | (bracket_bound <= share) | final
    return rule, accepted


def adaptive_length(intervals: Intervals, tolerance: float | None, rtol: float) -> Partition:
    """The length of every interval to a certified bound, bisecting where neither bound meets the interval's share.

    The target for the sum of the bounds is ``tolerance`` (absolute), or
    ``rtol`` times an estimate of the length (the 16-point rule on the
    intervals given); each interval's share is half its part of the parameter
    measure plus half its part of that estimate, of half the target (the rest is left to rounding).
    The target steers the work only: the returned bound is the sum of the
    certified bounds, whatever it is (rounding sets a floor under it).

    >>> N, W, eN, eW = speed_polynomials(np.array([[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]]), False)
    >>> start = Intervals(np.array([0]), np.array([0.0]), np.array([1.0]), N, W, eN, eW, np.array([0]))
    >>> partition = adaptive_length(start, None, 64 * EPS)
    >>> exact = 2 ** 0.5 + float(np.arcsinh(1.0))        # the parabola's closed form
    >>> bool(abs(partition.total - exact) <= partition.total_bound <= 256 * EPS * exact)
    True
    """
    measure = float(np.sum(intervals.width))
    upper, target = -1.0, 0.0
    accepted: list[tuple[Intervals, np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    while intervals.piece.shape[0]:
        envelope = _envelope(intervals)
        truncation, slow = _truncation(intervals, envelope)
        bracket = _bracket(intervals, envelope)
        estimate = _estimate(intervals)
        if upper < 0:  # the first round: the length estimate that sets the target
            upper = float(np.sum(estimate)) or float(np.sum(bracket[0] + bracket[1]))
            target = tolerance if tolerance is not None else rtol * upper
        share = 0.25 * target * (intervals.width / measure + (estimate / upper if upper > 0 else 0.0))  # half for rounding
        final = (intervals.depth >= MAX_DEPTH) | (intervals.piece.shape[0] > MAX_INTERVALS)
        rule, done = _choose(truncation, bracket[1], share, final)
        if done.any():
            accepted.append(_accept(take(intervals, done), _take_envelope(envelope, done), rule[done], truncation[done],
                                    (bracket[0][done], bracket[1][done]), slow[done]))
        intervals = _bisect(take(intervals, ~done))
    return _partition(accepted)


def _partition(accepted: list[tuple[Intervals, np.ndarray, np.ndarray, np.ndarray, np.ndarray]]) -> Partition:
    intervals = _join([item[0] for item in accepted])
    value, bound, rule, slow = (np.concatenate([item[k] for item in accepted]) for k in range(1, 5))
    order = np.lexsort((intervals.start, intervals.piece))
    total = math.fsum(value.tolist())
    total_bound = (math.fsum(bound.tolist()) + EPS * total) * (1 + 2 * EPS)
    return Partition(take(intervals, order), value[order], bound[order], rule[order], slow[order], total, total_bound)
